#pragma once
// Stage 2 of the control tick: contact trust from the foot forces, the floating-base state estimator,
// the terrain plane from the firm stance feet, lift-off points and the (latched) fall check.
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/StageTypes.h"
#include "adaptive_locomanip/estimation/StateEstimator.h"
#include "adaptive_locomanip/estimation/TerrainEstimator.h"
#include "adaptive_locomanip/model/RobotParams.h"

namespace adaptive_locomanip {

class EstimationStage {
 public:
  EstimationStage(const RobotParams& params, const ControllerSettings& settings);

  // First reading of the robot standing on the ground: all feet in stance.
  const EstimationOutput& reset(const LowState& state);
  // `external`, when given, replaces the estimator's output (see LocomotionController::update).
  const EstimationOutput& update(const LowState& state, const GaitOutput& gait,
                                 const BodyState* external = nullptr);

  const EstimationOutput& output() const { return out_; }
  const TerrainEstimator& terrain() const { return terrain_; }
  const StateEstimator& estimator() const { return estimator_; }

  // The estimate reset() gives for `state` (what the other stages start from).
  static BodyState initialBodyState(const RobotParams& params, const ControllerSettings& settings,
                                    const LowState& state);

 private:
  double contactTrust(int leg, const LowState& state, const GaitOutput& gait) const;
  bool tilted() const;

  RobotParams params_;
  ControllerSettings settings_;
  StateEstimator estimator_;
  TerrainEstimator terrain_;
  PerLeg<bool> contact_{};
  bool accel_calibrated_ = false;
  EstimationOutput out_;
};

}  // namespace adaptive_locomanip
