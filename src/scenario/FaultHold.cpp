#include "adaptive_locomanip/scenario/FaultHold.h"

#include <algorithm>
#include <cmath>

#include "adaptive_locomanip/hardware/CommandLimits.h"

namespace adaptive_locomanip {

FaultHold::FaultHold(const RobotParams& params, const ControllerSettings& settings, const TerrainSpec& terrain,
                     double t_last_command)
    : legs_(params, settings), terrain_(terrain), fall_check_(terrain, 0.0, 0.0, settings.dt), dt_(settings.dt) {
  summary_.t_last_command = t_last_command;
}

LowCmd FaultHold::command(double t, const LowState& state, const GroundTruth& truth) {
  LowCmd cmd;
  if (summary_.fell || fall_check_.isFallen(truth)) {
    legs_.damping(&cmd);
    ++summary_.damped_steps;
  } else {
    legs_.stand(&cmd);
  }
  observe(t, cmd, state, truth);
  return cmd;
}

void FaultHold::observe(double t, const LowCmd& cmd, const LowState& state, const GroundTruth& truth) {
  const double height = truth.pos.z() - terrain_.heightAt(truth.pos.x(), truth.pos.y());
  const double tilt = std::acos(std::clamp(truth.quat.toRotationMatrix()(2, 2), -1.0, 1.0));
  if (summary_.t_safe < 0.0) {
    summary_.t_safe = t;
    summary_.trunk_height_min = height;
  }
  summary_.trunk_height_min = std::min(summary_.trunk_height_min, height);
  summary_.tilt_max = std::max(summary_.tilt_max, tilt);
  summary_.held_s = t + dt_ - summary_.t_safe;
  if (fall_check_.isFallen(truth)) summary_.fell = true;
  for (int i = 0; i < kNumJoints; ++i) {
    summary_.tau_command_max =
        std::max(summary_.tau_command_max, std::abs(predictedTorque(cmd.motor[i], state.q[i], state.dq[i])));
  }
}

}  // namespace adaptive_locomanip
