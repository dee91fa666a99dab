// FootSlideDetector on hand cases: two diagonal stance feet pushing forward (commanded force along +x), the
// trunk at 0.3 m/s. A foot that slides backwards at v reads the trunk at 0.3 + v; with a 30 ms low-pass the
// excess after k ticks is v (1 - (1 - dt / tau)^k): 0.96 v after 100 ticks.
#include <gtest/gtest.h>

#include <cmath>

#include "adaptive_locomanip/estimation/FootSlideDetector.h"

using namespace adaptive_locomanip;

namespace {

constexpr double kDt = 1e-3;
constexpr double kTau = 0.03;
constexpr double kSlide = 0.06;
constexpr int kTicks = 100;
const double kFilter = 1.0 - std::pow(1.0 - kDt / kTau, kTicks);  // share of a step after kTicks

struct Pair {
  FootSlideDetector det{FootSlideSettings{kSlide, kTau}};
  PerLeg<Vec3> velocity{};
  PerLeg<bool> stance{true, false, false, true};  // FR and RL
  PerLeg<double> trust{1.0, 0.0, 0.0, 1.0};
  PerLeg<Vec3> force{Vec3(15.0, 0.0, 50.0), Vec3::Zero(), Vec3::Zero(), Vec3(15.0, 0.0, 50.0)};
  // FR reads the trunk plus fr_error, RL plus rl_error, for kTicks.
  const PerLeg<double>& run(const Vec3& fr_error, const Vec3& rl_error) {
    for (int k = 0; k < kTicks; ++k) {
      velocity[0] = Vec3(0.3, 0.0, 0.0) + fr_error;
      velocity[3] = Vec3(0.3, 0.0, 0.0) + rl_error;
      det.update(velocity, stance, trust, force, Vec3::UnitZ(), kDt);
    }
    return det.trust();
  }
};

}  // namespace

TEST(FootSlideDetector, HoldingFeetKeepFullTrust) {
  Pair p;
  const auto& trust = p.run(Vec3::Zero(), Vec3::Zero());
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_DOUBLE_EQ(trust[leg], 1.0) << leg;
}

TEST(FootSlideDetector, TheFootThatReadsFasterAlongItsForceLosesTrust) {
  Pair p;
  const auto& trust = p.run(Vec3(0.15, 0.0, 0.0), Vec3::Zero());  // FR slides backwards at 0.15 m/s
  EXPECT_NEAR(p.det.excess()[0], 0.15 * kFilter, 1e-9);
  EXPECT_DOUBLE_EQ(trust[0], 0.0);  // excess 0.144 beyond twice the slide speed
  EXPECT_DOUBLE_EQ(trust[3], 1.0);  // RL reads slower along its force: it holds
  EXPECT_DOUBLE_EQ(p.det.excess()[3], 0.0);
}

TEST(FootSlideDetector, TrustFallsLinearlyBetweenOnceAndTwiceTheSlideSpeed) {
  Pair p;
  const double v = 0.09 / kFilter;  // excess 0.09 after kTicks: halfway
  p.run(Vec3(v, 0.0, 0.0), Vec3::Zero());
  EXPECT_NEAR(p.det.trust()[0], 0.5, 1e-9);
}

TEST(FootSlideDetector, AnErrorAcrossTheForceIsNotASlideAgainstIt) {
  Pair p;
  p.run(Vec3(0.0, 0.2, 0.0), Vec3::Zero());  // FR reads 0.2 m/s sideways, its force is along x
  EXPECT_DOUBLE_EQ(p.det.trust()[0], 1.0);
  EXPECT_DOUBLE_EQ(p.det.trust()[3], 1.0);
}

TEST(FootSlideDetector, FeetThatSlideAlikeAreNotToldApart) {
  Pair p;
  p.run(Vec3(0.2, 0.0, 0.0), Vec3(0.2, 0.0, 0.0));  // the whole robot slides: the traction estimate's case
  EXPECT_DOUBLE_EQ(p.det.trust()[0], 1.0);
  EXPECT_DOUBLE_EQ(p.det.trust()[3], 1.0);
}

TEST(FootSlideDetector, ExcessHeldThroughChatterAndRestartedAtTouchdown) {
  Pair p;
  p.run(Vec3(0.15, 0.0, 0.0), Vec3::Zero());
  const double before = p.det.excess()[0];
  p.trust[0] = 0.0;  // its force drops to zero for a few ms: neither compared nor updated
  p.run(Vec3(1.0, 0.0, 0.0), Vec3::Zero());
  EXPECT_DOUBLE_EQ(p.det.excess()[0], before);
  EXPECT_DOUBLE_EQ(p.det.trust()[0], 0.0);
  p.stance[0] = false;  // lift-off: swing keeps full trust, the next stance starts from 0
  p.run(Vec3::Zero(), Vec3::Zero());
  EXPECT_DOUBLE_EQ(p.det.excess()[0], 0.0);
  EXPECT_DOUBLE_EQ(p.det.trust()[0], 1.0);
}

TEST(FootSlideDetector, OffWithoutTimeConstant) {
  FootSlideDetector det{FootSlideSettings{kSlide, 0.0}};
  PerLeg<Vec3> v{Vec3(1.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  PerLeg<bool> stance{true, true, true, true};
  PerLeg<double> trust{1.0, 1.0, 1.0, 1.0};
  PerLeg<Vec3> f{Vec3(10.0, 0.0, 40.0), Vec3(10.0, 0.0, 40.0), Vec3(10.0, 0.0, 40.0), Vec3(10.0, 0.0, 40.0)};
  for (int k = 0; k < kTicks; ++k) det.update(v, stance, trust, f, Vec3::UnitZ(), kDt);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_DOUBLE_EQ(det.trust()[leg], 1.0) << leg;
}
