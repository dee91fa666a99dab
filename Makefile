# adaptive_locomanip — set-up, build, test and demo on Debian 12 (ROS 1 from Debian, no /opt/ros).
SHELL := /bin/bash
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
WS := $(ROOT)/.ws
JOBS ?= 2
# Debian's python3 first: a pyenv python3 lacks catkin_pkg and the ament templates pluginlib runs.
export PATH := /usr/bin:$(PATH)

DEBS := catkin ros-core-dev ros-message-generation ros-message-runtime libroscpp-dev librostest-dev \
  python3-rostest python3-catkin-pkg rosbash libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev \
  libnav-msgs-dev libvisualization-msgs-dev libros-rosgraph-msgs-dev libtf2-ros-dev liburdfdom-dev \
  libnodeletlib-dev libnodelet-dev libnodeletlib-tools pluginlib-dev ros-robot-state-publisher \
  librosbag-storage-dev libtopic-tools-dev python3-rosbag \
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure python3-roslib libdiagnostic-updater-dev \
  libdiagnostic-msgs-dev libdiagnostic-aggregator-dev libdiagnostic-aggregator-tools rosdiagnostic \
  python3-rospy python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-nav-msgs python3-rosgraph-msgs \
  libmujoco-dev libqhull-dev coinor-libipopt-dev libeigen3-dev libyaml-cpp-dev libgtest-dev \
  libgoogle-perftools-dev python3-yaml python3-numpy python3-matplotlib g++ cmake make
# Only for looking at the robot: `make deps-viz` (rviz under Xvfb and screenshots).
VIZ_DEBS := rviz xvfb xauth imagemagick

CATKIN := /usr/bin/python3 /usr/bin/catkin_make -C $(WS) -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=ON

.PHONY: deps deps-viz build test demo results clean

deps:
	@missing=$$(for p in $(DEBS); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing:" $$missing; \
	  SUDO=$$( [ $$(id -u) -eq 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing >/dev/null; \
	fi

deps-viz: deps
	@missing=$$(for p in $(VIZ_DEBS); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing:" $$missing; \
	  SUDO=$$( [ $$(id -u) -eq 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing >/dev/null; \
	fi

build: deps
	@mkdir -p $(WS)/src
	@ln -sfn $(ROOT) $(WS)/src/adaptive_locomanip
	@$(CATKIN) -j$(JOBS) > $(WS)/build.log 2>&1 || (tail -50 $(WS)/build.log; exit 1)
	@$(CATKIN) -j$(JOBS) tests >> $(WS)/build.log 2>&1 || (tail -50 $(WS)/build.log; exit 1)
	@$(CATKIN) -j$(JOBS) install >> $(WS)/build.log 2>&1 || (tail -50 $(WS)/build.log; exit 1)
	@echo "built: $(WS)/devel (source scripts/env.sh); installed: $(WS)/install"

test: build
	@rm -rf $(WS)/build/test_results
	@source $(WS)/devel/setup.bash && export ROS_HOME=$(WS)/ros_home && $(CATKIN) run_tests -j1 > $(WS)/test.log 2>&1; true
	@/usr/bin/python3 $(ROOT)/scripts/test_summary.py $(WS)/build/test_results $(WS)/test.log $(ROOT)

demo: build
	@$(ROOT)/scripts/demo

# docs/RESULTS.md and docs/results/*.png from config/results.yaml (every scenario, adaptive vs baseline,
# and the ablations); ~10 min on 2 cores.
results: build
	@/usr/bin/python3 $(ROOT)/scripts/results

clean:
	rm -rf $(WS)
