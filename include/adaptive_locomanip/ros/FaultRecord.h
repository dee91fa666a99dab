#pragma once
// The record of a safe hold after a lost controller (FaultHold's summary) on the parameter server, where
// metrics_node reads it into metrics.json's fault_* keys. Written by sim_node (lockstep) and by the bridge's
// sim link (real time) under the same names.
#include <string>

#include <ros/node_handle.h>

#include "adaptive_locomanip/scenario/FaultHold.h"

namespace adaptive_locomanip {
namespace ros_nodes {

// The record's param, relative to the graph's namespace (a robot's prefix goes in front of it).
constexpr const char* kFaultRecordParam = "graph/sim_fault";

// Sets `key`/t_last_command, t_safe, held_s, trunk_height_min_m, tilt_max_rad, tau_command_max_nm,
// tau_limit_nm and fell.
void writeFaultRecord(ros::NodeHandle& nh, const std::string& key, const FaultSummary& f, double torque_limit);

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
