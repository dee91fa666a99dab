// FaultHold: the safe command after a lost controller (the joint-PD stand, damping once fallen) and its
// record (first safe step, lowest trunk, largest tilt, largest predicted torque), by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/scenario/FaultHold.h"

using namespace adaptive_locomanip;

namespace {
class FaultHoldTest : public ::testing::Test {
 protected:
  RobotParams params_ = RobotParams::load(test::sourcePath("config/a1.yaml"));
  ControllerSettings settings_ =
      ControllerSettings::load(yaml::loadFile(test::sourcePath("config/controller.yaml")), "trot");
  TerrainSpec flat_;

  LowState atStandPose() const {
    LowState s;
    for (int leg = 0; leg < kNumLegs; ++leg) s.q.segment<3>(3 * leg) = params_.stand_pose;
    return s;
  }
  static GroundTruth trunkAt(double z, double pitch = 0.0) {
    GroundTruth g;
    g.pos = Vec3(0.5, 0.0, z);
    g.quat = Quat(Eigen::AngleAxisd(pitch, Vec3::UnitY()));
    return g;
  }
};
}  // namespace

TEST_F(FaultHoldTest, StandsAndRecordsTheWorstOfTheHold) {
  FaultHold hold(params_, settings_, flat_, 1.233);
  LowState s = atStandPose();
  LowCmd cmd = hold.command(1.234, s, trunkAt(0.30));
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_DOUBLE_EQ(cmd.motor[i].q, params_.stand_pose[i % kJointsPerLeg]);
    EXPECT_DOUBLE_EQ(cmd.motor[i].kp, settings_.safety.stand_kp);
    EXPECT_DOUBLE_EQ(cmd.motor[i].kd, settings_.safety.stand_kd);
    EXPECT_DOUBLE_EQ(cmd.motor[i].tau, 0.0);
  }
  EXPECT_DOUBLE_EQ(hold.summary().t_safe, 1.234);
  EXPECT_DOUBLE_EQ(hold.summary().tau_command_max, 0.0);  // at the stand pose, at rest
  // A calf 0.1 rad off its target moving at 2 rad/s: kp 0.1 + kd 2 (both against it).
  s.q[2] += 0.1;
  s.dq[2] = 2.0;
  hold.command(1.235, s, trunkAt(0.27, 0.2));
  const double expected = settings_.safety.stand_kp * 0.1 + settings_.safety.stand_kd * 2.0;
  EXPECT_NEAR(hold.summary().tau_command_max, expected, 1e-12);
  EXPECT_NEAR(hold.summary().trunk_height_min, 0.27, 1e-12);
  EXPECT_NEAR(hold.summary().tilt_max, 0.2, 1e-9);
  EXPECT_NEAR(hold.summary().held_s, 2 * settings_.dt, 1e-12);
  EXPECT_FALSE(hold.summary().fell);
  EXPECT_DOUBLE_EQ(hold.summary().t_last_command, 1.233);
}

TEST_F(FaultHoldTest, DampsOnceFallen) {
  FaultHold hold(params_, settings_, flat_, 0.0);
  const LowCmd cmd = hold.command(0.001, atStandPose(), trunkAt(0.10));  // under the 0.15 m fall height
  EXPECT_TRUE(hold.summary().fell);
  EXPECT_EQ(hold.summary().damped_steps, 1);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_DOUBLE_EQ(cmd.motor[i].kp, 0.0);
    EXPECT_DOUBLE_EQ(cmd.motor[i].kd, settings_.safety.damping_kd);
  }
}
