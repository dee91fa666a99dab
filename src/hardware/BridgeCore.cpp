#include "adaptive_locomanip/hardware/BridgeCore.h"

#include <sstream>

namespace adaptive_locomanip {

namespace {
// The first measured joint more than joint_overrun beyond its range, or "".
std::string jointOverrun(const LimitSettings& limits, const LowState& state) {
  for (int i = 0; i < kNumJoints; ++i) {
    const double over = limits.joint_overrun;
    if (state.q[i] < limits.joint_min[i] - over || state.q[i] > limits.joint_max[i] + over) {
      std::ostringstream os;
      os << "joint " << i << " reads " << state.q[i] << " rad, more than joint_overrun " << over
         << " beyond its range [" << limits.joint_min[i] << ", " << limits.joint_max[i] << "]";
      return os.str();
    }
  }
  return "";
}
}  // namespace

BridgeCore::BridgeCore(const HardwareSettings& settings)
    : settings_(settings),
      machine_(settings.stand_up),
      watchdogs_(settings.watchdog),
      limiter_(settings.limits),
      power_(settings.limits) {}

LowCmd BridgeCore::damping(double kd) const {
  LowCmd cmd;
  for (MotorCmd& m : cmd.motor) m.kd = kd;  // q = dq = kp = tau = 0
  return cmd;
}

LowCmd BridgeCore::standUp(double now) const {
  const Vec12 target = machine_.standUpTarget(now);
  LowCmd cmd;
  for (int i = 0; i < kNumJoints; ++i) {
    MotorCmd& m = cmd.motor[i];
    m.q = target[i];
    m.kp = settings_.stand_up.kp[i % kJointsPerLeg];
    m.kd = settings_.stand_up.kd[i % kJointsPerLeg];
  }
  return cmd;
}

void BridgeCore::note(double now, const std::string& reason) {
  status_.last_reason = reason;
  status_.last_reason_time = now;
}

void BridgeCore::fault(double now, const std::string& reason) {
  machine_.fault();
  power_.reset();
  note(now, reason);
}

LowCmd BridgeCore::tick(double now, const LowState& state, const LowCmd* latest_cmd, double cmd_stamp) {
  watchdogs_.observeState(now, state);
  last_state_ = state;
  have_cmd_ = latest_cmd != nullptr;
  last_cmd_stamp_ = cmd_stamp;
  status_.limits = LimitReport{};
  status_.mode = machine_.mode();
  status_.estop_latched = machine_.estopLatched();

  const BridgeMode mode = machine_.mode();
  if (mode == BridgeMode::StandUp || mode == BridgeMode::Walk) {
    const bool walk = mode == BridgeMode::Walk;
    std::string reason = nonFiniteField(state);
    if (reason.empty()) reason = watchdogs_.check(now, state, latest_cmd, cmd_stamp, walk);
    if (reason.empty() && walk) reason = nonFiniteField(*latest_cmd);
    if (reason.empty() && walk) reason = jointOverrun(settings_.limits, state);
    if (reason.empty()) {
      LimitReport report;
      const LowCmd out = limiter_.apply(walk ? *latest_cmd : standUp(now), state, &report);
      status_.limits = report;
      status_.position_clamps += report.position_clamps;
      status_.torque_clamps += report.torque_clamps;
      if (!power_.update(now, report.power)) return out;
      std::ostringstream os;
      os << "power " << report.power << " W above power_limit " << settings_.limits.power_limit << " W for "
         << settings_.limits.power_trip_time * 1e3 << " ms";
      reason = os.str();
    }
    fault(now, std::string(modeName(mode)) + ": " + reason);
  }
  status_.mode = machine_.mode();
  status_.estop_latched = machine_.estopLatched();
  return damping(machine_.mode() == BridgeMode::Passive ? settings_.passive_kd : settings_.damping_kd);
}

Transition BridgeCore::request(BridgeMode target, double now) {
  RequestContext context;
  context.have_state = watchdogs_.haveState();
  context.state_fresh = watchdogs_.stateFresh(now) && nonFiniteField(last_state_).empty();
  context.command_fresh = have_cmd_ && watchdogs_.commandAgeOk(now, last_cmd_stamp_);
  context.state = &last_state_;
  const Transition t = machine_.request(target, now, context);
  if (!t.accepted) note(now, std::string("request ") + modeName(target) + " refused: " + t.reason);
  if (t.accepted && target == BridgeMode::StandUp) power_.reset();
  status_.mode = machine_.mode();
  status_.estop_latched = machine_.estopLatched();
  return t;
}

LowCmd BridgeCore::estop(double now) {
  machine_.estop();
  power_.reset();
  note(now, "e-stop");
  status_.mode = machine_.mode();
  status_.estop_latched = true;
  return damping(settings_.damping_kd);
}

}  // namespace adaptive_locomanip
