#include "adaptive_locomanip/estimation/TractionEstimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace {
double horizontalNorm(const Vec3& v) { return std::hypot(v.x(), v.y()); }
}  // namespace

TractionSettings TractionSettings::load(const YAML::Node& node, const std::string& prefix) {
  TractionSettings s;
  s.enabled = yaml::getBool(node, prefix, "enabled");
  s.mu_min = yaml::getDouble(node, prefix, "mu_min", 0.01, 2.0);
  s.mu_max = yaml::getDouble(node, prefix, "mu_max", 0.01, 2.0);
  s.load_fill = yaml::getDouble(node, prefix, "load_fill", 0.1, 1.0);
  s.load_rise_rate = yaml::getDouble(node, prefix, "load_rise_rate", 0.0, 10.0);
  s.cap_slip_speed = yaml::getDouble(node, prefix, "cap_slip_speed", 1e-3, 1.0);
  s.cap_relax_rate = yaml::getDouble(node, prefix, "cap_relax_rate", 0.0, 10.0);
  s.slip_speed = yaml::getDouble(node, prefix, "slip_speed", 1e-3, 1.0);
  s.decrease = yaml::getDouble(node, prefix, "decrease", 0.1, 1.0);
  s.rise_rate = yaml::getDouble(node, prefix, "rise_rate", 0.0, 10.0);
  s.trust_min = yaml::getDouble(node, prefix, "trust_min", 1e-3, 1.0);
  s.settle_time = yaml::getDouble(node, prefix, "settle_time", 0.0, 0.2);
  s.reference_time = yaml::getDouble(node, prefix, "reference_time", 0.01, 100.0);
  s.foot_slide_time = yaml::getDouble(node, prefix, "foot_slide_time", 0.0, 1.0, 0.0);
  s.bias_time = yaml::getDouble(node, prefix, "bias_time", 0.0, 1000.0, 0.0);
  return s;
}

TractionEstimator::TractionEstimator(const TractionSettings& settings, double mu_nominal, double weight,
                                     double force_margin)
    : settings_(settings),
      mu_nominal_(mu_nominal),
      nominal_weight_(weight),
      weight_(weight),
      force_margin_(force_margin) {
  if (!(force_margin >= 0.0) || !std::isfinite(force_margin)) {
    throw std::invalid_argument("TractionEstimator: force margin must be >= 0");
  }
  if (!(mu_nominal > 0.0) || !(weight > 0.0)) {
    throw std::invalid_argument("TractionEstimator: nominal mu and weight must be > 0");
  }
  if (settings_.mu_min > mu_nominal_) throw ConfigError("traction.mu_min", "must not exceed mpc.mu");
  if (settings_.mu_max < mu_nominal_) throw ConfigError("traction.mu_max", "must not be below mpc.mu");
  reset();
}

void TractionEstimator::reset() {
  out_ = TractionEstimate{};
  out_.mu = mu_nominal_;
  weight_ = nominal_weight_;
  out_.force_limit = forceLimit(out_.mu);
  trusted_for_.fill(0.0);
  feet_.fill(false);
  have_ref_ = false;
  v_ref_.setZero();
  bias_step_.setZero();
  d_sum_.setZero();
  d_count_ = 0;
  ratio_max_ = 0.0;
  load_sum_ = 0.0;
  load_count_ = 0;
  load_ = 0.0;
  held_max_ = settings_.mu_max;
  episode_void_ = false;
}

double TractionEstimator::ceiling() const {
  const double top = std::max(mu_nominal_, std::min(settings_.mu_max, held_max_));
  return std::clamp(load_ / settings_.load_fill, mu_nominal_, top);
}

double TractionEstimator::forceLimit(double mu) const {
  return mu * weight_ + (mu >= mu_nominal_ ? force_margin_ : 0.0);
}

void TractionEstimator::setWeight(double weight) {
  if (!(weight > 0.0) || !std::isfinite(weight)) throw std::invalid_argument("TractionEstimator: weight must be > 0");
  weight_ = weight;
}

