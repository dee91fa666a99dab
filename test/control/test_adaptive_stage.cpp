// AdaptiveStage's steering by the heading error while pushing (docs/ARCHITECTURE.md "Keeping the box on
// the head"), its hold while the legs stand and F_b's traction bound with its margin from the live gains:
// hand cases on config/controller.yaml's settings.
#include <gtest/gtest.h>

#include <cmath>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/Rotation.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/control/AdaptiveStage.h"

using namespace adaptive_locomanip;

namespace {

ControllerSettings settings() {
  return ControllerSettings::load(yaml::loadFile(test::sourcePath("config/controller.yaml")), "trot");
}

// The desired heading, and the commanded velocity along it (0: standing, nothing commanded).
DesiredSample desiredAt(double yaw, double speed = 0.0) {
  DesiredSample d;
  d.yaw = yaw;
  d.velocity = rotationZ(yaw) * Vec3(speed, 0.0, 0.0);
  return d;
}

constexpr double kPushSpeed = 0.3;  // m/s, push_5kg's command

BodyState bodyAt(const Vec3& pos, double yaw) {
  BodyState b;
  b.pos = pos;
  b.rpy = Vec3(0.0, 0.0, yaw);
  return b;
}

}  // namespace

TEST(AdaptiveStage, NoSteeringWithoutAPushForce) {
  AdaptiveStage stage(settings());
  const double yaw_d = 0.5;
  for (int i = 0; i < 200; ++i) stage.update(bodyAt(Vec3::Zero(), yaw_d - 0.1), desiredAt(yaw_d), false);
  EXPECT_LT(std::abs(stage.output().state.theta_hat[0]), 1e-12);  // the robot is where it should be
  EXPECT_EQ(stage.steerOffset().norm(), 0.0);
}

TEST(AdaptiveStage, SteersTowardsTheHeadingErrorWhilePushing) {
  const ControllerSettings s = settings();
  const AdaptiveSettings& a = s.adaptive;
  ASSERT_GT(a.heading_steer_gain, 0.0);
  AdaptiveStage stage(s);
  const double yaw_d = 0.5;
  const Mat3 R = rotationZ(yaw_d);
  // Behind the desired position along the heading, the command running on: F_b grows beyond the gate.
  const Vec3 behind = R * Vec3(-0.25, 0.0, 0.0);
  int ticks = 0;
  while (!stage.steering() && ticks < 5000) {
    stage.update(bodyAt(behind, yaw_d), desiredAt(yaw_d, kPushSpeed), false);
    ++ticks;
  }
  ASSERT_LT(ticks, 5000);
  EXPECT_GE(stage.steerPushForce(), a.steer_min_push_force);
  const Vec3 before = stage.steerOffset();
  // Turned 0.1 rad to the right of the desired heading (as a box on the right turns it): the desired
  // position moves right, in the desired heading frame, at gain x 0.1 m/s.
  const int n = 100;
  for (int i = 0; i < n; ++i) stage.update(bodyAt(behind, yaw_d - 0.1), desiredAt(yaw_d, kPushSpeed), false);
  const Vec3 moved = R.transpose() * (stage.steerOffset() - before);
  EXPECT_NEAR(moved.x(), 0.0, 1e-12);
  EXPECT_NEAR(moved.y(), -a.heading_steer_gain * 0.1 * n * s.dt, 1e-9);
  stage.reset();
  EXPECT_EQ(stage.steerOffset().norm(), 0.0);
}

// A desired trajectory running on at 0.3 m/s (push_5kg's command) past a robot that pushes at 0.3 m/s and
// then stands still for 0.25 s (rostest a1_sim's MPC stall). `stood` says which ticks the legs stood.
struct StandRun {
  AdaptiveStage stage{settings()};
  double t = 0.0;
  double x = 0.0;  // robot position along the push
  static constexpr double kSpeed = 0.3;

  DesiredSample desired() const {
    DesiredSample d;
    d.position = Vec3(kSpeed * t, 0.0, 0.3);
    d.velocity = Vec3(kSpeed, 0.0, 0.0);
    return d;
  }
  // One tick: the robot at x, moving at v.
  const AdaptiveOutput& tick(double v, bool stood) {
    BodyState b = bodyAt(Vec3(x, 0.0, 0.3), 0.0);
    b.vel = Vec3(v, 0.0, 0.0);
    const AdaptiveOutput& out = stage.update(b, desired(), false, nullptr, stood);
    t += 0.001;
    x += v * 0.001;
    return out;
  }
};

