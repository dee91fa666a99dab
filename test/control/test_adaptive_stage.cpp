// AdaptiveStage's steering by the heading error while pushing (docs/ARCHITECTURE.md "Keeping the box on
// the head"): hand cases on config/controller.yaml's settings.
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

DesiredSample desiredAt(double yaw) {
  DesiredSample d;
  d.yaw = yaw;
  return d;
}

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
  // Behind the desired position along the heading: theta_hat_x grows beyond the gate.
  const Vec3 behind = R * Vec3(-0.25, 0.0, 0.0);
  int ticks = 0;
  while (a.Y_f * stage.output().state.theta_hat[0] < a.steer_min_push_force && ticks < 1000) {
    stage.update(bodyAt(behind, yaw_d), desiredAt(yaw_d), false);
    ++ticks;
  }
  ASSERT_LT(ticks, 1000);
  const Vec3 before = stage.steerOffset();
  // Turned 0.1 rad to the right of the desired heading (as a box on the right turns it): the desired
  // position moves right, in the desired heading frame, at gain x 0.1 m/s.
  const int n = 100;
  for (int i = 0; i < n; ++i) stage.update(bodyAt(behind, yaw_d - 0.1), desiredAt(yaw_d), false);
  const Vec3 moved = R.transpose() * (stage.steerOffset() - before);
  EXPECT_NEAR(moved.x(), 0.0, 1e-12);
  EXPECT_NEAR(moved.y(), -a.heading_steer_gain * 0.1 * n * s.dt, 1e-9);
  stage.reset();
  EXPECT_EQ(stage.steerOffset().norm(), 0.0);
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
