#include "adaptive_locomanip/adaptive/AdaptiveForceEstimator.h"

#include <algorithm>

#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

AdaptiveSettings AdaptiveSettings::load(const YAML::Node& node, const std::string& prefix) {
  // `enabled` is read by the caller (it selects the baseline MPC), not here.
  AdaptiveSettings s;
  s.lambda = yaml::getDouble(node, prefix, "lambda", 0.0, yaml::kInf);
  if (s.lambda <= 0.0) throw ConfigError(yaml::join(prefix, "lambda"), "must be positive");
  s.K_D = yaml::getDouble(node, prefix, "K_D", 0.0, yaml::kInf);
  s.Gamma_m = yaml::getDouble(node, prefix, "Gamma_m", 0.0, yaml::kInf);
  s.Gamma_f = yaml::getDouble(node, prefix, "Gamma_f", 0.0, yaml::kInf);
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
  return s;
}

AdaptiveForceEstimator::AdaptiveForceEstimator(const AdaptiveSettings& settings) : settings_(settings) {
  reset();
}

void AdaptiveForceEstimator::reset() { state_ = AdaptiveState(); }

Vec3 AdaptiveForceEstimator::update(const Vec3& x, const Vec3& x_dot, const Vec3& x_d, const Vec3& x_dot_d,
                                    const Vec3& x_ddot_d, double dt) {
  const Vec3 active = settings_.active_axes;
  AdaptiveState& st = state_;
  st.e = active.cwiseProduct(x - x_d);
  st.e_dot = active.cwiseProduct(x_dot - x_dot_d);
  st.s = st.e_dot + settings_.lambda * st.e;
  st.Y_m = active.cwiseProduct(x_ddot_d - settings_.lambda * st.e_dot);
  // The law uses the current estimates; they are then advanced by one explicit-Euler step.
  const Vec3 F = st.Y_m * st.m_hat + settings_.Y_f * active.cwiseProduct(st.theta_hat) - settings_.K_D * st.s;
  st.F_b = F.cwiseMax(-settings_.force_max).cwiseMin(settings_.force_max);

  // Projection onto a convex set containing the true parameters (a physical mass is non-negative and
  // below the bound, the constant force below its bound) never increases the distance to the true
  // value, so it keeps V non-increasing while bounding the estimates.
  st.m_hat = std::clamp(st.m_hat - dt * settings_.Gamma_m * st.Y_m.dot(st.s), 0.0, settings_.mass_hat_max);
  st.theta_hat = (st.theta_hat - dt * settings_.Gamma_f * settings_.Y_f * st.s)
                     .cwiseMax(-settings_.theta_hat_max)
                     .cwiseMin(settings_.theta_hat_max);
  st.theta_hat = active.cwiseProduct(st.theta_hat);
  return st.F_b;
}

double AdaptiveForceEstimator::lyapunov(double m_true, const Vec3& theta_true) const {
  const Vec3 active = settings_.active_axes;
  double v = m_true * state_.s.cwiseProduct(active).squaredNorm();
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
