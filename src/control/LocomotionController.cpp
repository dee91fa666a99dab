#include "adaptive_locomanip/control/LocomotionController.h"

namespace adaptive_locomanip {

LocomotionController::LocomotionController(const RobotParams& params, const ControllerSettings& settings)
    : settings_(settings),
      gait_(settings),
      estimation_(params, settings),
      traction_(params, settings),
      adaptive_(settings),
      mpc_(params, settings),
      legs_(params, settings) {}

void LocomotionController::reset(const LowState& state) {
  const EstimationOutput& estimation = estimation_.reset(state);
  gait_.reset(estimation.body);
  traction_.reset();
  adaptive_.reset();
  mpc_.reset();
}

void LocomotionController::setCommand(const VelocityCommand& cmd) { gait_.setCommand(cmd); }

LowCmd LocomotionController::update(const LowState& state, const BodyState* external_state) {
  const GaitOutput& gait = gait_.update();
  const DesiredSample desired = gait_.desired().sample();
  // The traction estimate of the previous tick says which stance feet slide (their odometry is not used).
  // The MPC stage's output before this tick's solve: the forces the legs applied at the previous tick (the
  // weight estimate's input, and the traction stage's).
  const EstimationOutput& estimation = estimation_.update(
      state, gait, external_state, traction_.enabled() ? &traction_.footTrust() : nullptr, &mpc_.output());
  const TractionEstimate* traction = traction_.enabled() ? &traction_.update(estimation_, mpc_.output()) : nullptr;
  // The legs stood at the previous tick (the MPC stage's safe stand): the adaptive law holds, as the
  // graph's adaptive node does on BodyEstimate.legs_stood (the estimator's copy of that tick's forces).
  const AdaptiveOutput& adaptive =
      adaptive_.update(estimation.body, desired, estimation.fallen, traction, mpc_.output().safe_stand);
  const MpcStageOutput& mpc = mpc_.update(estimation, estimation_.terrain(), desired, gait, adaptive.F_b_world, traction);
  if (mpc.safe_stand) return legs_.safeStand(estimation);
  return legs_.update(state, estimation, estimation_.terrain(), gait, desired, mpc.force_world);
}

}  // namespace adaptive_locomanip