void TractionEstimator::finishEpisode() {
  if (episode_void_) {
    d_count_ = 0;
    load_count_ = 0;
  }
  episode_void_ = false;
  if (d_count_ > 0) {
    const double slip = horizontalNorm(d_sum_ / d_count_);
    out_.slip = slip;
    out_.slipping = slip > settings_.slip_speed;
    // The bias is learnt from episodes whose feet held, on ground the estimate trusts (mu_hat not lowered
    // by an earlier slip): feet that slide for seconds (mixed_friction) would otherwise be learnt as a bias,
    // at the clamped rate but without end.
    if (!out_.slipping && out_.mu >= mu_nominal_) out_.accel_bias += bias_step_;
    if (out_.slipping) {
      ++out_.slips;
      if (settings_.enabled) {
        out_.mu = std::clamp(settings_.decrease * ratio_max_, settings_.mu_min, out_.mu);
        if (slip > settings_.cap_slip_speed) held_max_ = std::min(held_max_, out_.mu);
      }
    }
  }
  if (load_count_ > 0) load_ = load_sum_ / load_count_;
  d_sum_.setZero();
  d_count_ = 0;
  bias_step_.setZero();
  ratio_max_ = 0.0;
  load_sum_ = 0.0;
  load_count_ = 0;
}

const TractionEstimate& TractionEstimator::update(const Vec3& accel_world, const PerLeg<Vec3>& leg_velocity,
                                                  const PerLeg<double>& trust, const PerLeg<bool>& stance,
                                                  double ratio, double dt, double load_ratio,
                                                  bool forces_applied, const Mat3& body_to_world) {
  PerLeg<bool> feet{};
  Vec3 v_sum = Vec3::Zero();
  double w_sum = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // A foot's clock starts when it is first trusted in its scheduled stance and runs to lift-off, through
    // moments of low trust: a sliding foot chatters (its force drops to zero for a few ms at a time).
    if (!stance[leg]) {
      trusted_for_[leg] = 0.0;
    } else if (trusted_for_[leg] > 0.0 || trust[leg] >= settings_.trust_min) {
      trusted_for_[leg] += dt;
    }
    // Counted from settle_time on (half a tick of tolerance: the sum of dt's rounds), weighted by trust.
    feet[leg] = trusted_for_[leg] >= settings_.settle_time - 0.5 * dt;
    if (!feet[leg] || !(trust[leg] > 0.0)) continue;
    v_sum += trust[leg] * leg_velocity[leg];
    w_sum += trust[leg];
  }
  if (feet != feet_) {
    finishEpisode();
    feet_ = feet;
  }
  if (!forces_applied) episode_void_ = true;
  if (std::isfinite(ratio)) ratio_max_ = std::max(ratio_max_, ratio);
  if (std::isfinite(load_ratio) && load_ratio > 0.0) {
    load_sum_ += load_ratio;
    ++load_count_;
  }

  v_ref_ += dt * (accel_world - body_to_world * out_.accel_bias);
  out_.drift = 0.0;
  if (w_sum > 0.0) {
    const Vec3 v_odo = v_sum / w_sum;
    if (!have_ref_) {
      v_ref_ = v_odo;
      have_ref_ = true;
    }
    const Vec3 d = v_odo - v_ref_;
    d_sum_ += d;
    ++d_count_;
    out_.drift = horizontalNorm(d);
    v_ref_ += (dt / settings_.reference_time) * d;
    if (settings_.bias_time > 0.0) {
      const double c = settings_.slip_speed;
      const Vec3 clamped = d.cwiseMax(-c).cwiseMin(c);
      bias_step_ -= (dt / (settings_.reference_time * settings_.bias_time)) * (body_to_world.transpose() * clamped);
    }
  }
  if (settings_.enabled && !out_.slipping) {
    // Towards the ceiling: up to the nominal at rise_rate (after a slip), above it at load_rise_rate (the
    // load asks for it: a robot held back meanwhile winds F_b up), down at rise_rate (the load has fallen).
    held_max_ = std::min(settings_.mu_max, held_max_ + settings_.cap_relax_rate * dt);
    const double top = ceiling();
    if (out_.mu < top) {
      const double rate = out_.mu < mu_nominal_ ? settings_.rise_rate : settings_.load_rise_rate;
      out_.mu = std::min({top, out_.mu + rate * dt, out_.mu < mu_nominal_ ? mu_nominal_ : top});
    } else {
      out_.mu = std::max(top, out_.mu - settings_.rise_rate * dt);
    }
  }
  out_.force_limit = forceLimit(out_.mu);
  return out_;
}

}  // namespace adaptive_locomanip
