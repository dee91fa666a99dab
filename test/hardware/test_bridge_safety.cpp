// The bridge's safety layer (BridgeCore: ModeMachine + Watchdogs + CommandLimiter + PowerGuard) against
// hand-derived cases on a 1 kHz tick: each watchdog fires at the tick it must and not one before, every
// clamp gives the number worked out by hand, transitions are allowed or refused with a reason, the
// stand-up interpolation hits its endpoints, the e-stop latches.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/hardware/BridgeCore.h"

using namespace adaptive_locomanip;

namespace {

constexpr double kDt = 0.001;  // s, the bridge's 1 kHz tick

class BridgeSafety : public ::testing::Test {
 protected:
  RobotParams params_ = RobotParams::load(test::sourcePath("config/a1.yaml"));
  HardwareSettings settings_ = HardwareSettings::loadFile(test::sourcePath("config/hardware.yaml"), params_);

  // A lying A1 (trunk level, legs folded) whose clock is `t`.
  LowState lying(double t) const {
    LowState s;
    s.time = t;
    for (int leg = 0; leg < kNumLegs; ++leg) s.q.segment<3>(3 * leg) = Vec3(0.0, 1.2, -2.6);
    return s;
  }
  LowState standing(double t) const {
    LowState s = lying(t);
    s.q = settings_.stand_up.pose;
    return s;
  }
  static LowCmd torqueCommand(double tau) {
    LowCmd c;
    for (MotorCmd& m : c.motor) m.tau = tau;
    return c;
  }
  static void expectDamping(const LowCmd& cmd, double kd) {
    for (const MotorCmd& m : cmd.motor) {
      EXPECT_EQ(m.kp, 0.0);
      EXPECT_EQ(m.kd, kd);
      EXPECT_EQ(m.tau, 0.0);
      EXPECT_EQ(m.dq, 0.0);
    }
  }
  // Brings `core` from Passive to Walk at time t0 + stand_up.duration, ticking at kDt; returns the time.
  double walk(BridgeCore* core, double t0, const LowCmd& cmd) {
    core->tick(t0, lying(t0), nullptr, 0.0);
    EXPECT_TRUE(core->request(BridgeMode::StandUp, t0).accepted);
    const long n = std::lround(settings_.stand_up.duration / kDt);
    double t = t0;
    for (long k = 1; k <= n; ++k) {
      t = t0 + k * kDt;
      core->tick(t, standing(t), &cmd, t);
    }
    const Transition tr = core->request(BridgeMode::Walk, t);
    EXPECT_TRUE(tr.accepted) << tr.reason;
    return t;
  }
};

}  // namespace

TEST_F(BridgeSafety, ShippedConfigHasTheIssuesNumbers) {
  EXPECT_DOUBLE_EQ(settings_.watchdog.command_timeout, 0.010);
  EXPECT_DOUBLE_EQ(settings_.limits.torque_limit, 33.5);  // a1.joints.torque_limit
  EXPECT_DOUBLE_EQ(settings_.limits.joint_min[2], -2.69653);
  EXPECT_DOUBLE_EQ(settings_.stand_up.pose[4], 0.9);
}

TEST_F(BridgeSafety, StartsPassiveWithUnitreeGuidesDamping) {
  BridgeCore core(settings_);
  const LowCmd torque = torqueCommand(5.0);
  const LowCmd out = core.tick(0.0, lying(0.0), &torque, 0.0);
  EXPECT_EQ(core.mode(), BridgeMode::Passive);
  expectDamping(out, settings_.passive_kd);  // the controller's command does not pass
}

