#pragma once
// What the simulated robot does once its controller is lost (lockstep graph: sim_node got no LowCmd
// within command_timeout): every step, the joint-PD stand of LegController::stand (the real-time leg
// loop's answer to a stale plan: safety.stand_kp / stand_kd to a1.yaml's stand_pose, no model needed),
// or joint damping once it has fallen; and a record of how it went, for metrics.json: the sim time from
// the controller's last command to the first safe one, the lowest trunk height above the ground, the
// largest tilt and the largest torque the safe command asks of a motor at the measured state (before
// the motor's own saturation, so that a command beyond the motors shows). observe() keeps the record of a
// safe command given by someone else (the real-time bridge's damping, UnitreeBridgeNodelet).
#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/LegController.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/scenario/MetricsRecorder.h"
#include "adaptive_locomanip/scenario/ScenarioTypes.h"

namespace adaptive_locomanip {

struct FaultSummary {
  double t_last_command = 0.0;  // s, sim time of the last step driven by the controller's command
  double t_safe = -1.0;         // s, sim time of the first step driven by the safe command (-1: none yet)
  double held_s = 0.0;          // s of sim time held so far
  double trunk_height_min = 0.0;  // m above the ground under the trunk
  double tilt_max = 0.0;          // rad, angle between the trunk's z axis and the world's
  double tau_command_max = 0.0;   // N m, largest |predicted torque| of the safe command
  bool fell = false;              // MetricsRecorder::isFallen at some step of the hold
  int damped_steps = 0;           // steps given damping (fallen) instead of the stand
};

class FaultHold {
 public:
  FaultHold(const RobotParams& params, const ControllerSettings& settings, const TerrainSpec& terrain,
            double t_last_command);
  // The safe command for the step starting at sim time t, at the measured state and the sim's truth.
  LowCmd command(double t, const LowState& state, const GroundTruth& truth);
  // Only the record, of a safe command someone else gave for the step starting at t (the real-time
  // bridge's damping after its watchdog fired): command() records through it.
  void observe(double t, const LowCmd& cmd, const LowState& state, const GroundTruth& truth);
  const FaultSummary& summary() const { return summary_; }

 private:
  LegController legs_;
  TerrainSpec terrain_;
  MetricsRecorder fall_check_;
  double dt_;
  FaultSummary summary_;
};

}  // namespace adaptive_locomanip
