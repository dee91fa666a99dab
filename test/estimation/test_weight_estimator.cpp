// WeightEstimator on hand-built force traces: a trot's vertical force (two legs at a time, a square ripple
// at the gait's 2.5 Hz) whose mean is a weight other than the nominal one.
#include <gtest/gtest.h>

#include <cmath>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/estimation/WeightEstimator.h"

using namespace adaptive_locomanip;

namespace {

constexpr double kDt = 1e-3;
constexpr double kNominal = 122.0;  // N, about a1.yaml's m g

WeightSettings handSettings() {
  WeightSettings s;
  s.enabled = true;
  s.time_constant = 1.0;
  s.min_ratio = 0.6;
  s.max_ratio = 1.5;
  return s;
}

// Mean `weight` with a +-`ripple` square wave of period 0.4 s.
double trotForce(double weight, double ripple, int tick) {
  const double phase = std::fmod(tick * kDt, 0.4) / 0.4;
  return weight + (phase < 0.5 ? ripple : -ripple);
}

}  // namespace

TEST(WeightEstimator, StartsAtTheNominalWeight) {
  WeightEstimator w(handSettings(), kNominal);
  EXPECT_DOUBLE_EQ(w.weight(), kNominal);
  EXPECT_DOUBLE_EQ(w.ratio(), 1.0);
}

TEST(WeightEstimator, ConvergesToTheMeanForceThroughTheTrotRipple) {
  WeightEstimator w(handSettings(), kNominal);
  const double truth = 0.8 * kNominal;  // the 20 % lighter corner
  // 10 time constants; the ripple (40 % of the weight) is what a trot's two-leg support gives.
  for (int k = 0; k < 10000; ++k) w.update(trotForce(truth, 0.4 * truth, k), kDt);
  // First-order low-pass of a square wave: residual ripple at most ripple * period / (4 T) = 3.9 N, 0.032
  // of the nominal weight.
  EXPECT_NEAR(w.ratio(), 0.8, 0.035);
  // It stays near the mean for the next 10 minutes: no winding up, however long it runs.
  for (int k = 10000; k < 600000; ++k) {
    w.update(trotForce(truth, 0.4 * truth, k), kDt);
    ASSERT_NEAR(w.ratio(), 0.8, 0.035) << "at tick " << k;
  }
}

TEST(WeightEstimator, FollowsWithItsTimeConstant) {
  WeightEstimator w(handSettings(), kNominal);
  for (int k = 0; k < 1000; ++k) w.update(1.2 * kNominal, kDt);  // one time constant
  EXPECT_NEAR(w.ratio(), 1.0 + 0.2 * (1.0 - std::exp(-1.0)), 1e-9);
  // One large step gives the same as many small ones (exact discretisation).
  WeightEstimator one(handSettings(), kNominal);
  one.update(1.2 * kNominal, 1.0);
  EXPECT_NEAR(one.ratio(), w.ratio(), 1e-9);
}

TEST(WeightEstimator, StaysWithinItsBounds) {
  WeightEstimator w(handSettings(), kNominal);
  for (int k = 0; k < 20000; ++k) w.update(0.0, kDt);  // feet off the ground: no force at all
  EXPECT_DOUBLE_EQ(w.ratio(), 0.6);
  for (int k = 0; k < 20000; ++k) w.update(10.0 * kNominal, kDt);
  EXPECT_DOUBLE_EQ(w.ratio(), 1.5);
}

TEST(WeightEstimator, DisabledKeepsTheNominalWeight) {
  WeightSettings s = handSettings();
  s.enabled = false;
  WeightEstimator w(s, kNominal);
  for (int k = 0; k < 5000; ++k) w.update(0.8 * kNominal, kDt);
  EXPECT_DOUBLE_EQ(w.ratio(), 1.0);
}

TEST(WeightEstimator, IgnoresBadSamples) {
  WeightEstimator w(handSettings(), kNominal);
  w.update(std::nan(""), kDt);
  w.update(0.5 * kNominal, -kDt);
  w.update(0.5 * kNominal, 0.0);
  EXPECT_DOUBLE_EQ(w.ratio(), 1.0);
}

TEST(WeightEstimator, LoadsTheShippedSettingsAndNamesABadKey) {
  const YAML::Node root = yaml::loadFile(test::sourcePath("config/controller.yaml"));
  const WeightSettings s = WeightSettings::load(root["weight"], "weight");
  EXPECT_GT(s.time_constant, 0.0);
  EXPECT_LT(s.min_ratio, 1.0);
  EXPECT_GT(s.max_ratio, 1.0);
  YAML::Node bad = YAML::Clone(root["weight"]);
  bad["min_ratio"] = 0.0;
  try {
    WeightSettings::load(bad, "weight");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("weight.min_ratio"), std::string::npos) << e.what();
  }
  bad = YAML::Clone(root["weight"]);
  bad.remove("time_constant");
  EXPECT_THROW(WeightSettings::load(bad, "weight"), ConfigError);
  EXPECT_THROW(WeightEstimator(handSettings(), 0.0), std::invalid_argument);
}
