// A failed MPC solve (forced by hand: a non-finite F_b, which the MPC refuses as invalid input): it is
// counted, the last good solution goes on shifted to the current time (its horizon row, per tick);
// control.max_failed_solves failures in a row, or a shift past the horizon, give the safe stand until a
// solve succeeds; the leg stage then holds every joint at the stand pose. Also: the stage's gravity comes from
// the estimate's weight, and an estimate without one is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "adaptive_locomanip/control/EstimationStage.h"
#include "adaptive_locomanip/control/GaitStage.h"
#include "adaptive_locomanip/control/LegStage.h"
#include "adaptive_locomanip/control/MpcStage.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

namespace adaptive_locomanip {
namespace {

const Vec3 kNaN = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());

// A standing A1 (ideal sim) as the MPC stage sees it at its first tick; all four feet in stance during
// the start-up stand, so the contact never changes below and solves come every control.mpc_period.
struct Standing {
  RobotParams params = RobotParams::load(ScenarioRunner::defaultRobotParamsPath());
  ControllerSettings settings =
      loadControllerSettings(ScenarioRunner::defaultConfigPath(), YAML::Node(), "trot", "adaptive");
  EstimationOutput est;
  GaitOutput gait;
  DesiredSample desired;
  LowState low;

  Standing() {
    MujocoSim sim(ScenarioRunner::defaultRobotModelPath(), TerrainSpec{}, ObjectSpec{}, params, SimSettings{});
    sim.reset();
    low = sim.read();
    EstimationStage estimation(params, settings);
    GaitStage gait_stage(settings);
    estimation.reset(low);
    gait_stage.reset(EstimationStage::initialBodyState(params, settings, low));
    gait = gait_stage.update();
    desired = gait_stage.desired().sample();
    est = estimation.update(low, gait);
  }
  TerrainEstimator terrain() const { return terrainFromFootholds(params.foot_radius, est.terrain_footholds); }
};

// One tick at t (s after the first solve) with F_b = f.
const MpcStageOutput& tick(MpcStage* stage, Standing* r, double t0, double t, const Vec3& f) {
  GaitOutput g = r->gait;
  g.t = t0 + t;
  return stage->update(r->est, r->terrain(), r->desired, g, f);
}

TEST(MpcFailures, ShiftedPreviousSolutionThenSafeStandThenRecovery) {
  Standing r;
  r.settings.max_failed_solves = 10;
  ASSERT_DOUBLE_EQ(r.settings.mpc_period, 0.01);
  ASSERT_DOUBLE_EQ(r.settings.mpc.dt, 0.04);
  for (int leg = 0; leg < kNumLegs; ++leg) ASSERT_TRUE(r.gait.contact[leg]);
  MpcStage stage(r.params, r.settings);
  const double t0 = r.gait.t;
  const double dt = r.settings.dt;
  ASSERT_EQ(tick(&stage, &r, t0, 0.0, Vec3::Zero()).status, QpStatus::Success);
  std::vector<PerLeg<Vec3>> good(r.settings.mpc.horizon);
  stage.mpc().lastSolutionForces(&good);
  ASSERT_EQ(static_cast<int>(good.size()), r.settings.mpc.horizon);
  ASSERT_NE(good[0][0], good[1][0]);  // the rows differ, so a shift shows

  // Solves fail from t0 + 0.01 on (one every mpc_period); ticks in between move along the old solution.
  int solves = 1;
  for (int k = 1; k <= 95; ++k) {
    const double t = k * dt;
    const MpcStageOutput& out = tick(&stage, &r, t0, t, kNaN);
    const bool due = k % 10 == 0;
    EXPECT_EQ(out.fresh, due) << k;
    if (due) {
      ++solves;
      EXPECT_EQ(out.status, QpStatus::InvalidInput) << k;
    }
    const int row = static_cast<int>(std::floor(t / 0.04 + 1e-9));
    EXPECT_FALSE(out.safe_stand) << k;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_LT((out.force_world[leg] - good[row][leg]).norm(), 1e-9) << k << " " << leg;
    }
  }
  EXPECT_EQ(stage.stats().failures, 9);
  EXPECT_EQ(stage.stats().shifted_ticks, 95 - 10 + 1);  // every tick from the first failed solve on
  EXPECT_EQ(stage.stats().safe_stands, 0);
  // The 10th failure in a row (t0 + 0.10): the safe stand, no forces, until a solve succeeds.
  const MpcStageOutput& stand = tick(&stage, &r, t0, 0.100, kNaN);
  EXPECT_TRUE(stand.fresh);
  EXPECT_TRUE(stand.safe_stand);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(stand.force_world[leg], Vec3::Zero());
  EXPECT_TRUE(tick(&stage, &r, t0, 0.105, Vec3::Zero()).safe_stand);  // not due: still standing
  EXPECT_EQ(stage.stats().failures, 10);
  EXPECT_EQ(stage.stats().safe_stands, 1);
  const MpcStageOutput& back = tick(&stage, &r, t0, 0.110, Vec3::Zero());
  EXPECT_EQ(back.status, QpStatus::Success);
  EXPECT_FALSE(back.safe_stand);
  EXPECT_GT(back.force_world[0].z(), 0.0);
  EXPECT_EQ(stage.stats().solves, solves + 2);

