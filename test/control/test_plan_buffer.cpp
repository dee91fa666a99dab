// The real-time plan hand-over: MpcPlan evaluation at a time within it, PlanBuffer's swap, MpcPlanner's
// horizon plan against the MPC stage it wraps, MpcThread against MpcPlanner, and control.max_plan_age.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/control/EstimationStage.h"
#include "adaptive_locomanip/control/GaitStage.h"
#include "adaptive_locomanip/control/MpcThread.h"
#include "adaptive_locomanip/control/PlanBuffer.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

namespace adaptive_locomanip {
namespace {

constexpr int kRows = 10;
constexpr double kDt = 0.04;

// Row k: every leg's force (k, leg, 100 + k); legs FR and RL in stance on even rows, FL and RR on odd.
MpcPlan numberedPlan(double t0) {
  MpcPlan p;
  p.resize(kRows);
  p.t0 = t0;
  p.dt = kDt;
  for (int k = 0; k < kRows; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      p.force_world[k][leg] = Vec3(k, leg, 100.0 + k);
      p.contact[k][leg] = (k % 2 == 0) == (leg == 0 || leg == 3);
    }
  }
  return p;
}

TEST(PlanEvaluation, ZeroOrderHoldRowAtTime) {
  const MpcPlan p = numberedPlan(1.0);
  struct Case {
    double t;
    int row;
  };
  // floor((t - 1.0) / 0.04), away from the row edges.
  for (const Case c : {Case{1.0, 0}, Case{1.039, 0}, Case{1.041, 1}, Case{1.085, 2}, Case{1.399, 9}}) {
    const PlanSample s = evaluatePlan(p, c.t, 0.4);
    ASSERT_EQ(s.status, PlanStatus::Fresh) << c.t;
    EXPECT_EQ(s.row, c.row) << c.t;
    EXPECT_NEAR(s.age, c.t - 1.0, 1e-12);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_EQ(s.force_world[leg], Vec3(c.row, leg, 100.0 + c.row));
      EXPECT_EQ(s.contact[leg], p.contact[c.row][leg]);
    }
  }
}

TEST(PlanEvaluation, AgeLimitAndEnd) {
  const MpcPlan p = numberedPlan(1.0);
  EXPECT_EQ(evaluatePlan(p, 1.09, 0.1).status, PlanStatus::Fresh);
  EXPECT_EQ(evaluatePlan(p, 1.11, 0.1).status, PlanStatus::Stale);
  EXPECT_EQ(evaluatePlan(p, 1.11, 0.1).row, -1);
  // A stale sample carries no force (the leg loop's ground_forces on a stand; it once logged 1.7e-55 N).
  for (const Vec3& f : evaluatePlan(p, 1.11, 0.1).force_world) EXPECT_EQ(f, Vec3::Zero());
  for (const Vec3& f : PlanBuffer(10).evaluate(1.0, 0.1).force_world) EXPECT_EQ(f, Vec3::Zero());  // no plan yet
  // Past the plan's end (10 x 0.04 s) even when the allowed age is longer.
  EXPECT_EQ(evaluatePlan(p, 1.401, 1.0).status, PlanStatus::Stale);
  // A plan from an observation newer than the caller's tick: its first row.
  const PlanSample early = evaluatePlan(p, 0.999, 0.1);
  EXPECT_EQ(early.status, PlanStatus::Fresh);
  EXPECT_EQ(early.row, 0);
  EXPECT_EQ(evaluatePlan(MpcPlan{}, 1.0, 0.1).status, PlanStatus::Stale);  // empty plan
}

// The leg loop's watchdog on robot time: at 1 kHz ticks stamped in nanoseconds, a plan whose observation was
// at t0 is applied up to the tick before t0 + max_age and stood on from the tick at t0 + max_age on (the
// stamps' rounding either way), so a leg loop stands at most max_age after the MPC's last observation.
TEST(PlanEvaluation, StaleFromTheTickTheAgeReachesTheLimit) {
  const double max_age = 0.02;
  for (const long t0_ms : {1000L, 2537L, 123456L}) {
    const MpcPlan p = numberedPlan(t0_ms * 1e-3);
    for (long k = 0; k <= 25; ++k) {
      // As the leg loop computes it: both times from ROS stamps (integer ns) converted to seconds.
      const double t = static_cast<double>((t0_ms + k) * 1000000L) * 1e-9;
      const PlanStatus expected = k < 20 ? PlanStatus::Fresh : PlanStatus::Stale;
      EXPECT_EQ(evaluatePlan(p, t, max_age).status, expected) << "t0 " << t0_ms << " ms, tick +" << k << " ms";
    }
  }
}

