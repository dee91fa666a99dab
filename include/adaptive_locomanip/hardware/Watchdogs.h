#pragma once
// The bridge's watchdogs: a controller command too old, a robot state that stopped advancing, the trunk
// tilted too far. Each is a pure check of the tick's inputs; BridgeCore acts on the result.
#include <string>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/hardware/HardwareSettings.h"

namespace adaptive_locomanip {

// Angle between the trunk's z axis and the world vertical, rad (acos of R(2,2)).
double trunkTilt(const Quat& orientation);

class Watchdogs {
 public:
  explicit Watchdogs(const WatchdogSettings& settings);

  // Records the tick's robot state: its `time` advancing (the robot's clock) is what makes it fresh,
  // measured on the caller's clock `now`. The first state counts as fresh at `now`.
  void observeState(double now, const LowState& state);
  bool haveState() const { return have_state_; }
  // The state's time advanced within the last state_timeout (a timeout that has just elapsed still passes).
  bool stateFresh(double now) const;
  // A command exists and was stamped within the last command_timeout.
  bool commandFresh(double now, const LowCmd* cmd, double stamp) const {
    return cmd != nullptr && commandAgeOk(now, stamp);
  }
  bool commandAgeOk(double now, double stamp) const;

  // The reason of a failed check, or "" when all pass: the state stale, the trunk tilted beyond
  // max_tilt, and (check_command) the command missing or stale.
  std::string check(double now, const LowState& state, const LowCmd* cmd, double stamp, bool check_command) const;

 private:
  WatchdogSettings settings_;
  bool have_state_ = false;
  double last_state_time_ = 0.0;   // the state's own clock
  double last_advance_now_ = 0.0;  // the caller's clock when it last advanced
};

}  // namespace adaptive_locomanip
