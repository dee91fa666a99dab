#include "adaptive_locomanip/estimation/WeightEstimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace {
// Loader's sanity ranges (not tuned values: config/controller.yaml's weight: section has those).
constexpr double kMinTimeConstant = 0.01;  // s
constexpr double kMaxTimeConstant = 1000.0;
constexpr double kMaxRatio = 10.0;
}  // namespace

WeightSettings WeightSettings::load(const YAML::Node& node, const std::string& prefix) {
  WeightSettings s;
  s.enabled = yaml::getBool(node, prefix, "enabled");
  s.time_constant = yaml::getDouble(node, prefix, "time_constant", kMinTimeConstant, kMaxTimeConstant);
  s.min_ratio = yaml::getDouble(node, prefix, "min_ratio", 0.0, 1.0);
  s.max_ratio = yaml::getDouble(node, prefix, "max_ratio", 1.0, kMaxRatio);
  if (!(s.min_ratio > 0.0)) throw ConfigError(yaml::join(prefix, "min_ratio"), "must be positive");
  return s;
}

WeightEstimator::WeightEstimator(const WeightSettings& settings, double nominal_weight)
    : settings_(settings), nominal_(nominal_weight), weight_(nominal_weight) {
  if (!(nominal_weight > 0.0) || !std::isfinite(nominal_weight)) {
    throw std::invalid_argument("WeightEstimator: nominal weight must be positive and finite");
  }
}

void WeightEstimator::reset() { weight_ = nominal_; }

double WeightEstimator::update(double vertical_force, double dt) {
  if (!settings_.enabled || !(dt > 0.0) || !std::isfinite(vertical_force)) return ratio();
  // Exact discretisation of the first-order low-pass for any dt.
  const double alpha = 1.0 - std::exp(-dt / settings_.time_constant);
  weight_ += alpha * (vertical_force - weight_);
  weight_ = std::clamp(weight_, settings_.min_ratio * nominal_, settings_.max_ratio * nominal_);
  return ratio();
}

}  // namespace adaptive_locomanip
