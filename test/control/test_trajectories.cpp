// Desired trajectory (the integrated command) and swing-foot curves against hand-derived values.
#include <gtest/gtest.h>

#include <cmath>

#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/FootSwingTrajectory.h"

using namespace adaptive_locomanip;

namespace {
TrajectorySettings settings() {
  TrajectorySettings s;
  s.body_height = 0.3;
  s.max_accel = 1.0;
  s.max_yaw_accel = 2.0;
  return s;
}
}  // namespace

TEST(DesiredTrajectory, StraightCommandIntegratesAfterTheAccelerationRamp) {
  DesiredTrajectory d(settings());
  d.reset(Vec3(1.0, 2.0, 0.27), 0.0);
  EXPECT_DOUBLE_EQ(d.position().z(), 0.3);  // paper: z_d = 0.3 m, whatever the start height
  d.setCommand({0.3, 0.0, 0.0});
  const double dt = 0.001;
  for (int k = 0; k < 2000; ++k) d.update(dt);
  // 0.3 s ramp at 1 m/s^2 (0.045 m), then 1.7 s at 0.3 m/s (0.51 m).
  EXPECT_NEAR(d.velocity().x(), 0.3, 1e-12);
  EXPECT_NEAR(d.position().x(), 1.0 + 0.045 + 0.51, 2e-3);
  EXPECT_NEAR(d.position().y(), 2.0, 1e-12);
  EXPECT_NEAR(d.acceleration().norm(), 0.0, 1e-9);
}

TEST(DesiredTrajectory, AccelerationIsBoundedDuringTheRamp) {
  DesiredTrajectory d(settings());
  d.reset(Vec3::Zero(), 0.0);
  d.setCommand({0.3, -0.2, 0.0});
  d.update(0.001);
  EXPECT_NEAR(d.acceleration().x(), 1.0, 1e-9);
  EXPECT_NEAR(d.acceleration().y(), -1.0, 1e-9);
}

TEST(DesiredTrajectory, HeadingFrameCommandFollowsTheYaw) {
  DesiredTrajectory d(settings());
  d.reset(Vec3::Zero(), M_PI / 2);  // facing +y
  d.setCommand({0.2, 0.0, 0.0});
  for (int k = 0; k < 1000; ++k) d.update(0.001);
  EXPECT_NEAR(d.velocity().x(), 0.0, 1e-12);
  EXPECT_NEAR(d.velocity().y(), 0.2, 1e-12);
  EXPECT_GT(d.position().y(), 0.1);
}

TEST(DesiredTrajectory, ConstantTurnReferenceLiesOnTheCircle) {
  DesiredTrajectory d(settings());
  d.reset(Vec3::Zero(), 0.0);
  d.setCommand({0.5, 0.0, 1.0});
  for (int k = 0; k < 3000; ++k) d.update(0.001);  // ramps done: v = 0.5, w = 1 -> radius 0.5
  const SrbState x0 = d.reference(0, 0.04, 0.0, 0.0, 9.81);
  const double R = 0.5;
  // The centre of the circle is R to the left of the current pose.
  const Vec3 c = Vec3(x0[0], x0[1], 0.0) + R * Vec3(-std::sin(x0[5]), std::cos(x0[5]), 0.0);
  for (int k = 1; k <= 10; ++k) {
    const SrbState x = d.reference(k, 0.04, 0.0, 0.0, 9.81);
    EXPECT_NEAR((Vec3(x[0], x[1], 0.0) - c).norm(), R, 1e-4) << "step " << k;
    EXPECT_NEAR(x[5], x0[5] + 1.0 * 0.04 * k, 1e-12);
    EXPECT_NEAR(x[11], 1.0, 1e-12);  // yaw rate
    EXPECT_NEAR(std::hypot(x[6], x[7]), 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(x[2], 0.3);
    EXPECT_DOUBLE_EQ(x[12], 9.81);
    EXPECT_DOUBLE_EQ(x[3], 0.0);  // roll, pitch and their rates are zero (paper Sec. II)
    EXPECT_DOUBLE_EQ(x[4], 0.0);
    EXPECT_DOUBLE_EQ(x[9], 0.0);
    EXPECT_DOUBLE_EQ(x[10], 0.0);
  }
}

TEST(DesiredTrajectory, SlopeReferenceTiltsTheBodyAndClimbs) {
  DesiredTrajectory d(settings());
  d.reset(Vec3::Zero(), 0.0);
  d.setCommand({0.3, 0.0, 0.0});
  for (int k = 0; k < 1000; ++k) d.update(0.001);
  const double alpha = 0.2;  // ground rising along +x: the body pitches nose-up, i.e. pitch = -alpha
  const SrbState x = d.reference(1, 0.04, 0.1, -alpha, 9.81);
  EXPECT_DOUBLE_EQ(x[4], -alpha);
  EXPECT_DOUBLE_EQ(x[2], 0.1 + 0.3);
  EXPECT_NEAR(x[8], 0.3 * std::tan(alpha), 1e-12);
}

TEST(FootSwing, EndsAtRestAtBothEndPoints) {
  const Vec3 a(0.1, 0.2, 0.02), b(0.25, 0.18, 0.05);
  const SwingPoint s0 = footSwingPoint(a, b, 0.08, 0.0, 0.2);
  const SwingPoint s1 = footSwingPoint(a, b, 0.08, 1.0, 0.2);
  EXPECT_LT((s0.pos - a).norm(), 1e-12);
  EXPECT_LT((s1.pos - b).norm(), 1e-12);
  EXPECT_LT(s0.vel.norm(), 1e-12);
  EXPECT_LT(s1.vel.norm(), 1e-12);
}

TEST(FootSwing, ApexClearsTheHigherEndByTheHeight) {
  const Vec3 a(0.0, 0.0, 0.02), b(0.1, 0.0, 0.05);
  const SwingPoint mid = footSwingPoint(a, b, 0.08, 0.5, 0.2);
  EXPECT_NEAR(mid.pos.z(), 0.05 + 0.08, 1e-12);
  EXPECT_NEAR(mid.vel.z(), 0.0, 1e-12);
  EXPECT_NEAR(mid.pos.x(), 0.05, 1e-12);  // halfway horizontally
}

TEST(FootSwing, VelocityIsTheTimeDerivativeOfPosition) {
  const Vec3 a(0.0, 0.1, 0.02), b(0.12, 0.05, 0.0);
  const double T = 0.2, h = 1e-6;
  for (double phase : {0.1, 0.3, 0.49, 0.51, 0.7, 0.9}) {
    const Vec3 fd = (footSwingPoint(a, b, 0.08, phase + h / T, T).pos -
                     footSwingPoint(a, b, 0.08, phase - h / T, T).pos) / (2 * h);
    EXPECT_LT((footSwingPoint(a, b, 0.08, phase, T).vel - fd).norm(), 1e-6) << "phase " << phase;
  }
}
