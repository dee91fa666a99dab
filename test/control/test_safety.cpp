// Bad input and unsafe states: a NaN or out-of-range command is refused naming the field and the
// previous command is kept; a tipped-over robot goes to pure joint damping.
#include <gtest/gtest.h>

#include <cmath>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/control/GaitStage.h"
#include "adaptive_locomanip/control/LocomotionController.h"
#include "adaptive_locomanip/model/LegKinematics.h"

using namespace adaptive_locomanip;

namespace {

class SafetyTest : public ::testing::Test {
 protected:
  RobotParams params_ = RobotParams::load(test::sourcePath("config/a1.yaml"));
  ControllerSettings settings_ =
      ControllerSettings::load(yaml::loadFile(test::sourcePath("config/controller.yaml")), "trot");

  // The robot standing in its stand pose, feet on the ground, at rest.
  LowState standing(const Quat& orientation = Quat::Identity()) const {
    LowState s;
    s.imu_quat = orientation;
    s.accel = orientation.inverse() * Vec3(0.0, 0.0, params_.gravity);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      s.q.segment<3>(3 * leg) = params_.stand_pose;
      s.foot_force[leg] = params_.totalMass() * params_.gravity / kNumLegs;
    }
    return s;
  }
};

void expectRefused(LocomotionController& c, const VelocityCommand& cmd, const std::string& field) {
  try {
    c.setCommand(cmd);
    ADD_FAILURE() << "accepted a bad command, expected an error naming " << field;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

}  // namespace

TEST_F(SafetyTest, BadCommandsAreRefusedNamingTheFieldAndThePreviousCommandStays) {
  LocomotionController c(params_, settings_);
  c.reset(standing());
  c.setCommand({0.3, 0.0, 0.1});
  expectRefused(c, {std::nan(""), 0.0, 0.0}, "command.vx");
  expectRefused(c, {0.0, std::nan(""), 0.0}, "command.vy");
  expectRefused(c, {0.0, 0.0, std::numeric_limits<double>::infinity()}, "command.yaw_rate");
  expectRefused(c, {settings_.safety.max_abs_vx + 0.1, 0.0, 0.0}, "command.vx");
  expectRefused(c, {0.0, -settings_.safety.max_abs_vy - 0.1, 0.0}, "command.vy");
  EXPECT_DOUBLE_EQ(c.desired().command().vx, 0.3);
  EXPECT_DOUBLE_EQ(c.desired().command().yaw_rate, 0.1);
}

TEST_F(SafetyTest, StandingRobotGetsFeedForwardTorquesThatCarryItsWeight) {
  LocomotionController c(params_, settings_);
  const LowState s = standing();
  c.reset(s);
  const LowCmd cmd = c.update(s);
  EXPECT_EQ(c.mode(), ControlMode::Walking);
  EXPECT_EQ(c.mpcStats().failures, 0);
  double fz = 0.0;
  for (const Vec3& f : c.groundForces()) fz += f.z();
  // The stand pose puts the trunk at ~0.27 m, below the 0.3 m target: the MPC holds the weight and lifts.
  EXPECT_GT(fz, params_.srb_mass * params_.gravity);
  EXPECT_LT(fz, 2.0 * params_.srb_mass * params_.gravity);
  // Stance legs: tau = J'(-R'f) (+ damping compensation, zero at rest); knees push (negative torque).
  const LegKinematics kin(params_);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 expected = kin.footJacobian(leg, params_.stand_pose).transpose() * (-c.groundForces()[leg]);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(cmd.motor[3 * leg + j].tau, expected[j], 1e-9) << legName(leg) << " joint " << j;
      EXPECT_LE(std::abs(cmd.motor[3 * leg + j].tau), params_.torque_limit);
      EXPECT_DOUBLE_EQ(cmd.motor[3 * leg + j].kp, 0.0);
    }
  }
}

TEST_F(SafetyTest, TippedOverRobotGoesToJointDampingAndStaysThere) {
  LocomotionController c(params_, settings_);
  c.reset(standing());
  c.update(standing());
  const Quat rolled(Eigen::AngleAxisd(settings_.safety.max_tilt + 0.2, Vec3::UnitX()));
  LowCmd cmd = c.update(standing(rolled));
  EXPECT_EQ(c.mode(), ControlMode::SafeDamping);
  for (int k = 0; k < 3; ++k) {
    for (const MotorCmd& m : cmd.motor) {
      EXPECT_DOUBLE_EQ(m.kp, 0.0);
      EXPECT_DOUBLE_EQ(m.tau, 0.0);
      EXPECT_DOUBLE_EQ(m.kd, settings_.safety.damping_kd);
    }
    cmd = c.update(standing());  // latched: upright again does not resume walking by itself
  }
  EXPECT_EQ(c.mode(), ControlMode::SafeDamping);
}

