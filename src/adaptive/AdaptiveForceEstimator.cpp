#include "adaptive_locomanip/adaptive/AdaptiveForceEstimator.h"

#include <algorithm>
#include <cstdio>

#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace {

constexpr int kPushAxis = 0;  // heading-frame x, along the motion: the one axis that drives m_hat

// s - Phi sat(s / Phi) per component: the distance of s from the boundary layer |s| <= Phi.
Vec3 outsideBoundaryLayer(const Vec3& s, double phi) { return s - s.cwiseMax(-phi).cwiseMin(phi); }

// True when a change dF of a force component already beyond +-limit would push it further out.
bool windsUp(double F_unclamped, double dF, double limit) {
  return (F_unclamped > limit && dF > 0.0) || (F_unclamped < -limit && dF < 0.0);
}

// A hysteresis gate's release level: defaults to its engage level (key `engage_key`) and may not exceed it.
double loadReleaseLevel(const YAML::Node& node, const std::string& prefix, const std::string& key,
                        const std::string& engage_key, double engage) {
  const double release = yaml::getDouble(node, prefix, key, 0.0, yaml::kInf, engage);
  if (release > engage) {
    throw ConfigError(yaml::join(prefix, key), "must be at most " + engage_key + " (" + std::to_string(engage) + ")");
  }
  return release;
}

}  // namespace

void AdaptiveGains::validate(const std::string& prefix) const {
  const char* names[5] = {"lambda", "K_D", "Gamma_m", "Gamma_f", "boundary_layer"};
  const double values[5] = {lambda, K_D, Gamma_m, Gamma_f, boundary_layer};
  for (int i = 0; i < 5; ++i) yaml::checkRange(values[i], yaml::join(prefix, names[i]), 0.0, yaml::kInf);
  if (lambda <= 0.0) throw ConfigError(yaml::join(prefix, "lambda"), "must be positive");
}

AdaptiveGains AdaptiveSettings::gains() const { return {lambda, K_D, Gamma_m, Gamma_f, boundary_layer}; }

void AdaptiveSettings::setGains(const AdaptiveGains& g) {
  lambda = g.lambda;
  K_D = g.K_D;
  Gamma_m = g.Gamma_m;
  Gamma_f = g.Gamma_f;
  boundary_layer = g.boundary_layer;
}

AdaptiveSettings AdaptiveSettings::load(const YAML::Node& node, const std::string& prefix) {
  // `enabled` is read by the caller (it selects the baseline MPC), not here.
  AdaptiveSettings s;
  AdaptiveGains g;
  g.lambda = yaml::getDouble(node, prefix, "lambda", 0.0, yaml::kInf);
  g.K_D = yaml::getDouble(node, prefix, "K_D", 0.0, yaml::kInf);
  g.Gamma_m = yaml::getDouble(node, prefix, "Gamma_m", 0.0, yaml::kInf);
  g.Gamma_f = yaml::getDouble(node, prefix, "Gamma_f", 0.0, yaml::kInf);
  g.boundary_layer = yaml::getDouble(node, prefix, "boundary_layer", 0.0, yaml::kInf);
  g.validate(prefix);
  s.setGains(g);
  s.Y_f = yaml::getDouble(node, prefix, "Y_f", 1e-6, 1e3, 1.0);
  const auto axes = yaml::getVector(node, prefix, "active_axes", 3, 0.0, 1.0);
  for (int i = 0; i < 3; ++i) {
    if (axes[i] != 0.0 && axes[i] != 1.0) {
      throw ConfigError(yaml::join(prefix, "active_axes") + "[" + std::to_string(i) + "]", "must be 0 or 1");
    }
    s.active_axes[i] = axes[i];
  }
  const char* bounds[3] = {"mass_hat_max", "theta_hat_max", "force_max"};
  double* values[3] = {&s.mass_hat_max, &s.theta_hat_max, &s.force_max};
  for (int i = 0; i < 3; ++i) {
    *values[i] = yaml::getDouble(node, prefix, bounds[i], 0.0, yaml::kInf);
    if (*values[i] <= 0.0) throw ConfigError(yaml::join(prefix, bounds[i]), "must be positive");
  }
  s.heading_steer_gain = yaml::getDouble(node, prefix, "heading_steer_gain", 0.0, yaml::kInf, 0.0);
  s.steer_min_push_force = yaml::getDouble(node, prefix, "steer_min_push_force", 0.0, yaml::kInf, 0.0);
  s.steer_release_push_force =
      loadReleaseLevel(node, prefix, "steer_release_push_force", "steer_min_push_force", s.steer_min_push_force);
  s.steer_force_time_constant = yaml::getDouble(node, prefix, "steer_force_time_constant", 0.0, yaml::kInf, 0.0);
  s.steer_min_learnt_force = yaml::getDouble(node, prefix, "steer_min_learnt_force", 0.0, yaml::kInf, 0.0);
  s.steer_release_learnt_force = loadReleaseLevel(node, prefix, "steer_release_learnt_force",
                                                  "steer_min_learnt_force", s.steer_min_learnt_force);
  // theta is in F / Y_f units (kg for Y_f = g): a bound beyond force_max / Y_f could never be applied and
  // only lets theta_hat wind up; this also rejects a bound written in newtons.
  const double theta_limit = s.force_max / s.Y_f;
  if (s.theta_hat_max > theta_limit * (1.0 + 1e-9)) {
    char limit[32];
    std::snprintf(limit, sizeof(limit), "%.4g", theta_limit);
    throw ConfigError(yaml::join(prefix, "theta_hat_max"),
                      std::string("is in theta's units (kg when Y_f = g) and must be at most force_max / Y_f = ") +
                          limit);
  }
  return s;
}

