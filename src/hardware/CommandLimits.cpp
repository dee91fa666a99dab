#include "adaptive_locomanip/hardware/CommandLimits.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace adaptive_locomanip {

namespace {
constexpr double kClockTolerance = 1e-9;  // s, as in Watchdogs.cpp
}

double predictedTorque(const MotorCmd& m, double q, double dq) {
  return m.kp * (m.q - q) + m.kd * (m.dq - dq) + m.tau;
}

std::string nonFiniteField(const LowCmd& cmd) {
  for (int i = 0; i < kNumJoints; ++i) {
    const MotorCmd& m = cmd.motor[i];
    const double values[] = {m.q, m.dq, m.kp, m.kd, m.tau};
    const char* names[] = {"q", "dq", "kp", "kd", "tau"};
    for (int f = 0; f < 5; ++f) {
      if (!std::isfinite(values[f])) return "command motor[" + std::to_string(i) + "]." + names[f] + " is not finite";
    }
  }
  return "";
}

std::string nonFiniteField(const LowState& state) {
  for (int i = 0; i < kNumJoints; ++i) {
    if (!std::isfinite(state.q[i])) return "state q[" + std::to_string(i) + "] is not finite";
    if (!std::isfinite(state.dq[i])) return "state dq[" + std::to_string(i) + "] is not finite";
  }
  if (!state.imu_quat.coeffs().allFinite()) return "state imu_quat is not finite";
  return "";
}

CommandLimiter::CommandLimiter(const LimitSettings& settings) : settings_(settings) {}

LowCmd CommandLimiter::apply(const LowCmd& cmd, const LowState& state, LimitReport* report) const {
  LowCmd out = cmd;
  LimitReport r;
  const double limit = settings_.torque_limit;
  for (int i = 0; i < kNumJoints; ++i) {
    MotorCmd& m = out.motor[i];
    m.kp = std::max(0.0, m.kp);
    m.kd = std::max(0.0, m.kd);
    const double lo = settings_.joint_min[i] + settings_.joint_margin;
    const double hi = settings_.joint_max[i] - settings_.joint_margin;
    if (m.kp > 0.0 && (m.q < lo || m.q > hi)) {
      m.q = std::clamp(m.q, lo, hi);
      ++r.position_clamps;
    }
    bool clamped = false;
    if (std::abs(m.tau) > limit) {
      m.tau = std::clamp(m.tau, -limit, limit);
      clamped = true;
    }
    const double total = predictedTorque(m, state.q[i], state.dq[i]);
    if (std::abs(total) > limit) {
      const double s = limit / std::abs(total);
      m.kp *= s;
      m.kd *= s;
      m.tau *= s;
      clamped = true;
    }
    if (clamped) ++r.torque_clamps;
    r.power += std::abs(predictedTorque(m, state.q[i], state.dq[i]) * state.dq[i]);
  }
  if (report) *report = r;
  return out;
}

PowerGuard::PowerGuard(const LimitSettings& settings) : settings_(settings) {}

bool PowerGuard::update(double now, double power) {
  if (!(power > settings_.power_limit)) {
    over_ = false;
    return false;
  }
  if (!over_) {
    over_ = true;
    over_since_ = now;
  }
  return now - over_since_ >= settings_.power_trip_time - kClockTolerance;
}

}  // namespace adaptive_locomanip
