#pragma once
// The stage of a lockstep tick that publishes each stamped message type of the graph (InputWatch's
// order: sim 0, gait 1, estimator 2, adaptive 3, MPC 4, leg controller 5); -1: not a per-tick input,
// not watched (statistics, commands without a stamp).
#include "adaptive_locomanip/ros/Conversions.h"

namespace adaptive_locomanip {
namespace ros_nodes {

template <class M>
constexpr int kTickStage = -1;
template <> constexpr int kTickStage<sensor_msgs::Imu> = 0;
template <> constexpr int kTickStage<sensor_msgs::JointState> = 0;
template <> constexpr int kTickStage<FootForces> = 0;
template <> constexpr int kTickStage<nav_msgs::Odometry> = 0;  // ground truth (the estimator's odom is not subscribed)
template <> constexpr int kTickStage<geometry_msgs::PoseStamped> = 0;
template <> constexpr int kTickStage<ObjectContact> = 0;
template <> constexpr int kTickStage<GaitSchedule> = 1;
template <> constexpr int kTickStage<DesiredState> = 1;
template <> constexpr int kTickStage<BodyEstimate> = 2;
template <> constexpr int kTickStage<geometry_msgs::WrenchStamped> = 3;
template <> constexpr int kTickStage<AdaptiveStateStamped> = 3;
template <> constexpr int kTickStage<GroundReactionForces> = 4;
template <> constexpr int kTickStage<MpcPlanStamped> = 4;
template <> constexpr int kTickStage<LowCmdStamped> = 5;

// What a stage is, for a diagnosis line.
const char* tickStageName(int stage);

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
