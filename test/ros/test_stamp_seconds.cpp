// StampSeconds: stamps -> the core's seconds with exact differences. The real robot's stamps are wall time
// (unitree_bridge_node link:=sdk, ~1.8e9 s), where toSec() resolves 0.24 us; the sim's start at 0.
#include <gtest/gtest.h>

#include <cmath>

#include "adaptive_locomanip/control/PlanBuffer.h"
#include "adaptive_locomanip/ros/StampSeconds.h"

using adaptive_locomanip::evaluatePlan;
using adaptive_locomanip::MpcPlan;
using adaptive_locomanip::PlanStatus;
using adaptive_locomanip::ros_nodes::StampSeconds;

namespace {
const ros::Time kWallStamp(1766400000u, 123456789u);  // 2025-12-22 + 0.123456789 s
}  // namespace

TEST(StampSeconds, SimStampsGiveWhatToSecGives) {
  StampSeconds s;
  for (const ros::Time t : {ros::Time(0, 0), ros::Time(0, 1000000), ros::Time(7, 999000000), ros::Time(3600, 1000)}) {
    EXPECT_EQ(s.seconds(t), t.toSec()) << t;  // bit for bit: epoch 0
    EXPECT_EQ(s.stamp(s.seconds(t)), t) << t;
  }
}

TEST(StampSeconds, WallStampsKeepExactDifferencesAndComeBackToTheNanosecond) {
  StampSeconds s;
  const double t0 = s.seconds(kWallStamp);
  EXPECT_DOUBLE_EQ(t0, 0.123456789);  // the epoch is the first stamp's whole second (1e-9 * nsec: within an ulp)
  for (int k = 1; k <= 30; ++k) {
    const ros::Time t = kWallStamp + ros::Duration(0, k * 1000000);
    EXPECT_NEAR(s.seconds(t) - t0, k * 1e-3, 1e-15) << k;
    EXPECT_EQ(s.stamp(s.seconds(t)), t) << k;
  }
  const ros::Time odd(1766400123u, 999999999u);
  EXPECT_EQ(s.stamp(s.seconds(odd)), odd);
  const ros::Time before(1766399999u, 1u);  // before the epoch: negative seconds, still exact
  EXPECT_EQ(s.stamp(s.seconds(before)), before);
}

TEST(StampSeconds, PlanAgeAtWallStampsStandsExactlyAtMaxPlanAge) {
  // The leg loop's watchdog (PlanBuffer, control.max_plan_age 20 ms): a plan stamped kWallStamp is fresh at the
  // tick 19 ms after it and stale from the tick 20 ms after it, as with the sim's stamps.
  StampSeconds s;
  MpcPlan plan;
  plan.resize(25);
  plan.dt = 0.04;
  plan.t0 = s.seconds(kWallStamp);
  const double max_age = 0.02;
  const double t19 = s.seconds(kWallStamp + ros::Duration(0, 19000000));
  const double t20 = s.seconds(kWallStamp + ros::Duration(0, 20000000));
  EXPECT_EQ(evaluatePlan(plan, t19, max_age).status, PlanStatus::Fresh);
  EXPECT_EQ(evaluatePlan(plan, t20, max_age).status, PlanStatus::Stale);
  EXPECT_NEAR(evaluatePlan(plan, t19, max_age).age, 0.019, 1e-15);
}
