#pragma once
// The safety layer between the controller and the robot, ROS-free: the mode machine, the watchdogs and
// the command limits composed into one call per control tick. Not thread-safe: tick(), request() and
// estop() must come from one thread (or be serialised by the caller). In the bridge's 1 kHz loop:
//   const LowState s = link.read();
//   link.write(core.tick(now, s, have_cmd ? &cmd : nullptr, cmd_stamp));
// and on the mode service / e-stop topic: core.request(mode, now); link.write(core.estop(now)).
#include <string>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/hardware/CommandLimits.h"
#include "adaptive_locomanip/hardware/HardwareSettings.h"
#include "adaptive_locomanip/hardware/ModeMachine.h"
#include "adaptive_locomanip/hardware/Watchdogs.h"

namespace adaptive_locomanip {

struct BridgeStatus {
  BridgeMode mode = BridgeMode::Passive;
  bool estop_latched = false;
  // The last safety action (a fault that sent the robot to Damping, the e-stop, a refused request) and
  // when (the caller's clock); empty until there is one.
  std::string last_reason;
  double last_reason_time = 0.0;
  LimitReport limits;         // of the last tick's command
  long position_clamps = 0;   // since construction
  long torque_clamps = 0;
};

class BridgeCore {
 public:
  explicit BridgeCore(const HardwareSettings& settings);

  // One control tick at time `now` (s, the caller's monotonic clock): the robot's latest state, the
  // controller's latest command (nullptr: none yet) and the time it was stamped on the same clock.
  // Returns the command to send to the robot. In Walk a fault (watchdog, non-finite command or state,
  // a measured joint more than joint_overrun beyond its range, power) switches to Damping and this tick already damps.
  LowCmd tick(double now, const LowState& state, const LowCmd* latest_cmd, double cmd_stamp);

  // A user's mode request (ModeMachine::request), judged on the state and command of the last tick.
  Transition request(BridgeMode target, double now);
  // The e-stop: Damping at once, latched until request(Passive). Returns the damping command, for the
  // caller to send now rather than at its next tick.
  LowCmd estop(double now);

  // ModeMachine::startWalking(): a simulated robot reset standing starts in Walk (link:=sim only).
  void startWalking() {
    machine_.startWalking();
    status_.mode = machine_.mode();
  }

  const BridgeStatus& status() const { return status_; }
  BridgeMode mode() const { return machine_.mode(); }

 private:
  LowCmd damping(double kd) const;
  LowCmd standUp(double now) const;
  void fault(double now, const std::string& reason);
  void note(double now, const std::string& reason);

  HardwareSettings settings_;
  ModeMachine machine_;
  Watchdogs watchdogs_;
  CommandLimiter limiter_;
  PowerGuard power_;
  BridgeStatus status_;
  LowState last_state_;
  bool have_cmd_ = false;
  double last_cmd_stamp_ = 0.0;
};

}  // namespace adaptive_locomanip