TEST(AdaptiveStage, NothingIntegratesWhileTheLegsStandAndWalkingResumesFromTheSameError) {
  const int walk = 2000, stand = 250;
  StandRun run;
  run.x = -0.05;  // 5 cm behind: the law pushes (theta_hat grows)
  for (int i = 0; i < walk; ++i) run.tick(StandRun::kSpeed, false);
  const AdaptiveState before = run.stage.output().state;
  const Vec3 F_before = run.stage.output().F_b_world;
  ASSERT_GT(before.theta_hat[0], 0.0);
  for (int i = 0; i < stand; ++i) {
    const AdaptiveOutput& out = run.tick(0.0, true);
    ASSERT_EQ(out.F_b_world, F_before) << "tick " << i << " of the stand";
    ASSERT_EQ(out.state.theta_hat, before.theta_hat);
    ASSERT_EQ(out.state.m_hat, before.m_hat);
  }
  // The first tick walking again, the robot still at rest: the desired position ran 0.075 m on during the
  // stand, the law's did not (e as before), and the law's desired velocity is the robot's, returning to the
  // command's at control.max_accel: F_b goes on from its held value. Without that, -K_D s would have added
  // K_D x 0.3 m/s = 60 N at once.
  const AdaptiveOutput& resumed = run.tick(0.0, false);
  EXPECT_NEAR(resumed.state.e[0], before.e[0], 1e-3);
  EXPECT_NEAR(resumed.state.e_dot[0], 0.0, 1e-2);
  EXPECT_NEAR(resumed.F_b_world.x(), F_before.x(), 3.0);
  // Walking on at the command's speed: 0.3 s later the law's desired velocity is the command's again.
  for (int i = 0; i < 300; ++i) run.tick(StandRun::kSpeed, false);
  EXPECT_NEAR(run.stage.output().state.e_dot[0], 0.0, 1e-9);

  // What the hold prevents: the same stand fed to the law as walking (no legs_stood) winds it up.
  StandRun unheld;
  unheld.x = -0.05;
  for (int i = 0; i < walk; ++i) unheld.tick(StandRun::kSpeed, false);
  for (int i = 0; i < stand; ++i) unheld.tick(0.0, false);
  EXPECT_GT(unheld.stage.output().F_b_world.x(), F_before.x() + 20.0);
  EXPECT_LT(unheld.stage.output().state.e[0], before.e[0] - 0.07);
}

// F_b's bound from traction: the traction estimate's force_limit (mu_hat W_hat, here 30 N), plus on good
// ground (mu_hat at or above mpc.mu) the margin K_D x boundary_layer of the gains in force (200 x 0.07 = 14 N
// as shipped). A gain changed live (dynamic_reconfigure's path: setGains) moves the margin from the next
// tick on; on slippery ground there is no margin, whatever the gains. A robot 0.5 m behind its desired
// position asks -K_D s = 200 N, so F_b_x sits on the bound.
TEST(AdaptiveStage, TractionBoundFollowsTheLiveGainsMargin) {
  const ControllerSettings s = settings();
  ASSERT_DOUBLE_EQ(s.adaptive.K_D, 200.0);
  ASSERT_DOUBLE_EQ(s.adaptive.boundary_layer, 0.07);
  AdaptiveStage stage(s);
  TractionEstimate traction;
  traction.mu = s.mpc.mu;
  traction.force_limit = 30.0;
  const auto push = [&] {
    return stage.update(bodyAt(Vec3(-0.5, 0.0, 0.0), 0.0), desiredAt(0.0), false, &traction, false).F_b_world.x();
  };
  EXPECT_NEAR(stage.forceBound(traction), 44.0, 1e-12);
  EXPECT_NEAR(push(), 44.0, 1e-9);
  AdaptiveGains gains = stage.settings().gains();
  gains.K_D = 400.0;
  stage.setGains(gains);
  EXPECT_NEAR(stage.forceBound(traction), 58.0, 1e-12);
  EXPECT_NEAR(push(), 58.0, 1e-9);
  gains.boundary_layer = 0.1;
  stage.setGains(gains);
  EXPECT_NEAR(push(), 70.0, 1e-9);
  // Never beyond adaptive.force_max.
  traction.force_limit = 1000.0;
  EXPECT_DOUBLE_EQ(stage.forceBound(traction), s.adaptive.force_max);
  // Slippery ground (mu_hat below mpc.mu): force_limit alone, at either K_D.
  traction.mu = 0.8 * s.mpc.mu;
  traction.force_limit = 30.0;
  EXPECT_DOUBLE_EQ(stage.forceBound(traction), 30.0);
  EXPECT_LE(push(), 30.0 + 1e-9);
  gains.K_D = 200.0;
  stage.setGains(gains);
  EXPECT_DOUBLE_EQ(stage.forceBound(traction), 30.0);
  EXPECT_LE(push(), 30.0 + 1e-9);
}

