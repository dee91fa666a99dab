#include "adaptive_locomanip/control/Health.h"

#include <cmath>
#include <cstdio>

namespace adaptive_locomanip {

namespace {

constexpr int kVelocityRow = 3;  // rows 3..5 of the filter's state are the world velocity

std::string format(const char* fmt, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), fmt, a, b);
  return buf;
}

}  // namespace

Health estimatorHealth(const BodyState& body, bool fallen, const Eigen::Matrix<double, 18, 18>& P) {
  if (!body.pos.allFinite() || !body.vel.allFinite() || !body.rpy.allFinite() || !P.allFinite()) {
    return {HealthLevel::Error, "the estimate or its covariance is not finite"};
  }
  if (fallen) return {HealthLevel::Error, "fallen (tilt beyond safety.max_tilt): damping"};
  const double speed = body.vel.norm();
  if (speed > EstimatorHealthLimits::kMaxPlausibleSpeed) {
    return {HealthLevel::Warn, format("speed %.2f m/s beyond an A1's %.1f m/s", speed,
                                      EstimatorHealthLimits::kMaxPlausibleSpeed)};
  }
  const double vel_std = std::sqrt(P.diagonal().segment<3>(kVelocityRow).maxCoeff());
  if (vel_std > EstimatorHealthLimits::kMaxVelocityStd) {
    return {HealthLevel::Warn, format("velocity std %.3f m/s beyond %.3f m/s", vel_std,
                                      EstimatorHealthLimits::kMaxVelocityStd)};
  }
  return {};
}

Health adaptiveHealth(const AdaptiveState& st, const AdaptiveSettings& s) {
  if (!std::isfinite(st.m_hat) || !st.theta_hat.allFinite() || !st.F_b_unclamped.allFinite()) {
    return {HealthLevel::Error, "a non-finite estimate or force"};
  }
  static const char* kAxis = "xyz";
  for (int i = 0; i < 3; ++i) {
    if (std::abs(st.F_b_unclamped[i]) > s.force_max) {
      return {HealthLevel::Warn, std::string("F_b saturated on ") + kAxis[i] +
                                     format(": %.1f N, clamped to %.1f N", st.F_b_unclamped[i], s.force_max)};
    }
  }
  if (st.m_hat >= s.mass_hat_max) {
    return {HealthLevel::Warn, format("m_hat at its bound %.1f kg (%.1f)", s.mass_hat_max, st.m_hat)};
  }
  for (int i = 0; i < 3; ++i) {
    if (std::abs(st.theta_hat[i]) >= s.theta_hat_max) {
      return {HealthLevel::Warn, std::string("theta_hat ") + kAxis[i] +
                                     format(" at its bound %.2f (%.2f)", s.theta_hat_max, st.theta_hat[i])};
    }
  }
  return {};
}

Health mpcHealth(long solves, long failures) {
  if (solves <= 0) return {HealthLevel::Warn, "no solve in this window (stalled, or fallen)"};
  if (failures >= solves) {
    return {HealthLevel::Error, "every solve failed in this window (" + std::to_string(solves) + ")"};
  }
  if (failures > 0) {
    return {HealthLevel::Warn,
            std::to_string(failures) + " of " + std::to_string(solves) + " solves failed in this window"};
  }
  return {};
}

}  // namespace adaptive_locomanip
