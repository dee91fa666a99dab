#include "adaptive_locomanip/control/GaitStage.h"

#include <algorithm>

#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace {
// A stance foot is "firm" (trusted by the terrain fit) away from touchdown and lift-off.
constexpr double kFirmPhaseMin = 0.1;
constexpr double kFirmPhaseMax = 0.9;
// Stance phase reported for every leg during the start-up stand.
constexpr double kStandPhase = 0.5;
}  // namespace

GaitStage::GaitStage(const ControllerSettings& settings)
    : settings_(settings), gait_(settings.gait), desired_(settings.trajectory) {
  out_.contact_table.resize(settings.mpc.horizon);
  out_.horizon_dt = settings.mpc.dt;
}

void GaitStage::reset(const BodyState& initial) {
  tick_ = 0;
  desired_.reset(initial.pos, initial.rpy.z());
  gait_.update(0.0);
  out_.tick = 0;
  out_.t = 0.0;
  out_.walking = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    out_.contact[leg] = true;
    out_.firm[leg] = true;
    out_.stance_phase[leg] = kStandPhase;
    out_.swing_phase[leg] = 0.0;
  }
  out_.stance_duration = gait_.stanceDuration();
  out_.swing_duration = gait_.swingDuration();
}

void GaitStage::validateCommand(const SafetySettings& safety, const VelocityCommand& cmd) {
  yaml::checkRange(cmd.vx, "command.vx", -safety.max_abs_vx, safety.max_abs_vx);
  yaml::checkRange(cmd.vy, "command.vy", -safety.max_abs_vy, safety.max_abs_vy);
  yaml::checkRange(cmd.yaw_rate, "command.yaw_rate", -safety.max_abs_yaw_rate, safety.max_abs_yaw_rate);
}

void GaitStage::setCommand(const VelocityCommand& cmd) {
  validateCommand(settings_.safety, cmd);
  desired_.setCommand(cmd);
}

VelocityCommand GaitStage::capCommand(const VelocityLimits& limits, const VelocityCommand& cmd) {
  VelocityCommand c;
  c.vx = std::clamp(cmd.vx, -limits.max_abs_vx, limits.max_abs_vx);
  c.vy = std::clamp(cmd.vy, -limits.max_abs_vy, limits.max_abs_vy);
  c.yaw_rate = std::clamp(cmd.yaw_rate, -limits.max_abs_yaw_rate, limits.max_abs_yaw_rate);
  return c;
}

bool GaitStage::setVelocityLimits(const VelocityLimits& limits) {
  limits.validate("safety");
  settings_.safety.setVelocityLimits(limits);
  const VelocityCommand& current = desired_.command();
  const VelocityCommand capped = capCommand(limits, current);
  const bool changed =
      capped.vx != current.vx || capped.vy != current.vy || capped.yaw_rate != current.yaw_rate;
  if (changed) desired_.setCommand(capped);
  return changed;
}

bool GaitStage::scheduledContact(int leg, double t) const {
  if (t < settings_.startup_time) return true;
  return gait_.contactAt(leg, t - settings_.startup_time);
}

const GaitOutput& GaitStage::update() {
  const double t = tick_ * settings_.dt;
  const bool walking = t >= settings_.startup_time;
  gait_.update(walking ? t - settings_.startup_time : 0.0);
  out_.tick = tick_;
  out_.t = t;
  out_.walking = walking;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool c = walking ? gait_.inContact(leg) : true;
    const double ph = walking ? gait_.stancePhase(leg) : kStandPhase;
    out_.contact[leg] = c;
    out_.firm[leg] = c && ph > kFirmPhaseMin && ph < kFirmPhaseMax;
    out_.stance_phase[leg] = ph;
    out_.swing_phase[leg] = gait_.swingPhase(leg);
  }
  out_.stance_duration = gait_.stanceDuration();
  out_.swing_duration = gait_.swingDuration();
  for (std::size_t k = 0; k < out_.contact_table.size(); ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      out_.contact_table[k][leg] = scheduledContact(leg, t + k * out_.horizon_dt);
    }
  }
  if (walking) desired_.update(settings_.dt);
  ++tick_;
  return out_;
}

}  // namespace adaptive_locomanip
