// Closed-loop locomotion under the conventional convex MPC (the paper's baseline) with the robot's state
// from our own estimator: stand, trot, turn, sidestep, on the shipped A1 and on another mass split.
#include "ClosedLoop.h"

using namespace adaptive_locomanip;
using adaptive_locomanip::test::loadScenario;
using adaptive_locomanip::test::runScenario;

namespace {
void expectLocomotes(const Metrics& m, double vx_tol) {
  EXPECT_TRUE(m.completed) << m.error;
  EXPECT_FALSE(m.fell);
  EXPECT_LE(m.vx_rmse, vx_tol);
  EXPECT_LE(m.est_vx_rmse, 0.05);
  EXPECT_EQ(m.mpc_failures, 0);
}
}  // namespace

TEST(Locomotion, StandsStillFiveSeconds) {
  const Metrics m = runScenario(loadScenario("stand"), "baseline");
  expectLocomotes(m, 0.01);
  EXPECT_LE(m.pos_err_rmse, 0.02);
}

TEST(Locomotion, TrotsAtPointThree) {
  const Metrics m = runScenario(loadScenario("trot"), "baseline");
  expectLocomotes(m, 0.05);
  EXPECT_NEAR(m.vx_mean, 0.3, 0.05);
  EXPECT_LE(m.lateral_vel_rmse, 0.05);
}

TEST(Locomotion, TrotsWhileTurning) {
  const Metrics m = runScenario(loadScenario("turn"), "baseline");
  expectLocomotes(m, 0.05);
  EXPECT_LE(m.yaw_rate_rmse, 0.1);
}

TEST(Locomotion, Sidesteps) {
  const Metrics m = runScenario(loadScenario("sidestep"), "baseline");
  expectLocomotes(m, 0.05);
  EXPECT_NEAR(m.vx_mean, 0.2, 0.05);  // along the commanded (lateral) direction
}

TEST(Locomotion, TrotsOnAnotherMassSplit) {
  // legged_control's A1: 6 kg trunk, 12.78 kg in all; the controller keeps its own 12.45 kg model.
  for (const char* name : {"trot", "turn", "sidestep"}) {
    Scenario s = loadScenario(name);
    s.robot_model = test::splitModelPath();
    s.name += "_split";
    const Metrics m = runScenario(s, "baseline");
    EXPECT_GT(m.robot_mass_sim_kg, 12.7);
    expectLocomotes(m, 0.05);
  }
}

TEST(Locomotion, AdaptiveControllerAlsoWalksWithoutAnObject) {
  const Metrics m = runScenario(loadScenario("trot"), "adaptive");
  expectLocomotes(m, 0.05);
  EXPECT_LE(m.pos_err_rmse, 0.10);
}

TEST(Locomotion, TwoMinuteTrotHasNoVelocityBias) {
  // With the sim's noisy, biased IMU: issue 10's bound, vx_mean within 1 % of the command. Measured since
  // the estimator re-anchors its swing feet (docs/ARCHITECTURE.md, "Swing feet re-anchored"): vx_mean
  // 0.3001, pos_err_rmse 0.004 m (before: 0.3052, 1.7 % fast, and 0.37 m).
  const Metrics m = runScenario(loadScenario("trot_120s"), "baseline");
  expectLocomotes(m, 0.05);
  EXPECT_NEAR(m.vx_mean, 0.3, 0.01 * 0.3);
  EXPECT_LE(m.pos_err_rmse, 0.05);
}
