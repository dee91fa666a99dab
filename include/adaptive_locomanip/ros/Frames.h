#pragma once
// The graph's tf frames (REP-105: odom the world-fixed frame, the robot's base and links from urdf/a1.urdf),
// each with the robot's tf prefix as robot_state_publisher applies it: "" leaves the names, "a1" gives
// "a1/odom", "a1/base", ... (one odom per robot: each robot's estimator has its own world frame).
#include <string>

namespace adaptive_locomanip {
namespace ros_nodes {

struct Frames {
  std::string odom = "odom";
  std::string base = "base";     // URDF root (unitree a1_description's floating base); trunk is fixed to it at the
                                 // identity (robot_state_publisher), so odometry of base is the trunk's
  std::string imu = "imu_link";  // the IMU, fixed to the trunk at its origin (where the sim's IMU is)

  // robot_state_publisher's prefix_frame (tf_prefix of ROS 1): a leading '/' of the prefix is dropped.
  static std::string prefixed(const std::string& prefix, const std::string& frame) {
    const std::string p = !prefix.empty() && prefix[0] == '/' ? prefix.substr(1) : prefix;
    return p.empty() ? frame : p + "/" + frame;
  }
  static Frames withPrefix(const std::string& prefix) {
    Frames f;
    f.odom = prefixed(prefix, f.odom);
    f.base = prefixed(prefix, f.base);
    f.imu = prefixed(prefix, f.imu);
    return f;
  }
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