TEST_F(BridgeSafety, TransitionsAllowedAndRefused) {
  BridgeCore core(settings_);
  // Before any state: nothing to stand up from.
  Transition t = core.request(BridgeMode::StandUp, 0.0);
  EXPECT_FALSE(t.accepted);
  EXPECT_NE(t.reason.find("no robot state"), std::string::npos) << t.reason;
  core.tick(0.0, lying(0.0), nullptr, 0.0);
  t = core.request(BridgeMode::Walk, 0.0);
  EXPECT_FALSE(t.accepted);
  EXPECT_NE(t.reason.find("only from a completed stand_up"), std::string::npos) << t.reason;
  EXPECT_NE(core.status().last_reason.find("request walk refused"), std::string::npos);
  EXPECT_TRUE(core.request(BridgeMode::StandUp, 0.0).accepted);
  // Walk before the stand-up has completed: refused; at its end without a controller command: refused.
  core.tick(0.5, standing(0.5), nullptr, 0.0);
  t = core.request(BridgeMode::Walk, 0.5);
  EXPECT_FALSE(t.accepted);
  EXPECT_NE(t.reason.find("not completed"), std::string::npos) << t.reason;
  const double end = settings_.stand_up.duration;
  core.tick(end, standing(end), nullptr, 0.0);
  t = core.request(BridgeMode::Walk, end);
  EXPECT_FALSE(t.accepted);
  EXPECT_NE(t.reason.find("no fresh controller command"), std::string::npos) << t.reason;
  const LowCmd cmd = torqueCommand(1.0);
  core.tick(end + kDt, standing(end + kDt), &cmd, end + kDt);
  EXPECT_TRUE(core.request(BridgeMode::Walk, end + kDt).accepted);
  // Walk -> Passive would drop the robot: refused. Walk -> StandUp -> Passive is the way down.
  t = core.request(BridgeMode::Passive, end + kDt);
  EXPECT_FALSE(t.accepted);
  EXPECT_EQ(core.mode(), BridgeMode::Walk);
  EXPECT_TRUE(core.request(BridgeMode::StandUp, end + kDt).accepted);
  EXPECT_TRUE(core.request(BridgeMode::Passive, end + kDt).accepted);
  // Damping from anywhere; it latches: only Passive leaves it.
  EXPECT_TRUE(core.request(BridgeMode::Damping, end + kDt).accepted);
  t = core.request(BridgeMode::StandUp, end + kDt);
  EXPECT_FALSE(t.accepted);
  EXPECT_NE(t.reason.find("latched"), std::string::npos) << t.reason;
  EXPECT_TRUE(core.request(BridgeMode::Passive, end + kDt).accepted);
  EXPECT_EQ(core.mode(), BridgeMode::Passive);
}

TEST_F(BridgeSafety, StandUpInterpolatesFromTheMeasuredPoseToTheStandPose) {
  BridgeCore core(settings_);
  const LowState start = lying(0.0);
  core.tick(0.0, start, nullptr, 0.0);
  ASSERT_TRUE(core.request(BridgeMode::StandUp, 0.0).accepted);
  const double T = settings_.stand_up.duration;
  // Start: the measured pose. Middle: halfway. End and after: the stand pose, held.
  const LowCmd c0 = core.tick(0.0, start, nullptr, 0.0);
  const LowState mid_state = lying(0.5 * T);
  const LowCmd c_mid = core.tick(0.5 * T, mid_state, nullptr, 0.0);
  // (Measured at the stand pose from here: the gains are then not scaled by the torque limit.)
  const LowCmd c_end = core.tick(T, standing(T), nullptr, 0.0);
  const LowCmd c_after = core.tick(T + 1.0, standing(T + 1.0), nullptr, 0.0);
  for (int i = 0; i < kNumJoints; ++i) {
    const double q0 = start.q[i], q1 = settings_.stand_up.pose[i];
    EXPECT_NEAR(c0.motor[i].q, q0, 1e-12) << i;
    EXPECT_NEAR(c_mid.motor[i].q, 0.5 * (q0 + q1), 1e-12) << i;
    EXPECT_NEAR(c_end.motor[i].q, q1, 1e-12) << i;
    EXPECT_NEAR(c_after.motor[i].q, q1, 1e-12) << i;
    EXPECT_EQ(c_end.motor[i].kp, settings_.stand_up.kp[i % 3]);
    EXPECT_EQ(c_end.motor[i].kd, settings_.stand_up.kd[i % 3]);
    EXPECT_EQ(c_end.motor[i].tau, 0.0);
  }
  EXPECT_EQ(core.mode(), BridgeMode::StandUp);
}

