#pragma once
// Stage 5 of the control tick: the low-level joint command. Stance legs get J' f of the MPC's force,
// swing legs follow the swing path from lift-off to the planned foothold; all legs damp once fallen.
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/LegController.h"
#include "adaptive_locomanip/control/StageTypes.h"
#include "adaptive_locomanip/model/RobotParams.h"

namespace adaptive_locomanip {

class LegStage {
 public:
  LegStage(const RobotParams& params, const ControllerSettings& settings);
  // `state`: only q and dq are read.
  LowCmd update(const LowState& state, const EstimationOutput& estimation, const TerrainEstimator& terrain,
                const GaitOutput& gait, const DesiredSample& desired, const PerLeg<Vec3>& force_world) const;
  // The MPC's safe stand (MpcStageOutput::safe_stand): every joint PD to the stand pose, damping once fallen.
  LowCmd safeStand(const EstimationOutput& estimation) const;

 private:
  RobotParams params_;
  SwingSettings swing_;
  LegController legs_;
};

}  // namespace adaptive_locomanip
