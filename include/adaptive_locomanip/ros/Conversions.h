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
#include "adaptive_locomanip/estimation/TractionEstimator.h"
#include "adaptive_locomanip/ros/Frames.h"

namespace adaptive_locomanip {
namespace ros_nodes {

// Every message with a frame takes the node's Frames (ros/Frames.h: the robot's tf prefix applied).

// URDF joint names in SDK motor order (FR_hip_joint, FR_thigh_joint, FR_calf_joint, FL_..., RR_..., RL_...).
const std::vector<std::string>& jointNames();

inline Vec3 toEigen(const geometry_msgs::Vector3& v) { return Vec3(v.x, v.y, v.z); }
inline Vec3 toEigen(const geometry_msgs::Point& p) { return Vec3(p.x, p.y, p.z); }
inline Quat toEigen(const geometry_msgs::Quaternion& q) { return Quat(q.w, q.x, q.y, q.z); }
geometry_msgs::Vector3 toVector3(const Vec3& v);
geometry_msgs::Point toPoint(const Vec3& v);
geometry_msgs::Quaternion toQuaternion(const Quat& q);

// Low-level state: imu + joint state (q, dq, tau) + foot forces.
void toMsgs(const LowState& state, const Frames& frames, sensor_msgs::Imu* imu, sensor_msgs::JointState* joints,
            FootForces* feet);
// Joints are taken by name (any order, extra joints ignored). Throws std::invalid_argument, one line naming
// the missing joint, when one of the 12 is not there or the message's arrays do not match its names.
LowState lowStateFrom(const sensor_msgs::Imu& imu, const sensor_msgs::JointState& joints, const FootForces* feet);
// Only q, dq, tau of *s, by name as above.
void jointsFrom(const sensor_msgs::JointState& joints, LowState* s);

LowCmd fromMsg(const LowCmdStamped& msg);
LowCmdStamped toMsg(const LowCmdStamped::_header_type& header, const LowCmd& cmd);

VelocityCommand fromTwist(const geometry_msgs::Twist& twist);
geometry_msgs::Twist toTwist(const VelocityCommand& cmd);

BodyEstimate toMsg(const EstimationOutput& est, const Frames& frames);
EstimationOutput fromMsg(const BodyEstimate& msg);
// The traction fields of BodyEstimate.
void setTraction(const TractionEstimate& traction, bool enabled, BodyEstimate* msg);
TractionEstimate tractionFrom(const BodyEstimate& msg);
// REP-105 odometry: pose in odom, twist in the base frame (= trunk's axes).
nav_msgs::Odometry toOdometry(const BodyState& body, const Frames& frames);

GaitSchedule toMsg(const GaitOutput& gait);
GaitOutput fromMsg(const GaitSchedule& msg);

DesiredState toMsg(const DesiredSample& desired, const Frames& frames);
DesiredSample fromMsg(const DesiredState& msg);

AdaptiveStateStamped toMsg(const AdaptiveOutput& adaptive, bool enabled);
geometry_msgs::WrenchStamped toWrench(const AdaptiveOutput& adaptive, const Frames& frames);

GroundReactionForces toMsg(const MpcStageOutput& mpc, const Frames& frames);
MpcStageOutput fromMsg(const GroundReactionForces& msg);

MpcPlanStamped toMsg(const MpcPlan& plan, const Frames& frames);
// Throws std::invalid_argument unless force and contact have 4 entries per row; resizes *plan only when
// the number of rows changes.
void fromMsg(const MpcPlanStamped& msg, MpcPlan* plan);

// Ground truth (sim) as REP-105 odometry of the trunk, and back (for metrics).
nav_msgs::Odometry toOdometry(const GroundTruth& truth, const Frames& frames);

// The simulator's ground truth as the graph's messages (metrics, rviz), all stamped `stamp`: the trunk's
// odometry, the object's pose and whether it touches the head. Shared pointers: zero-copy to nodelets.
struct TruthMsgs {
  nav_msgs::OdometryPtr odom;
  geometry_msgs::PoseStampedPtr object;
  ObjectContactPtr contact;
};
TruthMsgs toTruthMsgs(const GroundTruth& truth, const ros::Time& stamp, const Frames& frames);
GroundTruth groundTruthFrom(const nav_msgs::Odometry& odom, const geometry_msgs::Pose* object);

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
