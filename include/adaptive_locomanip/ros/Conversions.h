#pragma once
// Core plain structs <-> ROS messages, field for field (float64 throughout, so a value crosses the
// graph unchanged and the nodes compute exactly what the in-process runner computes).
#include <geometry_msgs/Point.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/Vector3.h>
#include <geometry_msgs/WrenchStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>

#include "adaptive_locomanip/AdaptiveStateStamped.h"
#include "adaptive_locomanip/BodyEstimate.h"
#include "adaptive_locomanip/DesiredState.h"
#include "adaptive_locomanip/FootForces.h"
#include "adaptive_locomanip/GaitSchedule.h"
#include "adaptive_locomanip/GroundReactionForces.h"
#include "adaptive_locomanip/LowCmdStamped.h"
#include "adaptive_locomanip/MpcPlanStamped.h"
#include "adaptive_locomanip/ObjectContact.h"
#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/PlanBuffer.h"
#include "adaptive_locomanip/control/StageTypes.h"

namespace adaptive_locomanip {
namespace ros_nodes {

// REP-105 frames.
constexpr const char* kOdomFrame = "odom";
constexpr const char* kBaseFrame = "trunk";

// URDF joint names in SDK motor order (FR_hip_joint, FR_thigh_joint, FR_calf_joint, FL_..., RR_..., RL_...).
const std::vector<std::string>& jointNames();

inline Vec3 toEigen(const geometry_msgs::Vector3& v) { return Vec3(v.x, v.y, v.z); }
inline Vec3 toEigen(const geometry_msgs::Point& p) { return Vec3(p.x, p.y, p.z); }
inline Quat toEigen(const geometry_msgs::Quaternion& q) { return Quat(q.w, q.x, q.y, q.z); }
geometry_msgs::Vector3 toVector3(const Vec3& v);
geometry_msgs::Point toPoint(const Vec3& v);
geometry_msgs::Quaternion toQuaternion(const Quat& q);

// Low-level state: imu + joint state (q, dq, tau) + foot forces.
void toMsgs(const LowState& state, sensor_msgs::Imu* imu, sensor_msgs::JointState* joints, FootForces* feet);
LowState lowStateFrom(const sensor_msgs::Imu& imu, const sensor_msgs::JointState& joints, const FootForces* feet);
// Throws std::invalid_argument if the message does not carry 12 positions and velocities.
void checkJointState(const sensor_msgs::JointState& joints);

LowCmd fromMsg(const LowCmdStamped& msg);
LowCmdStamped toMsg(const LowCmdStamped::_header_type& header, const LowCmd& cmd);

VelocityCommand fromTwist(const geometry_msgs::Twist& twist);
geometry_msgs::Twist toTwist(const VelocityCommand& cmd);

BodyEstimate toMsg(const EstimationOutput& est);
EstimationOutput fromMsg(const BodyEstimate& msg);
// REP-105 odometry: pose in odom, twist in the trunk frame.
nav_msgs::Odometry toOdometry(const BodyState& body);

GaitSchedule toMsg(const GaitOutput& gait);
GaitOutput fromMsg(const GaitSchedule& msg);

DesiredState toMsg(const DesiredSample& desired);
DesiredSample fromMsg(const DesiredState& msg);

AdaptiveStateStamped toMsg(const AdaptiveOutput& adaptive, bool enabled);
geometry_msgs::WrenchStamped toWrench(const AdaptiveOutput& adaptive);

GroundReactionForces toMsg(const MpcStageOutput& mpc);
MpcStageOutput fromMsg(const GroundReactionForces& msg);

MpcPlanStamped toMsg(const MpcPlan& plan);
// Throws std::invalid_argument unless force and contact have 4 entries per row; resizes *plan only when
// the number of rows changes.
void fromMsg(const MpcPlanStamped& msg, MpcPlan* plan);

// Ground truth (sim) as REP-105 odometry of the trunk, and back (for metrics).
nav_msgs::Odometry toOdometry(const GroundTruth& truth);

// The simulator's ground truth as the graph's messages (metrics, rviz), all stamped `stamp`: the trunk's
// odometry, the object's pose and whether it touches the head. Shared pointers: zero-copy to nodelets.
struct TruthMsgs {
  nav_msgs::OdometryPtr odom;
  geometry_msgs::PoseStampedPtr object;
  ObjectContactPtr contact;
};
TruthMsgs toTruthMsgs(const GroundTruth& truth, const ros::Time& stamp);
GroundTruth groundTruthFrom(const nav_msgs::Odometry& odom, const geometry_msgs::Pose* object);

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
