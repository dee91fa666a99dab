<?xml version="1.0"?>
<package format="2">
  <name>adaptive_locomanip</name>
  <version>0.1.0</version>
  <description>Hierarchical adaptive loco-manipulation control for the Unitree A1 (Sombolestan and Nguyen):
    adaptive manipulation force, 16-state unified MPC on Ipopt, MuJoCo sim, ROS 1 nodes.</description>
  <maintainer email="dev@adaptive-locomanip.invalid">adaptive_locomanip developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>rosbag_storage</depend>
  <depend>topic_tools</depend>
  <exec_depend>rosbag</exec_depend>
  <depend>dynamic_reconfigure</depend>
  <depend>diagnostic_updater</depend>
  <depend>diagnostic_msgs</depend>
  <exec_depend>diagnostic_aggregator</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <!-- System libraries, by their rosdep keys (rosdep's base.yaml); on Debian 12 `make deps` installs the
       same packages by their Debian names. MuJoCo 2.2 has no rosdep key yet: libmujoco-dev is Debian's. -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>liburdfdom-dev</depend>
  <depend>coinor-libipopt-dev</depend>
  <depend>libmujoco-dev</depend>
  <build_depend>libqhull</build_depend>
  <depend>libgoogle-perftools-dev</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