TEST(AdaptiveStage, BaselineNeitherPushesNorSteers) {
  ControllerSettings s = settings();
  s.adaptive_enabled = false;
  AdaptiveStage stage(s);
  for (int i = 0; i < 100; ++i) stage.update(bodyAt(Vec3(-0.25, 0.0, 0.0), -0.1), desiredAt(0.0), false);
  EXPECT_EQ(stage.output().F_b_world.norm(), 0.0);
  EXPECT_EQ(stage.steerOffset().norm(), 0.0);
}

TEST(AdaptiveStage, NegativeSteerGainIsRefusedByName) {
  YAML::Node node = yaml::loadFile(test::sourcePath("config/controller.yaml"));
  node["adaptive"]["heading_steer_gain"] = -1.0;
  try {
    AdaptiveSettings::load(node["adaptive"], "adaptive");
    FAIL() << "accepted a negative heading_steer_gain";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("adaptive.heading_steer_gain"), std::string::npos) << e.what();
  }
}

// Hysteresis: engaged at steer_min_push_force, the steer holds while the learnt push force is between the
// two levels and releases below steer_release_push_force.
TEST(AdaptiveStage, SteerHoldsUntilThePushForceFallsBelowTheReleaseLevel) {
  ControllerSettings s = settings();
  s.adaptive.steer_min_learnt_force = s.adaptive.steer_release_learnt_force = 0.0;  // this gate only
  const AdaptiveSettings& a = s.adaptive;
  ASSERT_LT(a.steer_release_push_force, a.steer_min_push_force);
  AdaptiveStage stage(s);
  const auto pushForce = [&] { return stage.steerPushForce(); };
  int ticks = 0;
  while (pushForce() < a.steer_min_push_force && ticks < 5000) {
    stage.update(bodyAt(Vec3(-0.25, 0.0, 0.0), 0.0), desiredAt(0.0, kPushSpeed), false);
    ++ticks;
  }
  ASSERT_LT(ticks, 5000);
  EXPECT_TRUE(stage.steering());
  // Ahead of the desired position: F_b falls through the band, then below the release level.
  bool held_in_band = false;
  ticks = 0;
  while (pushForce() >= a.steer_release_push_force && ticks < 5000) {
    stage.update(bodyAt(Vec3(0.25, 0.0, 0.0), 0.0), desiredAt(0.0, kPushSpeed), false);
    if (pushForce() < a.steer_min_push_force && pushForce() >= a.steer_release_push_force) {
      EXPECT_TRUE(stage.steering()) << "released at " << pushForce() << " N";
      held_in_band = true;
    }
    ++ticks;
  }
  ASSERT_LT(ticks, 5000);
  EXPECT_TRUE(held_in_band);
  EXPECT_FALSE(stage.steering());
  stage.reset();
  EXPECT_FALSE(stage.steering());
  EXPECT_EQ(stage.steerPushForce(), 0.0);
}

// A light box's push sits inside the dead zone, carried by the PD share -K_D s, and theta_hat never
// learns it (2-4 kg up 5-15 deg slopes: Y_f theta_hat_x 4-10 N, F_b 12-24 N; /tmp/probe4 sweep): the gate
// reads the whole F_b, so the PD share alone steers. Here nothing is learnt (Gamma = 0) and the robot lags
// 0.1 m behind a reference moving at the command: K_D lambda e = 40 N of pure PD push.
TEST(AdaptiveStage, ThePdShareOfAPushSteersWithNothingLearnt) {
  ControllerSettings s = settings();
  s.adaptive.Gamma_m = s.adaptive.Gamma_f = 0.0;
  AdaptiveStage stage(s);
  BodyState b = bodyAt(Vec3(-0.1, 0.0, 0.0), 0.0);
  DesiredSample d = desiredAt(0.0, kPushSpeed);
  b.vel = d.velocity;  // at the command's speed, 0.1 m behind
  for (int i = 0; i < 3000; ++i) stage.update(b, d, false);
  EXPECT_EQ(stage.output().state.theta_hat.norm(), 0.0);
  EXPECT_GT(stage.output().F_b_world.x(), s.adaptive.steer_min_push_force);
  EXPECT_TRUE(stage.steering());
}

