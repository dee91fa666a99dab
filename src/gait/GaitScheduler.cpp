#include "adaptive_locomanip/gait/GaitScheduler.h"

#include <cmath>

#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace {

struct LegPhase {
  bool contact;
  double stance_phase;  // 0 while in swing
  double swing_phase;   // 0 while in stance
};

// phase = frac(t / period + offset), in [0, 1) also for negative t.
LegPhase legPhase(const GaitSettings& g, int leg, double t) {
  const double cycles = t / g.period + g.offset[leg];
  double phase = cycles - std::floor(cycles);
  if (phase >= 1.0) phase = 0.0;  // floor rounding can leave exactly 1 for tiny negative inputs
  if (phase < g.duty) return {true, phase / g.duty, 0.0};
  return {false, 0.0, (phase - g.duty) / (1.0 - g.duty)};
}

}  // namespace

GaitSettings GaitSettings::load(const YAML::Node& node, const std::string& prefix, const std::string& name) {
  const YAML::Node entry = yaml::child(node, prefix, name);
  const std::string p = yaml::join(prefix, name);
  GaitSettings g;
  g.name = name;
  g.period = yaml::getDouble(entry, p, "period", 0.0, yaml::kInf);
  if (g.period <= 0.0) throw ConfigError(yaml::join(p, "period"), "must be positive");
  g.duty = yaml::getDouble(entry, p, "duty", 0.0, 1.0);
  if (g.duty <= 0.0) throw ConfigError(yaml::join(p, "duty"), "must be in (0, 1]");
  const auto offset = yaml::getVector(entry, p, "offset", kNumLegs, 0.0, 1.0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (offset[leg] >= 1.0) {
      throw ConfigError(yaml::join(p, "offset") + "[" + std::to_string(leg) + "]", "must be in [0, 1)");
    }
    g.offset[leg] = offset[leg];
  }
  return g;
}

GaitScheduler::GaitScheduler(const GaitSettings& settings) : settings_(settings) { update(0.0); }

void GaitScheduler::setGait(const GaitSettings& settings) { settings_ = settings; }

void GaitScheduler::update(double t) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegPhase lp = legPhase(settings_, leg, t);
    contact_[leg] = lp.contact;
    stance_phase_[leg] = lp.stance_phase;
    swing_phase_[leg] = lp.swing_phase;
  }
}

std::vector<PerLeg<bool>> GaitScheduler::contactTable(double t, int horizon, double dt) const {
  std::vector<PerLeg<bool>> table(horizon > 0 ? horizon : 0);
  for (int k = 0; k < horizon; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) table[k][leg] = contactAt(leg, t + k * dt);
  }
  return table;
}

bool GaitScheduler::contactAt(int leg, double t) const { return legPhase(settings_, leg, t).contact; }

}  // namespace adaptive_locomanip