TEST(PlanBufferTest, SwapsInTheNewestPlanOnUpdateOnly) {
  PlanBuffer buffer(kRows);
  EXPECT_FALSE(buffer.update());
  EXPECT_EQ(buffer.evaluate(1.0, 0.1).status, PlanStatus::None);

  MpcPlan first = numberedPlan(1.0);
  buffer.push(first);
  first.force_world[0][0] = Vec3(-1, -1, -1);  // the buffer holds its own copy
  EXPECT_EQ(buffer.evaluate(1.0, 0.1).status, PlanStatus::None) << "not active before update()";
  EXPECT_TRUE(buffer.update());
  EXPECT_FALSE(buffer.update()) << "nothing new since";
  EXPECT_EQ(buffer.evaluate(1.0, 0.1).force_world[0], Vec3(0, 0, 100));

  // Two pushes between updates: only the newest is taken.
  buffer.push(numberedPlan(1.01));
  buffer.push(numberedPlan(1.02));
  EXPECT_DOUBLE_EQ(buffer.active().t0, 1.0) << "the leg loop's plan changes only in update()";
  EXPECT_TRUE(buffer.update());
  EXPECT_DOUBLE_EQ(buffer.active().t0, 1.02);
  const PlanSample s = buffer.evaluate(1.065, 0.1);
  EXPECT_EQ(s.status, PlanStatus::Fresh);
  EXPECT_EQ(s.row, 1);  // floor(0.045 / 0.04)
  EXPECT_EQ(buffer.evaluate(1.125, 0.1).status, PlanStatus::Stale);
}

// A standing A1 (ideal sim) as the stages see it at their first tick.
struct StandingRobot {
  RobotParams params = RobotParams::load(ScenarioRunner::defaultRobotParamsPath());
  ControllerSettings settings =
      loadControllerSettings(ScenarioRunner::defaultConfigPath(), YAML::Node(), "trot", "adaptive");
  MpcObservation obs;

  StandingRobot() {
    MujocoSim sim(ScenarioRunner::defaultRobotModelPath(), TerrainSpec{}, ObjectSpec{}, params, SimSettings{});
    sim.reset();
    const LowState low = sim.read();
    EstimationStage estimation(params, settings);
    GaitStage gait(settings);
    estimation.reset(low);
    gait.reset(EstimationStage::initialBodyState(params, settings, low));
    obs.gait = gait.update();
    obs.desired = gait.desired().sample();
    obs.estimation = estimation.update(low, obs.gait);
    obs.t = 5.0;
  }
};

TEST(MpcPlannerTest, PlanIsTheStagesSolveOverTheHorizon) {
  StandingRobot robot;
  MpcPlanner planner(robot.params, robot.settings);
  MpcStage stage(robot.params, robot.settings);
  MpcPlan plan;
  ASSERT_TRUE(planner.plan(robot.obs, &plan));
  const TerrainEstimator terrain = terrainFromFootholds(robot.params.foot_radius, robot.obs.estimation.terrain_footholds);
  const MpcStageOutput& out =
      stage.update(robot.obs.estimation, terrain, robot.obs.desired, robot.obs.gait, robot.obs.F_b_world);
  ASSERT_TRUE(out.fresh);
  ASSERT_EQ(out.status, QpStatus::Success);
  ASSERT_EQ(plan.status, QpStatus::Success);
  EXPECT_DOUBLE_EQ(plan.t0, 5.0);
  EXPECT_DOUBLE_EQ(plan.dt, robot.settings.mpc.dt);
  ASSERT_EQ(plan.rows(), robot.settings.mpc.horizon);
  EXPECT_EQ(plan.solves, 1);
  EXPECT_EQ(plan.failures, 0);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(plan.force_world[0][leg], out.force_world[leg]) << leg;
  // Every row is a solution of the MPC's constraints for its contact (the friction pyramid, the fz bounds,
  // nothing in swing), and over the horizon the legs carry the weight on average: the robot starts at
  // rest near the reference (single rows vary: measured 160.7 N in row 0, 107.6 N in row 9).
  const MpcSettings& ms = robot.settings.mpc;
  const double weight = robot.params.srb_mass * robot.params.gravity;
  double fz_sum = 0.0;
  for (int k = 0; k < plan.rows(); ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_EQ(plan.contact[k][leg], robot.obs.gait.contact_table[k][leg]);
      const Vec3& f = plan.force_world[k][leg];
      if (!plan.contact[k][leg]) {
        EXPECT_EQ(f, Vec3::Zero());
        continue;
      }
      EXPECT_GE(f.z(), ms.fz_min - 1e-6) << k << " " << leg;
      EXPECT_LE(f.z(), ms.fz_max + 1e-6) << k << " " << leg;
      EXPECT_LE(std::abs(f.x()), ms.mu * f.z() + 1e-6) << k << " " << leg;
      EXPECT_LE(std::abs(f.y()), ms.mu * f.z() + 1e-6) << k << " " << leg;
      fz_sum += f.z();
    }
  }
  const double fz_mean = fz_sum / plan.rows();
  std::printf("plan rows' mean total fz %.1f N, weight %.1f N\n", fz_mean, weight);
  EXPECT_NEAR(fz_mean, weight, 0.05 * weight);  // measured 121.0 N
  EXPECT_NE(plan.force_world[0][0], plan.force_world[plan.rows() - 1][0]) << "the horizon, not row 0 repeated";
  // Not due again one tick later (control.mpc_period, same contact): no plan.
  MpcObservation next = robot.obs;
  next.gait.t += robot.settings.dt;
  next.t += robot.settings.dt;
  EXPECT_FALSE(planner.plan(next, &plan));
  EXPECT_DOUBLE_EQ(plan.t0, 5.0);
}

