#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/gait/GaitScheduler.h"

using namespace adaptive_locomanip;

namespace {

YAML::Node gaitsNode() { return yaml::child(yaml::loadFile(test::sourcePath("config/controller.yaml")), "", "gaits"); }

// The phase of a leg reconstructed from the scheduler's outputs, in [0, 1).
double phaseOf(const GaitScheduler& g, int leg) {
  const double duty = g.settings().duty;
  return g.inContact(leg) ? g.stancePhase(leg) * duty : duty + g.swingPhase(leg) * (1.0 - duty);
}

void expectThrowsNaming(const YAML::Node& gaits, const std::string& name, const std::string& key) {
  try {
    GaitSettings::load(gaits, "gaits", name);
    FAIL() << "no ConfigError for " << key;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(GaitSettings, LoadsTrotAndStandFromConfig) {
  const YAML::Node gaits = gaitsNode();
  const GaitSettings trot = GaitSettings::load(gaits, "gaits", "trot");
  EXPECT_EQ(trot.name, "trot");
  EXPECT_DOUBLE_EQ(trot.period, 0.4);
  EXPECT_DOUBLE_EQ(trot.duty, 0.5);
  EXPECT_DOUBLE_EQ(trot.offset[FR], 0.0);
  EXPECT_DOUBLE_EQ(trot.offset[FL], 0.5);
  EXPECT_DOUBLE_EQ(trot.offset[RR], 0.5);
  EXPECT_DOUBLE_EQ(trot.offset[RL], 0.0);
  const GaitSettings stand = GaitSettings::load(gaits, "gaits", "stand");
  EXPECT_DOUBLE_EQ(stand.duty, 1.0);
}

TEST(GaitSettings, RejectsBadValuesNamingTheKey) {
  expectThrowsNaming(YAML::Load("trot: {period: 0.4, duty: 0.0, offset: [0, 0.5, 0.5, 0]}"), "trot",
                     "gaits.trot.duty");
  expectThrowsNaming(YAML::Load("trot: {period: 0.4, duty: 1.2, offset: [0, 0.5, 0.5, 0]}"), "trot",
                     "gaits.trot.duty");
  expectThrowsNaming(YAML::Load("trot: {duty: 0.5, offset: [0, 0.5, 0.5, 0]}"), "trot", "gaits.trot.period");
  expectThrowsNaming(YAML::Load("trot: {period: 0.0, duty: 0.5, offset: [0, 0.5, 0.5, 0]}"), "trot",
                     "gaits.trot.period");
  expectThrowsNaming(YAML::Load("trot: {period: 0.4, duty: 0.5}"), "trot", "gaits.trot.offset");
  expectThrowsNaming(YAML::Load("trot: {period: 0.4, duty: 0.5, offset: [0, 0.5, 0.5]}"), "trot",
                     "gaits.trot.offset");
  expectThrowsNaming(YAML::Load("trot: {period: 0.4, duty: 0.5, offset: [0, 1.0, 0.5, 0]}"), "trot",
                     "gaits.trot.offset[1]");
  expectThrowsNaming(YAML::Load("trot: {period: 0.4, duty: 0.5, offset: [0, 0.5, 0.5, 0]}"), "pace",
                     "gaits.pace");
}

TEST(GaitScheduler, TrotHandDerivedPhases) {
  GaitScheduler g(GaitSettings::load(gaitsNode(), "gaits", "trot"));
  // t = 0.05 s of a 0.4 s period: FR/RL at phase 0.125 (stance 0.25), FL/RR at 0.625 (swing 0.25).
  g.update(0.05);
  EXPECT_TRUE(g.inContact(FR));
  EXPECT_TRUE(g.inContact(RL));
  EXPECT_FALSE(g.inContact(FL));
  EXPECT_FALSE(g.inContact(RR));
  EXPECT_NEAR(g.stancePhase(FR), 0.25, 1e-12);
  EXPECT_NEAR(g.swingPhase(FL), 0.25, 1e-12);
  EXPECT_NEAR(g.stanceDuration(), 0.2, 1e-12);
  EXPECT_NEAR(g.swingDuration(), 0.2, 1e-12);
  // t = 0.3 s: FR/RL at phase 0.75 (swing 0.5), FL/RR at 0.25 (stance 0.5).
  g.update(0.3);
  EXPECT_FALSE(g.inContact(FR));
  EXPECT_NEAR(g.swingPhase(FR), 0.5, 1e-12);
  EXPECT_TRUE(g.inContact(RR));
  EXPECT_NEAR(g.stancePhase(RR), 0.5, 1e-12);
}

TEST(GaitScheduler, TrotDiagonalPairsInOppositePhase) {
  GaitScheduler g(GaitSettings::load(gaitsNode(), "gaits", "trot"));
  const double dt = 1e-3;
  for (int k = 0; k < 2000; ++k) {
    g.update(k * dt + 0.5 * dt);  // half-step offset keeps samples off the switching instants
    EXPECT_EQ(g.inContact(FR), g.inContact(RL));
    EXPECT_EQ(g.inContact(FL), g.inContact(RR));
    EXPECT_NE(g.inContact(FR), g.inContact(FL));
    EXPECT_NEAR(phaseOf(g, FR), phaseOf(g, RL), 1e-9);
    const double d = std::fabs(phaseOf(g, FR) - phaseOf(g, FL));
    EXPECT_NEAR(d, 0.5, 1e-9);
  }
}

TEST(GaitScheduler, StanceFractionEqualsDutyAndPhasesAreContinuous) {
  GaitSettings s;
  s.period = 0.5;
  s.duty = 0.6;
  s.offset = {0.0, 0.25, 0.5, 0.75};
  GaitScheduler g(s);
  const int n = 5000;  // samples per period
  const double dt = s.period / n;
  PerLeg<int> stance{};
  PerLeg<double> prev{};
  const double t0 = 1.234;  // an arbitrary start, not a period boundary
  for (int k = 0; k <= 3 * n; ++k) {
    g.update(t0 + (k + 0.5) * dt);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double ph = phaseOf(g, leg);
      EXPECT_GE(ph, 0.0);
      EXPECT_LT(ph, 1.0);
      EXPECT_GE(g.stancePhase(leg), 0.0);
      EXPECT_LT(g.stancePhase(leg), 1.0);
      EXPECT_GE(g.swingPhase(leg), 0.0);
      EXPECT_LT(g.swingPhase(leg), 1.0);
      if (k > 0) {
        // Advances by dt / period each sample, wrapping once per period.
        double step = ph - prev[leg];
        if (step < 0.0) step += 1.0;
        EXPECT_NEAR(step, dt / s.period, 1e-9) << "leg " << leg << " k " << k;
      }
      prev[leg] = ph;
      if (k < 3 * n && g.inContact(leg)) ++stance[leg];
    }
  }
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(stance[leg], static_cast<int>(std::lround(3 * n * s.duty)));
}

TEST(GaitScheduler, ContactTableAgreesWithContactAtAndUpdate) {
  GaitScheduler g(GaitSettings::load(gaitsNode(), "gaits", "trot"));
  const double t = 0.137, dt = 0.04;
  const auto table = g.contactTable(t, 10, dt);
  ASSERT_EQ(table.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    g.update(t + k * dt);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_EQ(table[k][leg], g.contactAt(leg, t + k * dt));
      EXPECT_EQ(table[k][leg], g.inContact(leg));
    }
  }
  // 0.137 s is phase 0.3425 for FR: stance; after 0.04 s 0.4425 stance; 0.08 s 0.5425 swing.
  EXPECT_TRUE(table[0][FR]);
  EXPECT_TRUE(table[1][FR]);
  EXPECT_FALSE(table[2][FR]);
  EXPECT_FALSE(table[2][RR] == table[2][FR]);
}

TEST(GaitScheduler, StandNeverSwings) {
  GaitScheduler g(GaitSettings::load(gaitsNode(), "gaits", "stand"));
  for (int k = 0; k < 1000; ++k) {
    const double t = -0.2 + k * 1.3e-3;
    g.update(t);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_TRUE(g.inContact(leg));
      EXPECT_TRUE(g.contactAt(leg, t));
      EXPECT_DOUBLE_EQ(g.swingPhase(leg), 0.0);
      EXPECT_GE(g.stancePhase(leg), 0.0);
      EXPECT_LT(g.stancePhase(leg), 1.0);
    }
  }
  EXPECT_DOUBLE_EQ(g.swingDuration(), 0.0);
}

TEST(GaitScheduler, SetGaitTakesEffectAtNextUpdate) {
  const YAML::Node gaits = gaitsNode();
  GaitScheduler g(GaitSettings::load(gaits, "gaits", "trot"));
  g.update(0.3);
  EXPECT_FALSE(g.inContact(FR));
  g.setGait(GaitSettings::load(gaits, "gaits", "stand"));
  g.update(0.3);
  EXPECT_TRUE(g.inContact(FR));
  EXPECT_EQ(g.settings().name, "stand");
}