TEST_F(BridgeSafety, WalkPassesTheControllersCommand) {
  BridgeCore core(settings_);
  const LowCmd cmd = torqueCommand(2.0);
  const double t = walk(&core, 0.0, cmd);
  const LowCmd out = core.tick(t + kDt, standing(t + kDt), &cmd, t + kDt);
  EXPECT_EQ(core.mode(), BridgeMode::Walk);
  for (const MotorCmd& m : out.motor) EXPECT_EQ(m.tau, 2.0);
}

TEST_F(BridgeSafety, CommandWatchdogFiresAtTheFirstTickPastTenMilliseconds) {
  BridgeCore core(settings_);
  const LowCmd cmd = torqueCommand(2.0);
  const double t0 = walk(&core, 0.0, cmd);
  // The last command is stamped t0; the robot state keeps coming. Ticks t0 + 1 ms ... t0 + 10 ms pass
  // (age <= 10 ms), t0 + 11 ms damps.
  for (int k = 1; k <= 10; ++k) {
    const double t = t0 + k * kDt;
    const LowCmd out = core.tick(t, standing(t), &cmd, t0);
    ASSERT_EQ(core.mode(), BridgeMode::Walk) << "tripped early at k = " << k << ": " << core.status().last_reason;
    EXPECT_EQ(out.motor[0].tau, 2.0);
  }
  const double t = t0 + 11 * kDt;
  const LowCmd out = core.tick(t, standing(t), &cmd, t0);
  EXPECT_EQ(core.mode(), BridgeMode::Damping);
  expectDamping(out, settings_.damping_kd);
  EXPECT_NE(core.status().last_reason.find("controller command"), std::string::npos) << core.status().last_reason;
  EXPECT_DOUBLE_EQ(core.status().last_reason_time, t);
  // Latched: a fresh command does not bring Walk back.
  core.tick(t + kDt, standing(t + kDt), &cmd, t + kDt);
  EXPECT_EQ(core.mode(), BridgeMode::Damping);
}

TEST_F(BridgeSafety, StaleStateWatchdogFiresAtTheFirstTickPastTenMilliseconds) {
  BridgeCore core(settings_);
  const LowCmd cmd = torqueCommand(2.0);
  const double t0 = walk(&core, 0.0, cmd);
  // The robot's clock stops at t0 (same state again and again) while commands stay fresh.
  const LowState frozen = standing(t0);
  for (int k = 1; k <= 10; ++k) {
    const double t = t0 + k * kDt;
    core.tick(t, frozen, &cmd, t);
    ASSERT_EQ(core.mode(), BridgeMode::Walk) << "tripped early at k = " << k;
  }
  core.tick(t0 + 11 * kDt, frozen, &cmd, t0 + 11 * kDt);
  EXPECT_EQ(core.mode(), BridgeMode::Damping);
  EXPECT_NE(core.status().last_reason.find("stale"), std::string::npos) << core.status().last_reason;
}

TEST_F(BridgeSafety, StaleStateAlsoStopsAStandUpAndRefusesOne) {
  BridgeCore core(settings_);
  const LowState frozen = lying(0.0);
  core.tick(0.0, frozen, nullptr, 0.0);
  core.tick(0.011, frozen, nullptr, 0.0);
  EXPECT_FALSE(core.request(BridgeMode::StandUp, 0.011).accepted);
  core.tick(0.012, lying(0.012), nullptr, 0.0);
  ASSERT_TRUE(core.request(BridgeMode::StandUp, 0.012).accepted);
  const LowState frozen2 = lying(0.012);
  core.tick(0.022, frozen2, nullptr, 0.0);
  EXPECT_EQ(core.mode(), BridgeMode::StandUp);
  core.tick(0.023, frozen2, nullptr, 0.0);
  EXPECT_EQ(core.mode(), BridgeMode::Damping);
}