TEST(MpcThreadTest, SolvesTheNewestObservationOffTheCallersThread) {
  StandingRobot robot;
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<MpcPlan> plans;
  MpcThread thread(robot.params, robot.settings,
                   [&](const MpcPlan& p) {
                     std::lock_guard<std::mutex> lock(mutex);
                     plans.push_back(p);
                     cv.notify_all();
                   },
                   MpcThread::Scheduling{});
  auto waitForPlans = [&](std::size_t n) {
    std::unique_lock<std::mutex> lock(mutex);
    return cv.wait_for(lock, std::chrono::seconds(30), [&] { return plans.size() >= n; });
  };
  thread.setObservation(robot.obs);
  ASSERT_TRUE(waitForPlans(1));
  // Due again one MPC period later.
  MpcObservation later = robot.obs;
  later.gait.t += robot.settings.mpc_period;
  later.t += robot.settings.mpc_period;
  thread.setObservation(later);
  ASSERT_TRUE(waitForPlans(2));

  MpcPlanner reference(robot.params, robot.settings);
  MpcPlan expected;
  ASSERT_TRUE(reference.plan(robot.obs, &expected));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_DOUBLE_EQ(plans[0].t0, 5.0);
  EXPECT_DOUBLE_EQ(plans[1].t0, 5.0 + robot.settings.mpc_period);
  EXPECT_EQ(plans[1].solves, 2);
  for (int k = 0; k < expected.rows(); ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(plans[0].force_world[k][leg], expected.force_world[k][leg]);
  }
}

TEST(ControllerSettingsTest, MaxPlanAgeWithinTheHorizon) {
  const std::string config = ScenarioRunner::defaultConfigPath();
  // config/controller.yaml: issue 11's 20 ms from a stopped MPC to the stand.
  EXPECT_DOUBLE_EQ(loadControllerSettings(config, YAML::Node(), "trot", "adaptive").max_plan_age, 0.02);
  EXPECT_DOUBLE_EQ(loadControllerSettings(config, YAML::Load("{control: {max_plan_age: 0.2}}"), "trot", "adaptive")
                       .max_plan_age,
                   0.2);
  // Beyond the 10 x 0.04 s horizon, or below one MPC period.
  for (const char* bad : {"{control: {max_plan_age: 0.5}}", "{control: {max_plan_age: 0.005}}"}) {
    try {
      loadControllerSettings(config, YAML::Load(bad), "trot", "adaptive");
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), "control.max_plan_age");
    }
  }
  EXPECT_FALSE(loadControllerSettings(config, YAML::Node(), "stand", "baseline").adaptive_enabled);
  EXPECT_THROW(loadControllerSettings(config, YAML::Node(), "gallop", "adaptive"), ConfigError);
}

}  // namespace
}  // namespace adaptive_locomanip
