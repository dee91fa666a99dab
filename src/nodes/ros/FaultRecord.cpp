#include "adaptive_locomanip/ros/FaultRecord.h"

namespace adaptive_locomanip {
namespace ros_nodes {

void writeFaultRecord(ros::NodeHandle& nh, const std::string& key, const FaultSummary& f, double torque_limit) {
  nh.setParam(key + "/t_last_command", f.t_last_command);
  nh.setParam(key + "/t_safe", f.t_safe);
  nh.setParam(key + "/held_s", f.held_s);
  nh.setParam(key + "/trunk_height_min_m", f.trunk_height_min);
  nh.setParam(key + "/tilt_max_rad", f.tilt_max);
  nh.setParam(key + "/tau_command_max_nm", f.tau_command_max);
  nh.setParam(key + "/tau_limit_nm", torque_limit);
  nh.setParam(key + "/fell", f.fell);
}

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