TEST_F(BridgeSafety, TiltBeyondTheLimitDampsJustPastIt) {
  BridgeCore core(settings_);
  const LowCmd cmd = torqueCommand(0.0);
  const double t0 = walk(&core, 0.0, cmd);
  const double limit = settings_.watchdog.max_tilt;
  // About an axis in the horizontal plane: the tilt is the rotation angle.
  const Vec3 axis = Vec3(1.0, 1.0, 0.0).normalized();
  LowState s = standing(t0 + kDt);
  s.imu_quat = Quat(Eigen::AngleAxisd(limit - 1e-6, axis));
  core.tick(t0 + kDt, s, &cmd, t0 + kDt);
  EXPECT_EQ(core.mode(), BridgeMode::Walk);
  s = standing(t0 + 2 * kDt);
  s.imu_quat = Quat(Eigen::AngleAxisd(limit + 1e-6, axis));
  core.tick(t0 + 2 * kDt, s, &cmd, t0 + 2 * kDt);
  EXPECT_EQ(core.mode(), BridgeMode::Damping);
  EXPECT_NE(core.status().last_reason.find("tilted"), std::string::npos) << core.status().last_reason;
  EXPECT_NEAR(trunkTilt(Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY()))), 0.3, 1e-12);
  // A yaw does not tilt.
  EXPECT_NEAR(trunkTilt(Quat(Eigen::AngleAxisd(2.0, Vec3::UnitZ()))), 0.0, 1e-7);
}

TEST_F(BridgeSafety, NonFiniteCommandOrStateDamps) {
  {
    BridgeCore core(settings_);
    LowCmd cmd = torqueCommand(0.0);
    const double t0 = walk(&core, 0.0, cmd);
    cmd.motor[7].kd = std::numeric_limits<double>::quiet_NaN();
    const LowCmd out = core.tick(t0 + kDt, standing(t0 + kDt), &cmd, t0 + kDt);
    EXPECT_EQ(core.mode(), BridgeMode::Damping);
    expectDamping(out, settings_.damping_kd);
    EXPECT_NE(core.status().last_reason.find("motor[7].kd"), std::string::npos) << core.status().last_reason;
  }
  {
    BridgeCore core(settings_);
    const LowCmd cmd = torqueCommand(0.0);
    const double t0 = walk(&core, 0.0, cmd);
    LowState s = standing(t0 + kDt);
    s.dq[3] = std::numeric_limits<double>::infinity();
    core.tick(t0 + kDt, s, &cmd, t0 + kDt);
    EXPECT_EQ(core.mode(), BridgeMode::Damping);
    EXPECT_NE(core.status().last_reason.find("dq[3]"), std::string::npos) << core.status().last_reason;
  }
}

TEST_F(BridgeSafety, MeasuredJointBeyondItsRangeByTheOverrunInWalkDamps) {
  BridgeCore core(settings_);
  const LowCmd cmd = torqueCommand(0.0);
  const double t0 = walk(&core, 0.0, cmd);
  const double over = settings_.limits.joint_overrun;
  LowState s = standing(t0 + kDt);
  s.q[5] = settings_.limits.joint_max[5] + over - 1e-6;  // FL calf on its stop (knee straight): fine
  core.tick(t0 + kDt, s, &cmd, t0 + kDt);
  EXPECT_EQ(core.mode(), BridgeMode::Walk);
  s = standing(t0 + 2 * kDt);
  s.q[5] = settings_.limits.joint_min[5] - over - 1e-6;  // beyond what the stop allows
  core.tick(t0 + 2 * kDt, s, &cmd, t0 + 2 * kDt);
  EXPECT_EQ(core.mode(), BridgeMode::Damping);
  EXPECT_NE(core.status().last_reason.find("joint 5"), std::string::npos) << core.status().last_reason;
}

