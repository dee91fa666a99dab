#include "adaptive_locomanip/hardware/ModeMachine.h"

#include <algorithm>

namespace adaptive_locomanip {

namespace {
Transition accept() { return {true, ""}; }
Transition refuse(const std::string& reason) { return {false, reason}; }
}  // namespace

const char* modeName(BridgeMode mode) {
  switch (mode) {
    case BridgeMode::Passive: return "passive";
    case BridgeMode::StandUp: return "stand_up";
    case BridgeMode::Walk: return "walk";
    case BridgeMode::Damping: return "damping";
  }
  return "?";
}

bool parseMode(const std::string& name, BridgeMode* mode) {
  for (BridgeMode m : {BridgeMode::Passive, BridgeMode::StandUp, BridgeMode::Walk, BridgeMode::Damping}) {
    if (name == modeName(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

ModeMachine::ModeMachine(const StandUpSettings& stand_up) : stand_up_(stand_up) {}

Transition ModeMachine::request(BridgeMode target, double now, const RequestContext& context) {
  if (target == BridgeMode::Damping) {
    mode_ = BridgeMode::Damping;
    return accept();
  }
  if (target == mode_) return accept();
  const std::string from = modeName(mode_);
  const std::string to = modeName(target);
  if (mode_ == BridgeMode::Damping && target != BridgeMode::Passive) {
    return refuse("damping is latched: request passive first");
  }
  switch (target) {
    case BridgeMode::Passive:
      if (mode_ == BridgeMode::Walk) return refuse("walk -> passive would drop a walking robot: stand_up first");
      estop_latched_ = false;
      mode_ = BridgeMode::Passive;
      return accept();
    case BridgeMode::StandUp:
      if (!context.have_state || context.state == nullptr) return refuse("no robot state received yet");
      if (!context.state_fresh) return refuse("the robot state is stale");
      stand_up_start_time_ = now;
      stand_up_start_pose_ = context.state->q;
      mode_ = BridgeMode::StandUp;
      return accept();
    case BridgeMode::Walk:
      if (mode_ != BridgeMode::StandUp) return refuse(from + " -> walk: only from a completed stand_up");
      if (!standUpComplete(now)) return refuse("the stand_up has not completed yet");
      if (!context.state_fresh) return refuse("the robot state is stale");
      if (!context.command_fresh) return refuse("no fresh controller command");
      mode_ = BridgeMode::Walk;
      return accept();
    case BridgeMode::Damping:
      break;
  }
  return refuse(from + " -> " + to + " is not a transition");
}

void ModeMachine::startWalking() {
  if (mode_ == BridgeMode::Passive && !estop_latched_) mode_ = BridgeMode::Walk;
}

void ModeMachine::fault() { mode_ = BridgeMode::Damping; }

void ModeMachine::estop() {
  mode_ = BridgeMode::Damping;
  estop_latched_ = true;
}

bool ModeMachine::standUpComplete(double now) const {
  return mode_ == BridgeMode::StandUp && now - stand_up_start_time_ >= stand_up_.duration;
}

Vec12 ModeMachine::standUpTarget(double now) const {
  const double a = std::clamp((now - stand_up_start_time_) / stand_up_.duration, 0.0, 1.0);
  return stand_up_start_pose_ + a * (stand_up_.pose - stand_up_start_pose_);
}

}  // namespace adaptive_locomanip
