// The nodes read sensor_msgs/JointState by name (Conversions: lowStateFrom, jointsFrom): a message with the
// joints shuffled, or among other joints, gives the same LowState as one in SDK motor order; a message
// without one of the 12 is refused with one line naming it.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "adaptive_locomanip/ros/Conversions.h"

using namespace adaptive_locomanip;
using namespace adaptive_locomanip::ros_nodes;

namespace {

// Distinct values per joint and field, so a mix-up of any two shows.
sensor_msgs::JointState sdkOrderMessage() {
  sensor_msgs::JointState m;
  m.name = jointNames();
  for (int i = 0; i < kNumJoints; ++i) {
    m.position.push_back(0.1 * i - 0.5);
    m.velocity.push_back(1.0 + i);
    m.effort.push_back(-2.0 * i);
  }
  return m;
}

// Entry k of the result is entry order[k] of m.
sensor_msgs::JointState permuted(const sensor_msgs::JointState& m, const std::vector<int>& order) {
  sensor_msgs::JointState p;
  for (int k : order) {
    p.name.push_back(m.name[k]);
    p.position.push_back(m.position[k]);
    p.velocity.push_back(m.velocity[k]);
    p.effort.push_back(m.effort[k]);
  }
  return p;
}

sensor_msgs::Imu imuAt(double t) {
  sensor_msgs::Imu imu;
  imu.header.stamp = ros::Time(t);
  imu.orientation.w = 1.0;
  return imu;
}

void expectSameJoints(const LowState& a, const LowState& b) {
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(a.q[i], b.q[i]) << i;
    EXPECT_EQ(a.dq[i], b.dq[i]) << i;
    EXPECT_EQ(a.tau[i], b.tau[i]) << i;
  }
}

std::string errorOf(const sensor_msgs::JointState& m) {
  try {
    lowStateFrom(imuAt(0.0), m, nullptr);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(JointStateByName, SdkOrderTakenAsIs) {
  const sensor_msgs::JointState m = sdkOrderMessage();
  const LowState s = lowStateFrom(imuAt(0.25), m, nullptr);
  EXPECT_EQ(s.time, 0.25);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(s.q[i], m.position[i]);
    EXPECT_EQ(s.dq[i], m.velocity[i]);
    EXPECT_EQ(s.tau[i], m.effort[i]);
  }
}

TEST(JointStateByName, ShuffledOrderGivesTheSameState) {
  const sensor_msgs::JointState m = sdkOrderMessage();
  const LowState ordered = lowStateFrom(imuAt(0.0), m, nullptr);
  // Alphabetical, as some drivers publish: FL_calf, FL_hip, FL_thigh, FR_calf, ...
  std::vector<int> alpha(kNumJoints);
  std::iota(alpha.begin(), alpha.end(), 0);
  std::sort(alpha.begin(), alpha.end(), [&](int a, int b) { return m.name[a] < m.name[b]; });
  ASSERT_EQ(m.name[alpha[0]], "FL_calf_joint");
  expectSameJoints(lowStateFrom(imuAt(0.0), permuted(m, alpha), nullptr), ordered);
  // Reversed.
  std::vector<int> rev(alpha.size());
  std::iota(rev.rbegin(), rev.rend(), 0);
  expectSameJoints(lowStateFrom(imuAt(0.0), permuted(m, rev), nullptr), ordered);
  // Leg-major to joint-major (all hips, all thighs, all calves).
  std::vector<int> by_part;
  for (int part = 0; part < kJointsPerLeg; ++part) {
    for (int leg = 0; leg < kNumLegs; ++leg) by_part.push_back(kJointsPerLeg * leg + part);
  }
  LowState joints_only;
  jointsFrom(permuted(m, by_part), &joints_only);
  expectSameJoints(joints_only, ordered);
}

TEST(JointStateByName, OtherJointsAreIgnoredAndEffortIsOptional) {
  sensor_msgs::JointState m = sdkOrderMessage();
  const LowState ordered = lowStateFrom(imuAt(0.0), m, nullptr);
  m.name.insert(m.name.begin(), "arm_joint");
  m.position.insert(m.position.begin(), 9.0);
  m.velocity.insert(m.velocity.begin(), 9.0);
  m.effort.insert(m.effort.begin(), 9.0);
  expectSameJoints(lowStateFrom(imuAt(0.0), m, nullptr), ordered);
  m.effort.clear();
  const LowState no_effort = lowStateFrom(imuAt(0.0), m, nullptr);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(no_effort.q[i], ordered.q[i]);
    EXPECT_EQ(no_effort.tau[i], 0.0);
  }
}

TEST(JointStateByName, BadMessagesGiveOneLineNamingTheProblem) {
  sensor_msgs::JointState m = sdkOrderMessage();
  m.name[10] = "RL_knee_joint";  // RL_thigh_joint missing
  EXPECT_EQ(errorOf(m), "joint_state: no joint RL_thigh_joint");
  m = sdkOrderMessage();
  m.name.clear();
  EXPECT_EQ(errorOf(m), "joint_state: 0 names but 12 positions and 12 velocities");
  m = sdkOrderMessage();
  m.velocity.pop_back();
  EXPECT_EQ(errorOf(m), "joint_state: 12 names but 12 positions and 11 velocities");
  m = sdkOrderMessage();
  m.effort.resize(3);
  EXPECT_EQ(errorOf(m), "joint_state: 12 names but 3 efforts (0 or one per name)");
}