  // The leg stage's answer to safe_stand: every joint PD to the stand pose, no feed-forward.
  const LegStage legs(r.params, r.settings);
  const LowCmd cmd = legs.safeStand(r.est);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_DOUBLE_EQ(cmd.motor[i].q, r.params.stand_pose[i % kJointsPerLeg]);
    EXPECT_DOUBLE_EQ(cmd.motor[i].kp, r.settings.safety.stand_kp);
    EXPECT_DOUBLE_EQ(cmd.motor[i].tau, 0.0);
  }
}

TEST(MpcFailures, ConfiguredFailuresInARowGiveTheStand) {
  Standing r;
  ASSERT_EQ(r.settings.max_failed_solves, 3);  // config/controller.yaml
  MpcStage stage(r.params, r.settings);
  const double t0 = r.gait.t;
  ASSERT_EQ(tick(&stage, &r, t0, 0.0, Vec3::Zero()).status, QpStatus::Success);
  EXPECT_FALSE(tick(&stage, &r, t0, 0.01, kNaN).safe_stand);
  EXPECT_FALSE(tick(&stage, &r, t0, 0.02, kNaN).safe_stand);
  EXPECT_TRUE(tick(&stage, &r, t0, 0.03, kNaN).safe_stand);
}

TEST(MpcFailures, ShiftPastTheHorizonGivesTheStand) {
  Standing r;
  r.settings.max_failed_solves = kMaxFailedSolvesLimit;
  MpcStage stage(r.params, r.settings);
  const double t0 = r.gait.t;
  ASSERT_EQ(tick(&stage, &r, t0, 0.0, Vec3::Zero()).status, QpStatus::Success);
  const double horizon = r.settings.mpc.horizon * r.settings.mpc.dt;  // 0.4 s
  EXPECT_FALSE(tick(&stage, &r, t0, horizon - 0.01, kNaN).safe_stand);
  EXPECT_TRUE(tick(&stage, &r, t0, horizon, kNaN).safe_stand);
}

TEST(MpcFailures, NoGoodSolutionYetGivesTheStand) {
  Standing r;
  MpcStage stage(r.params, r.settings);
  const MpcStageOutput& out = tick(&stage, &r, r.gait.t, 0.0, kNaN);
  EXPECT_EQ(out.status, QpStatus::InvalidInput);
  EXPECT_TRUE(out.safe_stand);
  EXPECT_EQ(stage.stats().failures, 1);
}

// The MPC's gravity is the estimate's weight over the nominal (EstimationOutput::weight, the estimation
// stage's filter): 0.8 m0 g plans with 0.8 g. A weight that is not positive and finite (an estimate that
// never had one) is refused by name, not planned with.
TEST(MpcStageWeight, PlansWithTheEstimatesWeightAndRefusesNone) {
  Standing r;
  const double m0g = r.params.srb_mass * r.params.gravity;
  EXPECT_DOUBLE_EQ(r.est.weight, m0g);  // the estimation stage's start value
  MpcStage stage(r.params, r.settings);
  r.est.weight = 0.8 * m0g;
  ASSERT_TRUE(tick(&stage, &r, r.gait.t, 0.0, Vec3::Zero()).fresh);
  EXPECT_NEAR(stage.mpc().lastInput().x0[12], 0.8 * r.params.gravity, 1e-12);
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    r.est.weight = bad;
    try {
      tick(&stage, &r, r.gait.t, 0.01, Vec3::Zero());
      FAIL() << "planned with weight " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("estimation.weight"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace adaptive_locomanip