AdaptiveForceEstimator::AdaptiveForceEstimator(const AdaptiveSettings& settings) : settings_(settings) {
  reset();
}

void AdaptiveForceEstimator::reset() { state_ = AdaptiveState(); }

void AdaptiveForceEstimator::setGains(const AdaptiveGains& gains) {
  gains.validate("adaptive");
  settings_.setGains(gains);
}

Vec3 AdaptiveForceEstimator::update(const Vec3& x, const Vec3& x_dot, const Vec3& x_d, const Vec3& x_dot_d,
                                    const Vec3& x_ddot_d, double dt) {
  return update(x, x_dot, x_d, x_dot_d, x_ddot_d, dt, Vec3::Constant(settings_.force_max));
}

Vec3 AdaptiveForceEstimator::update(const Vec3& x, const Vec3& x_dot, const Vec3& x_d, const Vec3& x_dot_d,
                                    const Vec3& x_ddot_d, double dt, const Vec3& force_limit) {
  const AdaptiveSettings& p = settings_;
  const Vec3 limit = force_limit.cwiseMax(0.0).cwiseMin(p.force_max);
  const Vec3 active = p.active_axes;
  AdaptiveState& st = state_;
  st.e = active.cwiseProduct(x - x_d);
  st.e_dot = active.cwiseProduct(x_dot - x_dot_d);
  st.s = st.e_dot + p.lambda * st.e;
  st.s_delta = outsideBoundaryLayer(st.s, p.boundary_layer);
  st.Y_m = active.cwiseProduct(x_ddot_d - p.lambda * st.e_dot);
  // The law uses the current estimates; they are then advanced by one explicit-Euler step.
  st.F_b_unclamped = st.Y_m * st.m_hat + p.Y_f * active.cwiseProduct(st.theta_hat) - p.K_D * st.s;
  st.F_b = st.F_b_unclamped.cwiseMax(-limit).cwiseMin(limit);

  double dm = -dt * p.Gamma_m * st.Y_m[kPushAxis] * st.s_delta[kPushAxis];
  if (windsUp(st.F_b_unclamped[kPushAxis], st.Y_m[kPushAxis] * dm, limit[kPushAxis])) dm = 0.0;
  Vec3 dtheta = -dt * p.Gamma_f * p.Y_f * active.cwiseProduct(st.s_delta);
  for (int i = 0; i < 3; ++i) {
    if (windsUp(st.F_b_unclamped[i], p.Y_f * dtheta[i], limit[i])) dtheta[i] = 0.0;
  }

  // Projection onto a convex set containing the true parameters (a physical mass is non-negative and
  // below the bound, the constant force below its bound) never increases the distance to the true
  // value, so it keeps V non-increasing while bounding the estimates.
  st.m_hat = std::clamp(st.m_hat + dm, 0.0, p.mass_hat_max);
  // theta_hat beyond what the bound lets F_b apply would only wind up (and push at once when the bound rises).
  const Vec3 theta_max = (limit / p.Y_f).cwiseMin(p.theta_hat_max);
  st.theta_hat = (st.theta_hat + dtheta).cwiseMax(-theta_max).cwiseMin(theta_max);
  return st.F_b;
}

double AdaptiveForceEstimator::lyapunov(double m_true, const Vec3& theta_true) const {
  const Vec3 active = settings_.active_axes;
  double v = m_true * state_.s_delta.cwiseProduct(active).squaredNorm();
  if (settings_.Gamma_m > 0.0) {
    const double m_tilde = state_.m_hat - m_true;
    v += m_tilde * m_tilde / settings_.Gamma_m;
  }
  if (settings_.Gamma_f > 0.0) {
    v += active.cwiseProduct(state_.theta_hat - theta_true).squaredNorm() / settings_.Gamma_f;
  }
  return 0.5 * v;
}

}  // namespace adaptive_locomanip
