// TractionEstimator on hand-built trots: stance episodes of two feet, 0.12 s trusted, then 0.08 s with no
// trusted foot (as the controller's trust window gives at a 0.4 s trot), with exact accelerometer readings
// of a known trunk velocity and leg odometry equal to it plus a chosen foot slide. A foot counts after
// 0.03 s of trust: 91 counted ticks per episode (the 30th trusted tick to the 120th). A slide v that starts
// with an episode gives d_k = v q^(k-1), q = 1 - dt / T = 0.999, over its counted ticks k = 1..91, so the
// episode's slip is v (1 - q^91) / (91 (1 - q)) = 0.95626 v.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/control/TractionStage.h"
#include "adaptive_locomanip/estimation/TractionEstimator.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

using namespace adaptive_locomanip;

namespace {

constexpr double kDt = 1e-3;
constexpr double kNominalMu = 0.5;
constexpr double kWeight = 122.0;  // N
constexpr int kTrustedTicks = 120;
constexpr int kGapTicks = 80;
constexpr int kCountedTicks = 91;
constexpr double kQ = 1.0 - kDt / 1.0;  // 1 - dt / T

// The slip of an episode whose feet slide at `v` from its start, the reference having followed the truth.
double firstEpisodeSlip(double v) { return v * (1.0 - std::pow(kQ, kCountedTicks)) / (kCountedTicks * (1.0 - kQ)); }

TractionSettings handSettings() {
  TractionSettings s;
  s.enabled = true;
  s.mu_min = 0.2;
  s.slip_speed = 0.06;
  s.decrease = 0.9;
  s.rise_rate = 0.05;
  s.trust_min = 0.9;
  s.settle_time = 0.03;
  s.reference_time = 1.0;
  return s;
}

// A trunk moving at v(t) = v0 + a t along x, read exactly by the accelerometer.
struct Trot {
  explicit Trot(const TractionSettings& s = handSettings()) : est(s, kNominalMu, kWeight) {}
  TractionEstimator est;
  double t = 0.0;
  double v0 = 0.3;
  Vec3 a = Vec3::Zero();
  double ratio = 0.4;
  double load = 0.0;  // the commanded forces' summed ratio (0: none given)
  std::function<bool(int)> applied_at = [](int) { return true; };  // the MPC's forces applied at tick k
  bool first_pair = true;
  std::function<double(int)> trust_of = [](int) { return 1.0; };  // a stance foot's trust at tick k
  Vec3 accel_bias_body = Vec3::Zero();  // the accelerometer's constant error, trunk frame
  Mat3 R = Mat3::Identity();            // the trunk's rotation
  Vec3 velocity() const { return Vec3(v0, 0.0, 0.0) + a * t; }
  // One episode of the next diagonal pair; slide(k): the feet's sliding velocity at trusted tick k
  // (the odometry then reads the trunk velocity plus it). Then the gap.
  void episode(const std::function<Vec3(int)>& slide) {
    const PerLeg<bool> feet = first_pair ? PerLeg<bool>{true, false, false, true} : PerLeg<bool>{false, true, true, false};
    first_pair = !first_pair;
    for (int k = 0; k < kTrustedTicks + kGapTicks; ++k) {
      t += kDt;
      PerLeg<double> trust{};
      PerLeg<bool> stance{};
      PerLeg<Vec3> legs{};
      for (int leg = 0; leg < kNumLegs; ++leg) {
        stance[leg] = k < kTrustedTicks && feet[leg];
        trust[leg] = stance[leg] ? trust_of(k) : 0.0;
        legs[leg] = velocity() + (k < kTrustedTicks ? slide(k) : Vec3::Zero());
      }
      est.update(a + R * accel_bias_body, legs, trust, stance, ratio, kDt, load, applied_at(k), R);
    }
  }
  void still(int n) {
    for (int i = 0; i < n; ++i) episode([](int) { return Vec3::Zero(); });
  }
};

std::function<Vec3(int)> slide(const Vec3& v) {
  return [v](int) { return v; };
}

}  // namespace