// A force along +x while the command walks backwards (-x) is against the motion, not a push: the cmd_vel
// limits' corner (-0.5, -0.3, -0.8) learns +16 N along +x without any object.
TEST(AdaptiveStage, AForceAgainstTheCommandedMotionIsNoPush) {
  AdaptiveStage stage(settings());
  BodyState b = bodyAt(Vec3(-0.1, 0.0, 0.0), 0.0);  // behind the reference: F_b along +x
  const DesiredSample d = desiredAt(0.0, -kPushSpeed);
  b.vel = d.velocity;
  for (int i = 0; i < 3000; ++i) stage.update(b, d, false);
  EXPECT_GT(stage.output().F_b_world.x(), settings().adaptive.steer_min_push_force);
  EXPECT_LT(stage.steerPushForce(), 0.0);
  EXPECT_FALSE(stage.steering());
  EXPECT_EQ(stage.steerOffset().norm(), 0.0);
}

// The learnt force (Y_f theta_hat_x along the command, unfiltered) engages the steer before the low-passed
// push force has reached its level: a heavy box is steered from its first contact. 0.05 m behind at the
// command's speed (K_D lambda e = 20 N, outside the dead zone), theta_hat grows at once while the 5 s
// low-pass of F_b lags. Once engaged, the steer holds while either force is at or above its release level.
TEST(AdaptiveStage, TheLearntForceEngagesTheSteerBeforeTheLowPass) {
  const ControllerSettings s = settings();
  const AdaptiveSettings& a = s.adaptive;
  ASSERT_GT(a.steer_min_learnt_force, 0.0);
  ASSERT_GT(a.steer_force_time_constant, 0.0);
  AdaptiveStage stage(s);
  const DesiredSample d = desiredAt(0.0, kPushSpeed);
  BodyState behind = bodyAt(Vec3(-0.05, 0.0, 0.0), 0.0);
  behind.vel = d.velocity;
  BodyState ahead = bodyAt(Vec3(0.25, 0.0, 0.0), 0.0);
  ahead.vel = d.velocity;
  int ticks = 0;
  while (!stage.steering() && ticks < 5000) {
    stage.update(behind, d, false);
    ++ticks;
  }
  ASSERT_LT(ticks, 5000);
  EXPECT_GE(stage.steerLearntForce(), a.steer_min_learnt_force);
  EXPECT_LT(stage.steerPushForce(), a.steer_min_push_force);
  // Ahead of the reference: the steer holds until both have fallen below their release levels.
  ticks = 0;
  while (stage.steering() && ticks < 20000) {
    stage.update(ahead, d, false);
    if (stage.steerLearntForce() >= a.steer_release_learnt_force ||
        stage.steerPushForce() >= a.steer_release_push_force) {
      EXPECT_TRUE(stage.steering()) << "released at " << stage.steerLearntForce() << " / " << stage.steerPushForce();
    }
    ++ticks;
  }
  ASSERT_LT(ticks, 20000);
  EXPECT_LT(stage.steerLearntForce(), a.steer_release_learnt_force);
  EXPECT_LT(stage.steerPushForce(), a.steer_release_push_force);
}

namespace {
// A release level above its engage level is refused, naming the release key.
void expectReleaseAboveEngageRefused(const std::string& release_key, const std::string& engage_key) {
  YAML::Node node = yaml::loadFile(test::sourcePath("config/controller.yaml"));
  node["adaptive"][release_key] = node["adaptive"][engage_key].as<double>() + 1.0;
  try {
    AdaptiveSettings::load(node["adaptive"], "adaptive");
    FAIL() << "accepted " << release_key << " above " << engage_key;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("adaptive." + release_key), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(AdaptiveStage, LearntReleaseAboveItsEngageLevelIsRefusedByName) {
  expectReleaseAboveEngageRefused("steer_release_learnt_force", "steer_min_learnt_force");
}

TEST(AdaptiveStage, ReleaseAboveTheEngageLevelIsRefusedByName) {
  expectReleaseAboveEngageRefused("steer_release_push_force", "steer_min_push_force");
}