TEST_F(BridgeSafety, EstopDampsAtOnceAndLatchesUntilPassive) {
  BridgeCore core(settings_);
  const LowCmd cmd = torqueCommand(3.0);
  const double t0 = walk(&core, 0.0, cmd);
  expectDamping(core.estop(t0 + 0.0005), settings_.damping_kd);  // to send at once
  EXPECT_EQ(core.mode(), BridgeMode::Damping);
  EXPECT_TRUE(core.status().estop_latched);
  EXPECT_EQ(core.status().last_reason, "e-stop");
  // The very next tick damps, and every later one, whatever the controller sends.
  for (int k = 1; k <= 5; ++k) {
    const double t = t0 + k * kDt;
    expectDamping(core.tick(t, standing(t), &cmd, t), settings_.damping_kd);
  }
  EXPECT_FALSE(core.request(BridgeMode::StandUp, t0 + 5 * kDt).accepted);
  EXPECT_FALSE(core.request(BridgeMode::Walk, t0 + 5 * kDt).accepted);
  EXPECT_TRUE(core.status().estop_latched);
  ASSERT_TRUE(core.request(BridgeMode::Passive, t0 + 5 * kDt).accepted);
  EXPECT_FALSE(core.status().estop_latched);
  expectDamping(core.tick(t0 + 6 * kDt, standing(t0 + 6 * kDt), &cmd, t0 + 6 * kDt), settings_.passive_kd);
}

// ---- CommandLimiter and PowerGuard on their own ----

TEST_F(BridgeSafety, FeedForwardTorqueIsClampedToTheLimit) {
  const CommandLimiter limiter(settings_.limits);
  LowCmd cmd = torqueCommand(50.0);
  cmd.motor[1].tau = -40.0;
  cmd.motor[2].tau = 33.0;
  LimitReport r;
  const LowCmd out = limiter.apply(cmd, standing(0.0), &r);
  EXPECT_EQ(out.motor[0].tau, 33.5);
  EXPECT_EQ(out.motor[1].tau, -33.5);
  EXPECT_EQ(out.motor[2].tau, 33.0);  // inside: untouched
  EXPECT_EQ(r.torque_clamps, 11);
}

TEST_F(BridgeSafety, PredictedPdTorqueBeyondTheLimitScalesTheGains) {
  const CommandLimiter limiter(settings_.limits);
  LowState s = standing(0.0);
  s.q[4] = 0.5;   // FL thigh
  s.dq[4] = 1.0;
  LowCmd cmd;
  MotorCmd& m = cmd.motor[4];
  m.q = 1.0;      // inside the range
  m.kp = 100.0;   // kp (q - q_m) = 50
  m.kd = 2.0;     // kd (0 - dq_m) = -2
  m.tau = 19.0;   // total 67 N m -> scale 33.5 / 67 = 0.5
  LimitReport r;
  const LowCmd out = limiter.apply(cmd, s, &r);
  EXPECT_DOUBLE_EQ(out.motor[4].kp, 50.0);
  EXPECT_DOUBLE_EQ(out.motor[4].kd, 1.0);
  EXPECT_DOUBLE_EQ(out.motor[4].tau, 9.5);
  EXPECT_DOUBLE_EQ(out.motor[4].q, 1.0);
  EXPECT_DOUBLE_EQ(predictedTorque(out.motor[4], s.q[4], s.dq[4]), 33.5);
  EXPECT_EQ(r.torque_clamps, 1);
  EXPECT_DOUBLE_EQ(r.power, 33.5 * 1.0);  // |tau dq| summed, only motor 4 moves
}

TEST_F(BridgeSafety, PositionTargetsStayJointMarginInsideTheRanges) {
  const CommandLimiter limiter(settings_.limits);
  const double margin = settings_.limits.joint_margin;
  LowState s = standing(0.0);
  LowCmd cmd;
  for (int i = 0; i < kNumJoints; ++i) {
    cmd.motor[i].q = s.q[i];
    cmd.motor[i].kp = 1.0;  // small: no torque clamp in play
  }
  cmd.motor[2].q = -3.0;           // FR calf below -2.69653
  cmd.motor[6].q = 0.9;            // RR hip above 0.802851
  cmd.motor[9].q = 5.0;            // RL hip, kp 0 below: a torque-only motor's q is not a target
  cmd.motor[9].kp = 0.0;
  LimitReport r;
  const LowCmd out = limiter.apply(cmd, s, &r);
  EXPECT_DOUBLE_EQ(out.motor[2].q, -2.69653 + margin);
  EXPECT_DOUBLE_EQ(out.motor[6].q, 0.802851 - margin);
  EXPECT_DOUBLE_EQ(out.motor[9].q, 5.0);
  EXPECT_DOUBLE_EQ(out.motor[0].q, 0.0);
  EXPECT_EQ(r.position_clamps, 2);
}