// Feet that hold: odometry and accelerometer agree, nothing is seen, mu stays nominal and F_b is bounded by
// what the nominal pyramid pushes with the weight: 0.5 x 122 = 61 N (no margin given here).
TEST(TractionEstimatorTest, FeetThatHoldSeeNoSlip) {
  Trot trot;
  trot.still(20);
  EXPECT_LT(trot.est.estimate().slip, 1e-9);
  EXPECT_EQ(trot.est.estimate().slips, 0);
  EXPECT_DOUBLE_EQ(trot.est.estimate().mu, kNominalMu);
  EXPECT_NEAR(trot.est.estimate().force_limit, kNominalMu * kWeight, 1e-9);
}

// The bound follows the weight it is given (the weight estimate): 0.5 x 100 N after setWeight(100), from the
// next update on; reset() returns to the nominal weight; a weight that is not positive and finite is refused.
TEST(TractionEstimatorTest, ForceLimitIsMuTimesTheGivenWeight) {
  Trot trot;
  trot.still(1);
  trot.est.setWeight(100.0);
  trot.still(1);
  EXPECT_NEAR(trot.est.estimate().force_limit, kNominalMu * 100.0, 1e-9);
  trot.est.reset();
  EXPECT_NEAR(trot.est.estimate().force_limit, kNominalMu * kWeight, 1e-9);
  EXPECT_THROW(trot.est.setWeight(0.0), std::invalid_argument);
  EXPECT_THROW(trot.est.setWeight(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(trot.est.setWeight(std::nan("")), std::invalid_argument);
}

// The margin (TractionStage gives adaptive.K_D x boundary_layer) is added on good ground only: 0.5 x 122 + 14
// at the nominal mu; after a slide to mu 0.36 (below the nominal) the bound is 0.36 x 122 alone. A negative
// margin is refused.
TEST(TractionEstimatorTest, MarginOnlyAtOrAboveTheNominalMu) {
  TractionEstimator est(handSettings(), kNominalMu, kWeight, 14.0);
  EXPECT_NEAR(est.estimate().force_limit, kNominalMu * kWeight + 14.0, 1e-9);
  Trot trot;
  trot.est = est;
  trot.still(3);
  EXPECT_NEAR(trot.est.estimate().force_limit, kNominalMu * kWeight + 14.0, 1e-9);
  trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
  EXPECT_NEAR(trot.est.estimate().mu, 0.36, 1e-12);
  EXPECT_NEAR(trot.est.estimate().force_limit, 0.36 * kWeight, 1e-9);
  EXPECT_THROW(TractionEstimator(handSettings(), kNominalMu, kWeight, -1.0), std::invalid_argument);
}

// Accelerating at 0.5 m/s^2: the accelerometer's integral (exact for a constant acceleration) follows
// the odometry tick for tick, d = 0.
TEST(TractionEstimatorTest, AccelerationIsNotSlip) {
  Trot trot;
  trot.a = Vec3(0.5, 0.0, 0.0);
  trot.v0 = 0.0;
  for (int i = 0; i < 8; ++i) {
    trot.still(1);
    EXPECT_LT(trot.est.estimate().slip, 1e-9) << i;
  }
  EXPECT_EQ(trot.est.estimate().slips, 0);
}

// A pair of feet that slides at 0.2 m/s: slip 0.95626 x 0.2 = 0.1913 > 0.06. The MPC had commanded a ratio
// of 0.4, so mu = 0.9 x 0.4 = 0.36 and the manipulation force allowed is 0.36 x 122 = 43.92 N. The next
// pair holds: the reference had taken 0.2 (1 - q^91) = 0.0174 m/s of the slide, which that episode sees
// as less than 0.0174 (below the threshold).
TEST(TractionEstimatorTest, SlideLowersMuToBelowTheCommandedRatio) {
  Trot trot;
  trot.still(3);
  trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
  const TractionEstimate& e = trot.est.estimate();
  EXPECT_NEAR(e.slip, firstEpisodeSlip(0.2), 1e-9);
  EXPECT_NEAR(e.slip, 0.1913, 1e-4);
  EXPECT_TRUE(e.slipping);
  EXPECT_EQ(e.slips, 1);
  EXPECT_NEAR(e.mu, 0.36, 1e-12);
  EXPECT_NEAR(e.force_limit, 0.36 * kWeight, 1e-9);
  trot.still(1);
  EXPECT_LT(e.slip, 0.0174);
  EXPECT_FALSE(e.slipping);
}

// After the slip, mu is held until the next episode has ended clean (80 gap ticks after it remain in
// its 200), then rises by rise_rate dt = 5e-5 per tick: 0.36 + 80 x 5e-5 = 0.364, +0.05 per second, back
// to the nominal 0.5 (and F_b's bound to 0.5 x 122 N) within 0.136 / 0.05 = 2.7 s more.
TEST(TractionEstimatorTest, MuRisesSlowlyWhenNoSlipIsSeen) {
  Trot trot;
  trot.still(3);
  trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
  EXPECT_NEAR(trot.est.estimate().mu, 0.36, 1e-12);
  trot.still(1);
  EXPECT_NEAR(trot.est.estimate().mu, 0.364, 1e-9);
  trot.still(5);  // 1.0 s
  EXPECT_NEAR(trot.est.estimate().mu, 0.414, 1e-9);
  trot.still(15);  // 3 s more
  EXPECT_DOUBLE_EQ(trot.est.estimate().mu, kNominalMu);
  EXPECT_NEAR(trot.est.estimate().force_limit, kNominalMu * kWeight, 1e-9);
}

// The ceiling above the nominal mu follows the load (the summed commanded forces' ratio, traction.load_fill
// 0.9): a load of 0.4 leaves room under 0.5 and nothing changes; 0.54 asks for 0.6, reached at
// load_rise_rate (0.25/s, 0.4 s); 0.9 asks for 1.0, held at mu_max 0.7. A slide there lowers mu to 0.9 x the
// commanded ratio as below the nominal (0.65: 0.585; F_b's bound mu x 122 N follows mu up and down); once
// the load falls (0.3) mu returns to the nominal at rise_rate (0.085 / 0.05 = 1.7 s), not below it.
TEST(TractionEstimatorTest, CeilingAboveTheNominalFollowsTheLoad) {
  TractionSettings s = handSettings();
  s.mu_max = 0.7;
  s.load_fill = 0.9;
  s.load_rise_rate = 0.25;
  Trot trot(s);
  trot.load = 0.4;
  trot.still(10);
  EXPECT_DOUBLE_EQ(trot.est.estimate().mu, kNominalMu);
  trot.load = 0.54;
  trot.still(5);  // 1 s
  EXPECT_NEAR(trot.est.estimate().mu, 0.6, 1e-12);
  EXPECT_NEAR(trot.est.estimate().force_limit, 0.6 * kWeight, 1e-9);
  trot.load = 0.9;
  trot.still(5);
  EXPECT_DOUBLE_EQ(trot.est.estimate().mu, 0.7);
  trot.ratio = 0.65;
  trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
  EXPECT_TRUE(trot.est.estimate().slipping);
  EXPECT_NEAR(trot.est.estimate().mu, 0.585, 1e-12);
  EXPECT_NEAR(trot.est.estimate().force_limit, 0.585 * kWeight, 1e-9);
  trot.load = 0.3;
  trot.still(15);  // 3 s
  EXPECT_DOUBLE_EQ(trot.est.estimate().mu, kNominalMu);
}

// A clear slip (0.2 m/s: 0.1913 > cap_slip_speed 0.09) caps the widening at the mu it left (0.585) while the
// load still asks for 0.7; one just past slip_speed (0.07 m/s: 0.0669) lowers mu as well but not the cap,
// so mu comes back to 0.7 (0.115 at load_rise_rate 0.25/s: 0.46 s).
TEST(TractionEstimatorTest, OnlyAClearSlipCapsTheWidening) {
  TractionSettings s = handSettings();
  s.mu_max = 0.7;
  s.load_fill = 0.9;
  s.load_rise_rate = 0.25;
  s.cap_slip_speed = 0.09;
  s.cap_relax_rate = 0.0;
  for (const double v : {0.07, 0.2}) {
    Trot trot(s);
    trot.load = 0.9;
    trot.still(10);
    ASSERT_DOUBLE_EQ(trot.est.estimate().mu, 0.7);
    trot.ratio = 0.65;
    trot.episode(slide(Vec3(v, 0.0, 0.0)));
    EXPECT_NEAR(trot.est.estimate().slip, firstEpisodeSlip(v), 1e-9);
    EXPECT_NEAR(trot.est.estimate().mu, 0.585, 1e-12) << v;
    trot.still(10);  // 2 s
    EXPECT_NEAR(trot.est.estimate().mu, v < 0.1 ? 0.7 : 0.585, 1e-12) << v;
  }
}

// A slide below slip_speed (0.95626 x 0.05 = 0.0478 < 0.06 m/s) is measured and ignored; a lateral slide
// counts as one along x does (horizontal norm 0.1: 0.0956); a vertical odometry offset does not.
TEST(TractionEstimatorTest, ThresholdAndDirections) {
  {
    Trot trot;
    trot.still(3);
    trot.episode(slide(Vec3(0.05, 0.0, 0.0)));
    EXPECT_NEAR(trot.est.estimate().slip, firstEpisodeSlip(0.05), 1e-9);
    EXPECT_FALSE(trot.est.estimate().slipping);
    EXPECT_DOUBLE_EQ(trot.est.estimate().mu, kNominalMu);
  }
  {
    Trot trot;
    trot.still(3);
    trot.episode(slide(Vec3(0.06, 0.08, 0.0)));
    EXPECT_NEAR(trot.est.estimate().slip, firstEpisodeSlip(0.1), 1e-9);
    EXPECT_TRUE(trot.est.estimate().slipping);
  }
  {
    Trot trot;
    trot.still(3);
    trot.episode(slide(Vec3(0.0, 0.0, 0.3)));
    EXPECT_LT(trot.est.estimate().slip, 1e-9);
  }
}

// A slip at a small commanded ratio (0.1) cannot take mu below mu_min = 0.2; with the estimate disabled
// the slip is still counted but mu stays at the MPC's.
TEST(TractionEstimatorTest, FloorAndDisabled) {
  {
    Trot trot;
    trot.ratio = 0.1;
    trot.still(3);
    trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
    EXPECT_DOUBLE_EQ(trot.est.estimate().mu, 0.2);
  }
  {
    TractionSettings s = handSettings();
    s.enabled = false;
    Trot trot(s);
    trot.still(3);
    trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
    EXPECT_EQ(trot.est.estimate().slips, 1);
    EXPECT_DOUBLE_EQ(trot.est.estimate().mu, kNominalMu);
  }
}

// A sliding foot chatters: its force, and so its trust, drops to zero for 3 of every 6 ms after the first
// trusted 5 ms. Its clock does not restart, and the ticks with trust 0 carry no weight: of the ticks
// k = 29..119 those with k mod 6 < 3 count (45), the reference is pulled only on those, so the episode's
// slip is 0.2 (1 - q^45) / (45 (1 - q)) = 0.2 x 0.97822 = 0.19564.
TEST(TractionEstimatorTest, ChatteringFootStillCounts) {
  Trot trot;
  trot.still(3);
  trot.trust_of = [](int k) { return (k < 5 || k % 6 < 3) ? 1.0 : 0.0; };
  trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
  int counted = 0;
  for (int k = 29; k < kTrustedTicks; ++k) counted += k % 6 < 3 ? 1 : 0;
  EXPECT_EQ(counted, 45);
  const double expected = 0.2 * (1.0 - std::pow(kQ, counted)) / (counted * (1.0 - kQ));
  EXPECT_NEAR(trot.est.estimate().slip, expected, 1e-9);
  EXPECT_TRUE(trot.est.estimate().slipping);
}

// What it cannot see (documented in the header): a slide that goes on at one velocity far longer than T.
// Every pair sliding at 0.2 m/s: the first episode sees 0.1913; the reference takes (1 - q) of d per
// counted tick, so the 50th episode starts with 0.2 q^(49 x 91) = 0.2 e^-4.461 = 0.00231 of it left and
// sees 0.95626 x 0.00231 = 0.00221, far below the threshold.
TEST(TractionEstimatorTest, ALongSteadySlideFades) {
  Trot trot;
  trot.still(2);
  trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
  EXPECT_NEAR(trot.est.estimate().slip, firstEpisodeSlip(0.2), 1e-9);
  for (int i = 1; i < 50; ++i) trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
  EXPECT_NEAR(trot.est.estimate().slip, 0.2 * std::pow(kQ, 49 * kCountedTicks) * firstEpisodeSlip(1.0), 1e-9);
  EXPECT_NEAR(trot.est.estimate().slip, 0.00221, 1e-5);
  EXPECT_FALSE(trot.est.estimate().slipping);
}

// The legs standing on joint PD (a stale plan): the same 0.2 m/s slide that lowers mu to 0.36 above is not
// judged, whether the stand covers the whole episode or only its last counted tick (the stand came
// mid-episode), nor is the episode in which the forces came back (the stand through its first 11 counted
// ticks, 29..39). mu stays nominal, no slip counted.
// The next episode with the forces applied throughout is judged as before (0.9 x 0.4 = 0.36).
TEST(TractionEstimatorTest, NoSlipIsJudgedWhileTheLegsStand) {
  const std::function<bool(int)> stand_from[3] = {[](int) { return false; },
                                                  [](int k) { return k < kTrustedTicks - 1; },
                                                  [](int k) { return k >= 40; }};
  for (int i = 0; i < 3; ++i) {
    Trot trot;
    trot.still(3);
    trot.applied_at = stand_from[i];
    trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
    EXPECT_EQ(trot.est.estimate().slips, 0) << i;
    EXPECT_DOUBLE_EQ(trot.est.estimate().mu, kNominalMu) << i;
    trot.applied_at = [](int) { return true; };
    trot.still(1);
    EXPECT_EQ(trot.est.estimate().slips, 0) << i;
    trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
    EXPECT_EQ(trot.est.estimate().slips, 1) << i;
    EXPECT_NEAR(trot.est.estimate().mu, 0.36, 1e-12) << i;
  }
}

// A constant accelerometer error b: v_ref is pulled towards the odometry only while a foot counts (91 ticks
// of each 200, f = 0.455), so without the bias learnt d settles near b T / f = 0.066 m/s for b = 0.03 m/s^2,
// past slip_speed with every foot holding (the false slips up a slope, docs/ARCHITECTURE.md "Slopes"). With
// bias_time the reference learns b in the trunk's frame: the slip fades, and holds when the trunk then
// pitches 15 deg (the body-fixed error turns with it); a slide is still seen in full.
TEST(TractionEstimatorTest, AccelerometerBiasIsLearntNotSlip) {
  const Vec3 bias(0.03, 0.0, 0.0);
  Trot unlearnt;
  unlearnt.accel_bias_body = bias;
  unlearnt.still(60);
  EXPECT_GT(unlearnt.est.estimate().slip, 0.06);
  EXPECT_GT(unlearnt.est.estimate().slips, 0);

  TractionSettings s = handSettings();
  s.bias_time = 4.0;
  Trot trot(s);
  trot.accel_bias_body = bias;
  trot.still(60);  // 12 s
  EXPECT_EQ(trot.est.estimate().slips, 0);
  EXPECT_LT(trot.est.estimate().slip, 0.01);
  EXPECT_NEAR(trot.est.estimate().accel_bias.x(), bias.x(), 0.003);
  trot.R = Eigen::AngleAxisd(-15.0 * M_PI / 180.0, Vec3::UnitY()).toRotationMatrix();
  trot.still(10);
  EXPECT_EQ(trot.est.estimate().slips, 0);
  EXPECT_LT(trot.est.estimate().slip, 0.01);
  trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
  EXPECT_TRUE(trot.est.estimate().slipping);
  EXPECT_NEAR(trot.est.estimate().slip, firstEpisodeSlip(0.2), 0.01);
}

// Feet that slide for seconds are not learnt as a bias: an episode's change is dropped when it slipped or
// while mu_hat is below the nominal after a slip.
TEST(TractionEstimatorTest, SlidesAreNotLearntAsBias) {
  TractionSettings s = handSettings();
  s.bias_time = 4.0;
  Trot trot(s);
  trot.still(3);
  for (int i = 0; i < 10; ++i) trot.episode(slide(Vec3(0.2, 0.0, 0.0)));
  EXPECT_GT(trot.est.estimate().slips, 0);
  trot.still(5);  // mu_hat still below the nominal: nothing learnt either
  EXPECT_LT(trot.est.estimate().mu, kNominalMu);
  EXPECT_EQ(trot.est.estimate().accel_bias.norm(), 0.0);
}

TEST(TractionEstimatorTest, LoadsAndRejects) {
  const YAML::Node root = yaml::loadFile(test::sourcePath("config/controller.yaml"));
  const TractionSettings s = TractionSettings::load(yaml::child(root, "", "traction"), "traction");
  EXPECT_TRUE(s.enabled);
  EXPECT_GT(s.mu_min, 0.0);
  EXPECT_GT(s.bias_time, 0.0);  // the shipped config learns the accelerometer's bias
  YAML::Node bad = YAML::Clone(yaml::child(root, "", "traction"));
  bad["decrease"] = 1.5;
  try {
    TractionSettings::load(bad, "traction");
    FAIL() << "decrease 1.5 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("traction.decrease"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TractionEstimator(s, 0.1, kWeight), ConfigError);  // mu_min above the nominal mu
  EXPECT_GE(s.mu_max, 0.5);
  EXPECT_THROW(TractionEstimator(s, s.mu_max + 0.1, kWeight), ConfigError);  // mu_max below the nominal mu
}

// The load ratio is that of the stance forces' sum, per terrain axis: what the robot as a whole asks of the
// ground, the least the largest foot's ratio can be (opposite tangential forces cancel in it); swing legs
// do not count; forces along a sloped plane's normal have none.
TEST(TractionStageTest, LoadRatioIsTheSummedForcesRatio) {
  const PerLeg<Vec3> f{Vec3(10.0, 0.0, 50.0), Vec3(-4.0, 3.0, 50.0), Vec3(30.0, 0.0, 40.0), Vec3(0.0, 0.0, 60.0)};
  const PerLeg<bool> stance{true, true, false, false};
  const Vec3 up(0.0, 0.0, 1.0);
  const auto square = FrictionPyramid::Square;
  const auto inscribed = FrictionPyramid::Inscribed;
  EXPECT_NEAR(TractionStage::commandedRatio(f, stance, up, square), 0.2, 1e-12);
  EXPECT_NEAR(TractionStage::loadRatio(f, stance, up, square), 6.0 / 100.0, 1e-12);
  // Inscribed: each foot's |fx| + |fy| (foot 1: 7 / 50), and the load sums them: (10 + 7) / 100.
  EXPECT_NEAR(TractionStage::commandedRatio(f, stance, up, inscribed), 0.2, 1e-12);
  EXPECT_NEAR(TractionStage::loadRatio(f, stance, up, inscribed), 17.0 / 100.0, 1e-12);
  const PerLeg<Vec3> diagonal{Vec3(6.0, -6.0, 50.0), Vec3(0.0, 0.0, 50.0), Vec3::Zero(), Vec3::Zero()};
  EXPECT_NEAR(TractionStage::commandedRatio(diagonal, stance, up, square), 0.12, 1e-12);
  EXPECT_NEAR(TractionStage::commandedRatio(diagonal, stance, up, inscribed), 0.24, 1e-12);
  // Octagon: each foot's max + (sqrt2 - 1) min of |fx|, |fy| (foot 1: (4 + 0.414 3) / 50 = 0.105), the load that
  // of the sum (6, 3, 100), as the square's: the feet's octagons of one mu sum to the octagon of their fz.
  const auto octagon = FrictionPyramid::Octagon;
  const double tan22 = std::sqrt(2.0) - 1.0;  // tan 22.5 deg
  EXPECT_NEAR(TractionStage::commandedRatio(f, stance, up, octagon), 0.2, 1e-12);
  EXPECT_NEAR(TractionStage::loadRatio(f, stance, up, octagon), (6.0 + 3.0 * tan22) / 100.0, 1e-12);
  // On the diagonal the octagon's measure is the cone's, |f_t| / n.f = 6 sqrt2 / 50.
  EXPECT_NEAR(TractionStage::commandedRatio(diagonal, stance, up, octagon), 6.0 * std::sqrt(2.0) / 50.0, 1e-12);
  const double a = 15.0 * M_PI / 180.0;
  const Vec3 n(-std::sin(a), 0.0, std::cos(a));
  const PerLeg<Vec3> normal_only{60.0 * n, 60.0 * n, Vec3::Zero(), Vec3::Zero()};
  for (const auto pyramid : {square, inscribed, octagon}) {
    EXPECT_NEAR(TractionStage::loadRatio(normal_only, stance, n, pyramid), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(TractionStage::loadRatio(f, PerLeg<bool>{}, up, pyramid), 0.0);
  }
}

// The stage's bound on F_b is mu_hat times its own weight estimate of the applied vertical forces (the MPC
// stage's filter on the same forces): a standing A1 (ideal sim) whose legs apply 0.8 m0 g for 10 s (ten
// weight.time_constant's) reads 0.8 m0 g within e^-10 of the 0.2 m0 g step, so the bound is 0.5 x 0.8 m0 g
// plus the margin K_D Phi (adaptive.K_D x boundary_layer, 200 x 0.07 = 14 N);
// while the legs stand on joint PD (safe_stand) the applied forces are none and the estimate holds.
TEST(TractionStageTest, ForceLimitIsMuTimesTheWeightOfTheAppliedForces) {
  const RobotParams params = RobotParams::load(ScenarioRunner::defaultRobotParamsPath());
  const ControllerSettings settings =
      loadControllerSettings(ScenarioRunner::defaultConfigPath(), YAML::Node(), "trot", "adaptive");
  ASSERT_DOUBLE_EQ(settings.weight.time_constant, 1.0);
  MujocoSim sim(ScenarioRunner::defaultRobotModelPath(), TerrainSpec{}, ObjectSpec{}, params, SimSettings{});
  sim.reset();
  EstimationStage estimation(params, settings);
  estimation.reset(sim.read());
  TractionStage stage(params, settings);
  stage.reset();
  const double m0g = params.srb_mass * params.gravity;
  const double margin = settings.adaptive.K_D * settings.adaptive.boundary_layer;
  EXPECT_NEAR(margin, 14.0, 1e-9);
  EXPECT_NEAR(stage.output().force_limit, settings.mpc.mu * m0g + margin, 1e-9);
  MpcStageOutput applied;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    applied.contact[leg] = true;
    applied.force_world[leg] = Vec3(0.0, 0.0, 0.2 * m0g);
  }
  // The first update has no last tick: its forces do not count (as in MpcStage, and as the ROS graph has none).
  stage.update(estimation, applied);
  EXPECT_DOUBLE_EQ(stage.weight().weight(), m0g);
  const int ticks = static_cast<int>(std::lround(10.0 / settings.dt));
  for (int k = 1; k < ticks; ++k) stage.update(estimation, applied);
  // ticks - 1 steps of the 1 s first-order filter toward 0.8 m0g: within 0.2 m0g exp(-(ticks - 1) dt).
  EXPECT_NEAR(stage.weight().weight(), 0.8 * m0g, 0.2 * m0g * std::exp(-(ticks - 1) * settings.dt) + 1e-9);
  EXPECT_NEAR(stage.output().mu, settings.mpc.mu, 1e-12);
  EXPECT_NEAR(stage.output().force_limit, stage.output().mu * stage.weight().weight() + margin, 1e-9);
  EXPECT_NEAR(stage.output().force_limit, settings.mpc.mu * 0.8 * m0g + margin, 0.01);
  const double held = stage.weight().weight();
  applied.safe_stand = true;
  for (int k = 0; k < 100; ++k) stage.update(estimation, applied);
  EXPECT_DOUBLE_EQ(stage.weight().weight(), held);
}