TEST_F(SafetyTest, StandHoldsEveryJointAtTheStandPose) {
  // The real-time mode's stale-plan command: joint PD to a1.yaml's stand_pose, no feed-forward.
  const LegController legs(params_, settings_);
  LowCmd cmd;
  legs.stand(&cmd);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_DOUBLE_EQ(cmd.motor[i].q, params_.stand_pose[i % kJointsPerLeg]) << i;
    EXPECT_DOUBLE_EQ(cmd.motor[i].dq, 0.0) << i;
    EXPECT_DOUBLE_EQ(cmd.motor[i].kp, settings_.safety.stand_kp) << i;
    EXPECT_DOUBLE_EQ(cmd.motor[i].kd, settings_.safety.stand_kd) << i;
    EXPECT_DOUBLE_EQ(cmd.motor[i].tau, 0.0) << i;
  }
  EXPECT_GT(settings_.safety.stand_kp, 0.0);
}

// Velocity limits changed at run time (GaitStage::setVelocityLimits, the gait node's dynamic_reconfigure):
// a command beyond the new limits is capped, the desired velocity follows the cap at control.max_accel,
// later commands are checked against the new limits, and a bad limit is refused by name (previous kept).
TEST_F(SafetyTest, NewVelocityLimitsCapTheCommandAndRefuseBeyondThem) {
  GaitStage stage(settings_);
  BodyState start;
  start.pos = Vec3(0.0, 0.0, 0.3);
  stage.reset(start);
  stage.setCommand({0.4, 0.2, 0.5});
  const int startup_ticks = static_cast<int>(std::lround(settings_.startup_time / settings_.dt));
  // The 0.4 m/s ramp takes 0.4 s at 1 m/s^2; 1 s of walking is past it.
  const int walk_ticks = static_cast<int>(std::lround(1.0 / settings_.dt));
  for (int k = 0; k < startup_ticks + walk_ticks; ++k) stage.update();
  EXPECT_NEAR(stage.desired().sample().heading_velocity.x(), 0.4, 1e-9);

  VelocityLimits limits = settings_.safety.velocityLimits();
  limits.max_abs_vx = 0.2;
  limits.max_abs_yaw_rate = 0.3;
  EXPECT_TRUE(stage.setVelocityLimits(limits));
  EXPECT_DOUBLE_EQ(stage.desired().command().vx, 0.2);
  EXPECT_DOUBLE_EQ(stage.desired().command().vy, 0.2);  // within max_abs_vy 0.3: unchanged
  EXPECT_DOUBLE_EQ(stage.desired().command().yaw_rate, 0.3);
  for (int k = 0; k < walk_ticks; ++k) stage.update();
  EXPECT_NEAR(stage.desired().command().vx, 0.2, 1e-12);
  EXPECT_NEAR(stage.desired().sample().heading_velocity.x(), 0.2, 1e-9);
  EXPECT_NEAR(stage.desired().sample().heading_velocity.y(), 0.2, 1e-9);

  try {
    stage.setCommand({0.25, 0.0, 0.0});
    ADD_FAILURE() << "accepted vx 0.25 beyond the new limit 0.2";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "command.vx");
  }
  EXPECT_FALSE(stage.setVelocityLimits(limits));  // the same limits again: nothing to cap

  VelocityLimits bad = limits;
  bad.max_abs_vy = std::nan("");
  try {
    stage.setVelocityLimits(bad);
    ADD_FAILURE() << "accepted a NaN limit";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "safety.max_abs_vy");
  }
  bad = limits;
  bad.max_abs_vx = VelocityLimits::kMaxSpeedLimit + 1.0;
  EXPECT_THROW(stage.setVelocityLimits(bad), ConfigError);
  EXPECT_EQ(stage.safety().max_abs_vx, 0.2);
  EXPECT_EQ(stage.safety().max_abs_vy, settings_.safety.max_abs_vy);
}
