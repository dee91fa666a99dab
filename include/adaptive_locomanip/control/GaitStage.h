#pragma once
// Stage 1 of the control tick: the gait schedule (four-leg stance during start-up, then the configured
// gait from phase zero) and the desired trajectory integrated from the user's command.
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/StageTypes.h"
#include "adaptive_locomanip/gait/GaitScheduler.h"

namespace adaptive_locomanip {

class GaitStage {
 public:
  explicit GaitStage(const ControllerSettings& settings);

  // `initial`: the estimator's state after its reset (the desired trajectory starts there).
  void reset(const BodyState& initial);
  // Throws ConfigError naming the first NaN or out-of-range field ("command.vx", ...).
  static void validateCommand(const SafetySettings& safety, const VelocityCommand& cmd);
  // Validates (throws, keeping the previous command) and takes a new command.
  void setCommand(const VelocityCommand& cmd);
  // New cmd_vel limits from now on; throws ConfigError (VelocityLimits::validate, "safety.<limit>") and
  // keeps the previous ones when one is bad. A command beyond the new limits is capped to them (each
  // component clamped; the desired velocity then approaches it at control.max_accel). Returns true when
  // the command was capped.
  bool setVelocityLimits(const VelocityLimits& limits);
  // `cmd` with each component clamped into `limits`.
  static VelocityCommand capCommand(const VelocityLimits& limits, const VelocityCommand& cmd);
  const SafetySettings& safety() const { return settings_.safety; }
  // One tick of settings.dt.
  const GaitOutput& update();

  const GaitOutput& output() const { return out_; }
  const DesiredTrajectory& desired() const { return desired_; }

 private:
  bool scheduledContact(int leg, double t) const;

  ControllerSettings settings_;
  GaitScheduler gait_;
  DesiredTrajectory desired_;
  long tick_ = 0;
  GaitOutput out_;
};

}  // namespace adaptive_locomanip
