#pragma once
// Stage 2 of the control tick: contact trust from the foot forces, the floating-base state estimator,
// the terrain plane from the firm stance feet, lift-off points, the (latched) fall check and the robot's
// weight estimate (WeightEstimator on the vertical forces the legs applied at the previous tick). The weight
// is made here once and carried in EstimationOutput (BodyEstimate.weight in the ROS graph) to the traction
// stage (F_b's bound) and the MPC stage (its gravity).
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/StageTypes.h"
#include "adaptive_locomanip/estimation/StateEstimator.h"
#include "adaptive_locomanip/estimation/TerrainEstimator.h"
#include "adaptive_locomanip/estimation/WeightEstimator.h"
#include "adaptive_locomanip/model/RobotParams.h"

namespace adaptive_locomanip {

class EstimationStage {
 public:
  EstimationStage(const RobotParams& params, const ControllerSettings& settings);

  // First reading of the robot standing on the ground: all feet in stance.
  const EstimationOutput& reset(const LowState& state);
  // `external`, when given, replaces the estimator's output (see LocomotionController::update).
  // `foot_trust`, when given (the traction estimate of the previous tick, TractionEstimate::foot_trust),
  // scales each foot's contact trust for the leg odometry: a foot seen sliding does not carry its sliding
  // velocity into the estimate.
  // `applied`, when given: the MPC stage's output the legs applied at the previous tick (in the ROS graph
  // the previous tick's ground_forces). Its vertical forces feed the weight estimate over settings.dt, except
  // at the first update after reset() (there is no previous tick: the runner's MPC stage then holds its
  // standing forces, the graph has none), while the legs stood on joint PD (safe_stand: no force applied)
  // and once fallen. nullptr (no forces known yet): the estimate holds.
  const EstimationOutput& update(const LowState& state, const GaitOutput& gait,
                                 const BodyState* external = nullptr, const PerLeg<double>* foot_trust = nullptr,
                                 const MpcStageOutput* applied = nullptr);

  const EstimationOutput& output() const { return out_; }
  const TerrainEstimator& terrain() const { return terrain_; }
  const StateEstimator& estimator() const { return estimator_; }
  // The filter behind output().weight.
  const WeightEstimator& weight() const { return weight_; }
  // The contact trust in each foot at the last update (0 in swing); the odometry used it times foot_trust.
  const PerLeg<double>& trust() const { return trust_; }
  // The scheduled contact of the last update.
  const PerLeg<bool>& scheduledContact() const { return contact_; }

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
  WeightEstimator weight_;
  bool have_tick_ = false;  // an update has run since reset(): the next one's applied forces are a last tick's
  PerLeg<bool> contact_{};
  PerLeg<double> trust_{};
  bool accel_calibrated_ = false;
  EstimationOutput out_;
};

}  // namespace adaptive_locomanip
