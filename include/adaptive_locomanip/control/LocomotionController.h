#pragma once
// One control tick of the hierarchical adaptive loco-manipulation controller, ROS-free, as the in-process
// composition of its stages (the ROS nodes call one stage each, in the same order, tick for tick):
//   GaitStage (schedule, desired trajectory) -> EstimationStage (state, terrain, fall check)
//   -> TractionStage (slip, mu_hat) -> AdaptiveStage (F_b) -> MpcStage (ground reaction forces, when due)
//   -> LegStage (LowCmd). In the ROS graph state_estimator_node runs the EstimationStage's weight estimate
//   and the TractionStage (both on ground_forces of the previous tick) and BodyEstimate carries their output
//   to adaptive_force_node and mpc_node.
#include <string>
#include <vector>

#include "adaptive_locomanip/control/AdaptiveStage.h"
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/EstimationStage.h"
#include "adaptive_locomanip/control/GaitStage.h"
#include "adaptive_locomanip/control/LegStage.h"
#include "adaptive_locomanip/control/MpcStage.h"
#include "adaptive_locomanip/control/TractionStage.h"
#include "adaptive_locomanip/estimation/TerrainEstimator.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/mpc/UnifiedMpc.h"

namespace adaptive_locomanip {

enum class ControlMode { Walking, SafeDamping };

class LocomotionController {
 public:
  LocomotionController(const RobotParams& params, const ControllerSettings& settings);

  // First reading of the robot standing on the ground: sets the estimator and the desired trajectory.
  void reset(const LowState& state);
  // Validates and takes a new user command; throws ConfigError naming the bad field (NaN, out of range)
  // and keeps the previous command.
  void setCommand(const VelocityCommand& cmd);
  // One tick of settings.dt. `external_state`, when given, replaces the estimator's output (the
  // ground-truth variant of legged_control's StateEstimateBase, for isolating estimator effects in
  // experiments; never used by the scenario runner's reported runs).
  LowCmd update(const LowState& state, const BodyState* external_state = nullptr);

  double time() const { return gait_.output().t; }
  ControlMode mode() const { return estimation_.output().fallen ? ControlMode::SafeDamping : ControlMode::Walking; }
  const BodyState& estimate() const { return estimation_.output().body; }
  const DesiredTrajectory& desired() const { return gait_.desired(); }
  const AdaptiveState& adaptiveState() const { return adaptive_.output().state; }
  bool adaptiveEnabled() const { return settings_.adaptive_enabled; }
  const PerLeg<Vec3>& groundForces() const { return mpc_.output().force_world; }
  Vec3 manipulationForceWorld() const { return adaptive_.output().F_b_world; }
  const MpcStats& mpcStats() const { return mpc_.stats(); }
  const PerLeg<bool>& contact() const { return gait_.output().contact; }
  const TerrainEstimator& terrain() const { return estimation_.terrain(); }
  const TractionEstimate& traction() const { return traction_.output(); }
  // The stages behind estimate() and traction() (per-foot trust and leg odometry, for diagnostics).
  const EstimationStage& estimationStage() const { return estimation_; }
  const TractionStage& tractionStage() const { return traction_; }
  const AdaptiveStage& adaptiveStage() const { return adaptive_; }
  // The weight estimate (the estimation stage's; the MPC's gravity and F_b's traction bound use it).
  const WeightEstimator& weight() const { return estimation_.weight(); }
  const ControllerSettings& settings() const { return settings_; }
  // The QP of the last MPC solve (for recording benchmark problems).
  const UnifiedMpc& mpc() const { return mpc_.mpc(); }

 private:
  ControllerSettings settings_;
  GaitStage gait_;
  EstimationStage estimation_;
  TractionStage traction_;
  AdaptiveStage adaptive_;
  MpcStage mpc_;
  LegStage legs_;
};

}  // namespace adaptive_locomanip
