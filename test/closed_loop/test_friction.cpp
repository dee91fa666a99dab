// Slippery ground (issue 12), through the runner with the adaptive controller and its traction estimate:
// mixed_friction (feet on mu 0.3, a 5 kg box on its own mu 0.6) and variations of both frictions, and
// friction_transition (no fall pushing onto the grass; the robot on the hardwood cannot push the box on the
// grass at the command, a known limit measured in test_scenarios.cpp). The
// controller is told neither friction. What is asked: no fall ("degraded tracking is acceptable, a fall is
// not"), the head stays on the box, the box is moved, and the feet do not slide unseen (the estimator's
// velocity stays close to the truth, which it did not when F_b wound up: est_vx_rmse 0.112 on main).
// Measured numbers are next to each case.
#include <cmath>

#include "ClosedLoop.h"

using namespace adaptive_locomanip;
using adaptive_locomanip::test::loadScenario;
using adaptive_locomanip::test::runScenario;

namespace {

struct FrictionCase {
  const char* name;
  double ground_mu;
  double box_mu;
  double duration;  // s (the metrics window starts at 5 s)
};

// Thresholds. Measured (runner, noise on, seed 1; vx_mean / est_vx_rmse / object moved / contact):
//   mixed_friction (15 s)  0.064 / 0.063 / 0.90 m / 1.00     (main: fell at 7.9 s, est_vx_rmse 0.112)
//   ground 0.25 (15 s)     0.027 / 0.057 / 0.40 m / 1.00     ground 0.4   0.158 / 0.065 / 2.10 m / 1.00
//   box 0.5 (15 s)         0.079 / 0.061 / 1.14 m / 1.00     box 0.7      0.026 / 0.058 / 0.48 m / 1.00
// (the variations run 12 s here; the numbers are of the 15 s runs). The baseline on mixed_friction:
// vx_mean 0.054, no fall. Speed targets are not tested: on mu 0.3 the feet cannot push a mu 0.6 box at
// 0.3 m/s.
constexpr double kContactMin = 0.9;       // object_contact_fraction
// m/s: no large unseen slide (measured 0.057-0.065; box 0.5 0.089 on main 9190be2 with
// adaptive.steer_min_push_force 20 N, where its 10-20 N push no longer steers; the fall on main before the
// traction estimate came with 0.112)
constexpr double kEstVxRmseMax = 0.10;
constexpr double kBoxMovedMin = 0.2;      // m: the box is pushed, if slowly (measured 0.40-2.10 in 15 s)

}  // namespace

class MixedFriction : public ::testing::TestWithParam<FrictionCase> {};

TEST_P(MixedFriction, NoFallBoxStaysOnTheHead) {
  const FrictionCase& c = GetParam();
  Scenario s = loadScenario("mixed_friction");
  s.name = c.name;
  s.terrain.friction = c.ground_mu;
  s.object.friction = c.box_mu;
  s.duration = s.window_end = c.duration;
  const Metrics m = runScenario(s, "adaptive");
  std::printf("[metrics] %s: object_contact_fraction=%.3f object_displacement_m=%.3f\n", c.name,
              m.object_contact_fraction, m.object_displacement_m);
  ASSERT_TRUE(m.completed) << m.error;
  EXPECT_FALSE(m.fell) << "fell at " << m.fell_time << " s";
  EXPECT_EQ(m.mpc_failures, 0);
  EXPECT_GE(m.object_contact_fraction, kContactMin);
  EXPECT_GE(m.object_displacement_m, kBoxMovedMin);
  EXPECT_LE(m.est_vx_rmse, kEstVxRmseMax);
  EXPECT_GE(m.mass_hat_final, 0.0);
  EXPECT_LE(m.mass_hat_final, 50.0);
}

INSTANTIATE_TEST_SUITE_P(
    Shipped, MixedFriction,
    ::testing::Values(FrictionCase{"mixed_friction", 0.3, 0.6, 15.0}),
    [](const ::testing::TestParamInfo<FrictionCase>& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    Variations, MixedFriction,
    ::testing::Values(FrictionCase{"ground_0_25", 0.25, 0.6, 12.0}, FrictionCase{"ground_0_4", 0.4, 0.6, 12.0},
                      FrictionCase{"box_0_5", 0.3, 0.5, 12.0}, FrictionCase{"box_0_7", 0.3, 0.7, 12.0}),
    [](const ::testing::TestParamInfo<FrictionCase>& info) { return std::string(info.param.name); });

// friction_transition as shipped: pushing on the mu 0.3 hardwood at the command, then onto the grass beyond
// the robot's traction (test_scenarios.cpp, known limits). Measured (adaptive, noise on, seed 1): no fall,
// vx_mean 0.048, est_vx_rmse 0.062, contact 1.0, box moved 2.03 m, its centre on the grass at 15.6 s; the
// dip after the front face reaches the patch (friction_under_object_front) 0.014 m/s, not recovered. With the
// former 0.5 mm patch step the box stopped with its centre at 2.20-2.23 m (its front face on the edge).
TEST(FrictionTransition, NoFallAndTheBoxGetsOntoTheGrass) {
  Scenario s = loadScenario("friction_transition");
  const Metrics m = runScenario(s, "adaptive");
  for (const EventMetric& e : m.events) {
    std::printf("[event] friction_transition t=%.3f %s vx_min=%.3f recovery_time_s=%.3f\n", e.t, e.kind.c_str(),
                e.vx_min, e.recovery_time_s);
  }
  ASSERT_TRUE(m.completed) << m.error;
  EXPECT_FALSE(m.fell) << "fell at " << m.fell_time << " s";
  EXPECT_EQ(m.mpc_failures, 0);
  EXPECT_LE(m.est_vx_rmse, 0.1);
  EXPECT_GE(m.object_contact_fraction, kContactMin);
  const double edge = s.terrain.patches[0].x_min;
  bool front = false, centre = false;
  for (const EventMetric& e : m.events) {
    front = front || e.kind == "friction_under_object_front";
    centre = centre || e.kind == "friction_under_object";
  }
  EXPECT_TRUE(front) << "the box's front face never reached the patch at x = " << edge;
  EXPECT_TRUE(centre) << "the box's centre never got onto the patch at x = " << edge << ": caught on its edge";
}
