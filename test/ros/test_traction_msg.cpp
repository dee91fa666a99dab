// BodyEstimate carries the traction estimate from state_estimator_node to adaptive_force_node and mpc_node
// (Conversions: setTraction, tractionFrom): every field arrives unchanged, the unbounded force limit of the
// nominal mu included, and the enabled flag goes beside it. The weight estimate the MPC plans with goes in the
// same message (toMsg / fromMsg of EstimationOutput) and arrives unchanged too.
#include <gtest/gtest.h>

#include <limits>

#include "adaptive_locomanip/ros/Conversions.h"

using namespace adaptive_locomanip;
using namespace adaptive_locomanip::ros_nodes;

namespace {

TractionEstimate distinctEstimate() {
  TractionEstimate t;
  t.mu = 0.234787;
  t.force_limit = 28.6;
  t.slip = 0.071;
  t.drift = 0.013;
  t.slipping = true;
  t.slips = 7;
  return t;
}

}  // namespace

TEST(TractionMsg, RoundTripsEveryField) {
  const TractionEstimate t = distinctEstimate();
  BodyEstimate m;
  setTraction(t, true, &m);
  EXPECT_TRUE(m.traction_enabled);
  const TractionEstimate back = tractionFrom(m);
  EXPECT_EQ(back.mu, t.mu);
  EXPECT_EQ(back.force_limit, t.force_limit);
  EXPECT_EQ(back.slip, t.slip);
  EXPECT_EQ(back.drift, t.drift);
  EXPECT_EQ(back.slipping, t.slipping);
  EXPECT_EQ(back.slips, t.slips);
}

TEST(TractionMsg, KeepsTheUnboundedLimitAndTheDisabledFlag) {
  TractionEstimate t;
  t.mu = 0.5;
  t.force_limit = std::numeric_limits<double>::infinity();
  BodyEstimate m;
  m.traction_enabled = true;
  setTraction(t, false, &m);
  EXPECT_FALSE(m.traction_enabled);
  EXPECT_EQ(tractionFrom(m).force_limit, std::numeric_limits<double>::infinity());
  EXPECT_EQ(tractionFrom(m).mu, 0.5);
  EXPECT_FALSE(tractionFrom(m).slipping);
}

TEST(TractionMsg, CarriesTheWeightEstimate) {
  EstimationOutput est;
  est.weight = 97.123456789012345;  // N, any value: it must arrive bit for bit (the MPC's gravity)
  est.fallen = true;
  const BodyEstimate m = toMsg(est, Frames{});
  EXPECT_EQ(m.weight, est.weight);
  EXPECT_EQ(fromMsg(m).weight, est.weight);
  EXPECT_TRUE(fromMsg(m).fallen);
}
