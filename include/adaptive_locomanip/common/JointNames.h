#pragma once
// The A1's joint names (URDF, MJCF and unitree_ros: FR_hip_joint, FR_thigh_joint, FR_calf_joint, FL_..., RR_...,
// RL_...) in SDK motor order, and the mapping of a named joint list (a sensor_msgs/JointState, a bag from
// another driver) onto that order: by name, never by position in the list.
#include <array>
#include <string>
#include <vector>

#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

// The 12 names in SDK motor order (index 3 leg + {0 hip, 1 thigh, 2 calf}).
const std::vector<std::string>& sdkJointNames();

// For each SDK motor i, the index in `names` of its joint. Extra names (other joints) are ignored.
// Throws ConfigError(field, ...) naming the first missing motor joint, or a joint listed twice.
std::array<int, kNumJoints> jointIndicesByName(const std::vector<std::string>& names, const std::string& field);

}  // namespace adaptive_locomanip