TEST_F(BridgeSafety, PowerGuardTripsAfterTheTripTimeNotBefore) {
  LimitSettings lim = settings_.limits;
  lim.power_limit = 100.0;
  lim.power_trip_time = 0.005;
  PowerGuard guard(lim);
  EXPECT_FALSE(guard.update(0.000, 100.0));  // at the limit: not over
  // Over from t = 1 ms: ticks 1..5 ms are within 5 ms of the first, 6 ms is the first at 5 ms.
  for (int k = 1; k <= 5; ++k) EXPECT_FALSE(guard.update(k * kDt, 150.0)) << k;
  EXPECT_TRUE(guard.update(6 * kDt, 150.0));
  // A dip below the limit restarts the count.
  PowerGuard g2(lim);
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(g2.update(k * kDt, 150.0));
  EXPECT_FALSE(g2.update(4 * kDt, 50.0));
  for (int k = 5; k < 10; ++k) EXPECT_FALSE(g2.update(k * kDt, 150.0)) << k;
  EXPECT_TRUE(g2.update(10 * kDt, 150.0));
}

TEST_F(BridgeSafety, PowerAboveTheLimitInWalkDamps) {
  HardwareSettings hs = settings_;
  hs.limits.power_limit = 100.0;
  hs.limits.power_trip_time = 0.002;
  BridgeCore core(hs);
  const LowCmd cmd = torqueCommand(10.0);
  const double t0 = walk(&core, 0.0, cmd);
  // 12 motors x 10 N m x 1 rad/s = 120 W > 100 W from t0 + 1 ms: damping at t0 + 3 ms, not at + 2 ms.
  for (int k = 1; k <= 3; ++k) {
    LowState s = standing(t0 + k * kDt);
    s.dq.setConstant(1.0);
    core.tick(t0 + k * kDt, s, &cmd, t0 + k * kDt);
    EXPECT_DOUBLE_EQ(core.status().limits.power, 120.0) << k;
    EXPECT_EQ(core.mode(), k < 3 ? BridgeMode::Walk : BridgeMode::Damping) << k;
  }
  EXPECT_NE(core.status().last_reason.find("power"), std::string::npos) << core.status().last_reason;
}

TEST_F(BridgeSafety, StartWalkingOnlyFromAnUnlatchedPassiveAndKeepsEveryProtection) {
  // link:=sim resets the robot standing and starts in Walk; the protections are those of Walk.
  BridgeCore core(settings_);
  core.startWalking();
  EXPECT_EQ(core.mode(), BridgeMode::Walk);
  const LowCmd cmd = torqueCommand(1.0);
  EXPECT_EQ(core.tick(0.0, standing(0.0), &cmd, 0.0).motor[0].tau, 1.0);
  // The command watchdog still fires: 11 ms without a new command.
  expectDamping(core.tick(0.011, standing(0.011), &cmd, 0.0), settings_.damping_kd);
  EXPECT_EQ(core.mode(), BridgeMode::Damping);
  // From the latched damping (and after an e-stop) it does nothing.
  core.startWalking();
  EXPECT_EQ(core.mode(), BridgeMode::Damping);
  BridgeCore stopped(settings_);
  stopped.estop(0.0);
  ASSERT_TRUE(stopped.request(BridgeMode::Passive, 0.0).accepted);
  stopped.startWalking();
  EXPECT_EQ(stopped.mode(), BridgeMode::Walk);  // reset to Passive clears the latch: allowed again
}
