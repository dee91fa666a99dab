cmake_minimum_required(VERSION 3.10)
project(adaptive_locomanip CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# __FILE__ (in ROS_* log macros) relative to the package, not the build machine's source path.
get_filename_component(ADAPTIVE_LOCOMANIP_REAL_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} REALPATH)
add_compile_options(-fmacro-prefix-map=${CMAKE_CURRENT_SOURCE_DIR}/= -fmacro-prefix-map=${ADAPTIVE_LOCOMANIP_REAL_SOURCE_DIR}/=)

find_package(catkin REQUIRED COMPONENTS roscpp std_msgs geometry_msgs sensor_msgs nav_msgs
  visualization_msgs rosgraph_msgs tf2_ros nodelet pluginlib rosbag_storage topic_tools message_generation dynamic_reconfigure
  diagnostic_updater diagnostic_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(mujoco REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED ipopt)
# tcmalloc for the executables that run the MPC: Ipopt allocates and frees ~9000 small vectors per QP,
# and tcmalloc's per-thread caches take ~13 % off a solve against glibc's malloc (docs/PERFORMANCE.md).
# Only executables link it (an allocator must be in place before the first allocation: never through
# a dlopen'ed library such as a nodelet plugin).
pkg_check_modules(TCMALLOC REQUIRED libtcmalloc_minimal)
function(adaptive_locomanip_use_tcmalloc target)
  target_link_libraries(${target} "-Wl,--push-state,--no-as-needed" ${TCMALLOC_LINK_LIBRARIES} "-Wl,--pop-state")
endfunction()

add_message_files(DIRECTORY msg)
add_service_files(DIRECTORY srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)
# Live gains, weights and limits (cfg/*.cfg -> <package>/<Name>Config.h), served by the controller nodes.
generate_dynamic_reconfigure_options(cfg/AdaptiveGains.cfg cfg/MpcWeights.cfg cfg/VelocityLimits.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES adaptive_locomanip_core
  CATKIN_DEPENDS roscpp std_msgs geometry_msgs sensor_msgs nav_msgs visualization_msgs nodelet message_runtime
    dynamic_reconfigure diagnostic_updater diagnostic_msgs)

# ---- ROS-free core library: all the math, used by the nodes and by the in-process scenario runner ----
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS
  src/common/*.cpp src/model/*.cpp src/gait/*.cpp src/estimation/*.cpp src/adaptive/*.cpp
  src/mpc/*.cpp src/qp/*.cpp src/control/*.cpp src/sim/*.cpp src/scenario/*.cpp src/hardware/*.cpp)
add_library(adaptive_locomanip_core ${CORE_SOURCES})
target_include_directories(adaptive_locomanip_core PUBLIC include ${EIGEN3_INCLUDE_DIR} ${IPOPT_INCLUDE_DIRS})
target_compile_definitions(adaptive_locomanip_core PUBLIC HAVE_CSTDDEF)
# No source path is compiled into anything but the tests: the core finds its data next to itself
# (common/PackagePaths.h), so the devel space's share folder links to the data in the source tree.
foreach(dir config mjcf urdf)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${dir} ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/${dir}
    SYMBOLIC)
endforeach()
target_include_directories(adaptive_locomanip_core PUBLIC ${urdfdom_INCLUDE_DIRS})
target_link_libraries(adaptive_locomanip_core PUBLIC yaml-cpp mujoco::mujoco ${urdfdom_LIBRARIES} ${IPOPT_LINK_LIBRARIES} ${IPOPT_LIBRARIES})
target_link_directories(adaptive_locomanip_core PUBLIC ${IPOPT_LIBRARY_DIRS})

# ---- unitree_legged_sdk 3.3.x link (the A1's SDK, LOWLEVEL UDP): only against a checkout named by the
# CMake variable or environment variable UNITREE_SDK_DIR. The SDK is never downloaded or committed here.
if(NOT UNITREE_SDK_DIR AND DEFINED ENV{UNITREE_SDK_DIR})
  set(UNITREE_SDK_DIR "$ENV{UNITREE_SDK_DIR}")
endif()
if(UNITREE_SDK_DIR)
  set(_sdk_header "${UNITREE_SDK_DIR}/include/unitree_legged_sdk/unitree_legged_sdk.h")
  if(NOT EXISTS "${_sdk_header}")
    message(FATAL_ERROR "unitree_bridge: UNITREE_SDK_DIR=${UNITREE_SDK_DIR} has no include/unitree_legged_sdk/unitree_legged_sdk.h")
  endif()
  # 3.3.x is the A1's: it has a1_const.h, and its comm.h has no battery (BmsCmd, Go1's 3.4+).
  file(READ "${UNITREE_SDK_DIR}/include/unitree_legged_sdk/comm.h" _sdk_comm)
  if(NOT EXISTS "${UNITREE_SDK_DIR}/include/unitree_legged_sdk/a1_const.h" OR _sdk_comm MATCHES "BmsCmd")
    message(FATAL_ERROR "unitree_bridge: UNITREE_SDK_DIR=${UNITREE_SDK_DIR} is not unitree_legged_sdk 3.3.x (the A1's)")
  endif()
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    set(_sdk_arch amd64)
  elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64")
    set(_sdk_arch arm64)
  else()
    set(_sdk_arch arm32)
  endif()
  find_library(UNITREE_SDK_LIBRARY unitree_legged_sdk_${_sdk_arch} PATHS "${UNITREE_SDK_DIR}/lib" NO_DEFAULT_PATH)
  find_library(LCM_LIBRARY lcm)  # the SDK library calls LCM (its own CMakeLists links lcm)
  if(NOT UNITREE_SDK_LIBRARY OR NOT LCM_LIBRARY)
    message(FATAL_ERROR "unitree_bridge: UNITREE_SDK_DIR=${UNITREE_SDK_DIR}: need lib/libunitree_legged_sdk_${_sdk_arch}.so "
      "(found: ${UNITREE_SDK_LIBRARY}) and liblcm (found: ${LCM_LIBRARY}; Debian: liblcm-dev)")
  endif()
  find_package(Threads REQUIRED)
  add_library(adaptive_locomanip_unitree_sdk src/sdk/UnitreeSdkLink.cpp)
  target_include_directories(adaptive_locomanip_unitree_sdk SYSTEM PRIVATE "${UNITREE_SDK_DIR}/include")
  target_link_libraries(adaptive_locomanip_unitree_sdk PUBLIC adaptive_locomanip_core
    PRIVATE ${UNITREE_SDK_LIBRARY} ${LCM_LIBRARY} Threads::Threads)
  target_compile_definitions(adaptive_locomanip_unitree_sdk PUBLIC ADAPTIVE_LOCOMANIP_HAVE_UNITREE_SDK)
  if(CATKIN_ENABLE_TESTING)
    # Loopback only (127.0.0.1): a socket plays the robot. Not named test_*.cpp: built only here.
    catkin_add_gtest(sdk_link_loopback test/sdk/sdk_link_loopback.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    target_include_directories(sdk_link_loopback SYSTEM PRIVATE "${UNITREE_SDK_DIR}/include")
    target_link_libraries(sdk_link_loopback adaptive_locomanip_unitree_sdk ${UNITREE_SDK_LIBRARY} ${LCM_LIBRARY} gtest_main)
  endif()
  message(STATUS "unitree_bridge: SDK link enabled (UNITREE_SDK_DIR=${UNITREE_SDK_DIR})")
else()
  message(STATUS "unitree_bridge: SDK link disabled: set UNITREE_SDK_DIR to an unitree_legged_sdk 3.3.x checkout")
endif()

# ---- Command-line tools (ROS-free) ----
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS src/tools/*_main.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_main$" "" name ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} adaptive_locomanip_core)
  adaptive_locomanip_use_tcmalloc(${name})
  list(APPEND INSTALLED_EXECUTABLES ${name})
endforeach()

# ---- ROS nodes: thin wrappers over the core ----
# src/nodes/ros/: one nodelet per node (plugin library, nodelet_plugins.xml) and their shared helpers;
# src/nodes/*_node.cpp: a thin executable per node that loads its nodelet standalone.
file(GLOB NODE_SOURCES CONFIGURE_DEPENDS src/nodes/*_node.cpp)
file(GLOB NODE_LIB_SOURCES CONFIGURE_DEPENDS src/nodes/ros/*.cpp)
if(NODE_LIB_SOURCES)
  add_library(adaptive_locomanip_ros SHARED ${NODE_LIB_SOURCES})
  target_include_directories(adaptive_locomanip_ros PUBLIC ${catkin_INCLUDE_DIRS})
  target_link_libraries(adaptive_locomanip_ros adaptive_locomanip_core ${catkin_LIBRARIES})
  add_dependencies(adaptive_locomanip_ros ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
  if(TARGET adaptive_locomanip_unitree_sdk)
    target_link_libraries(adaptive_locomanip_ros adaptive_locomanip_unitree_sdk)  # unitree_bridge_node link:=sdk
  endif()
  install(TARGETS adaptive_locomanip_ros LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endif()
foreach(src ${NODE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${name} adaptive_locomanip_core ${catkin_LIBRARIES})
  if(NODE_LIB_SOURCES)
    target_link_libraries(${name} adaptive_locomanip_ros)
  endif()
  add_dependencies(${name} ${PROJECT_NAME}_generate_messages_cpp)
  adaptive_locomanip_use_tcmalloc(${name})
  list(APPEND INSTALLED_EXECUTABLES ${name})
endforeach()

# ---- Tests: every test/<area>/test_*.cpp is one gtest binary; test/*.test are rostests ----
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS test/*/test_*.cpp)
  foreach(src ${TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(${name} ${src} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} adaptive_locomanip_core gtest_main)
    target_compile_definitions(${name} PRIVATE ADAPTIVE_LOCOMANIP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      ADAPTIVE_LOCOMANIP_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}")
  endforeach()
  # The layout test also fills the generated Unitree* messages (header-only, no ROS library needed).
  if(TARGET test_unitree_layout)
    target_include_directories(test_unitree_layout PRIVATE ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION}
      ${catkin_INCLUDE_DIRS})
    add_dependencies(test_unitree_layout ${PROJECT_NAME}_generate_messages_cpp)
  endif()
  # test/ros/: the nodes' ROS-side helpers (Conversions), no ROS master needed.
  file(GLOB ROS_UNIT_TESTS CONFIGURE_DEPENDS test/ros/test_*.cpp)
  foreach(src ${ROS_UNIT_TESTS})
    get_filename_component(name ${src} NAME_WE)
    target_include_directories(${name} PRIVATE ${catkin_INCLUDE_DIRS})
    target_link_libraries(${name} adaptive_locomanip_ros ${catkin_LIBRARIES})
    add_dependencies(${name} ${PROJECT_NAME}_generate_messages_cpp)
  endforeach()
  # The tools' tests run the tools themselves (test/common/RunCommand.h).
  if(TARGET test_bench_mpc)
    add_dependencies(test_bench_mpc bench_mpc)
  endif()
  file(GLOB ROSTESTS CONFIGURE_DEPENDS test/rostest/*.test)
  foreach(t ${ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()

# ---- Install space: `catkin_make install` gives a package that runs without the source tree ----
install(TARGETS adaptive_locomanip_core LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
foreach(t ${INSTALLED_EXECUTABLES})
  install(TARGETS ${t} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()
install(DIRECTORY config mjcf urdf launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY test/models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/test)
install(PROGRAMS scripts/plot_scenario scripts/rviz_for_robot scripts/plot_run.py scripts/compare_metrics.py scripts/record_graph scripts/play_graph
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
