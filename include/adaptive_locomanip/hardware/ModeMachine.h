#pragma once
// The bridge's modes, stepped through by the user (unitree_guide's FSM: passive -> fixedStand ->
// trotting): Passive -> StandUp -> Walk, and Damping from anywhere. Damping latches (a fault or the
// e-stop): only a request for Passive leaves it.
#include <string>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/hardware/HardwareSettings.h"

namespace adaptive_locomanip {

enum class BridgeMode {
  Passive,  // joint damping (Kp 0, Kd passive.kd, tau 0), as unitree_guide's State_Passive on the robot
  StandUp,  // joint PD along a linear interpolation from the pose measured at the request to the stand pose
  Walk,     // the controller's commands pass (through the limits and watchdogs)
  Damping,  // joint damping (damping.kd), latched
};

const char* modeName(BridgeMode mode);
// "passive" | "stand_up" | "walk" | "damping"; false for anything else.
bool parseMode(const std::string& name, BridgeMode* mode);

struct Transition {
  bool accepted = false;
  std::string reason;  // why it was refused (empty when accepted)
};

// What the caller knows about the robot and the controller when a mode is requested.
struct RequestContext {
  bool have_state = false;
  bool state_fresh = false;
  bool command_fresh = false;
  const LowState* state = nullptr;  // the latest robot state (for StandUp's start pose)
};

class ModeMachine {
 public:
  explicit ModeMachine(const StandUpSettings& stand_up);

  BridgeMode mode() const { return mode_; }
  bool estopLatched() const { return estop_latched_; }

  // A user request. Allowed: Passive -> StandUp; StandUp -> Walk once the stand-up has completed and a
  // fresh controller command is there; Walk -> StandUp; StandUp -> Passive; Damping -> Passive (reset,
  // clears the e-stop latch); anything -> Damping. Requesting the current mode is accepted and changes
  // nothing. Everything else is refused with the reason.
  Transition request(BridgeMode target, double now, const RequestContext& context);
  // Walk without the stand-up, for a simulated robot that is reset standing (unitree_bridge_node
  // link:=sim; the SDK link never calls it): as if passive -> stand_up -> walk had been stepped.
  void startWalking();
  // A safety action: Damping at once.
  void fault();
  // The e-stop: Damping at once, latched until a request for Passive.
  void estop();

  bool standUpComplete(double now) const;
  // StandUp's position targets at `now`: q0 + a (pose - q0), a = (now - t0) / duration clamped to [0, 1].
  Vec12 standUpTarget(double now) const;

 private:
  StandUpSettings stand_up_;
  BridgeMode mode_ = BridgeMode::Passive;
  bool estop_latched_ = false;
  double stand_up_start_time_ = 0.0;
  Vec12 stand_up_start_pose_ = Vec12::Zero();
};

}  // namespace adaptive_locomanip
