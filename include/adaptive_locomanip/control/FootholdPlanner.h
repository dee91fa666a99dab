#pragma once
// Where a swing foot will land: below its hip at touchdown (desired velocity and yaw rate carried over
// the remaining swing and half the stance) plus the Raibert offset with velocity feedback, clamped, on the
// terrain estimate. Used by the MPC stage (lever arms of swing legs) and the leg stage (swing target).
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/StageTypes.h"
#include "adaptive_locomanip/estimation/TerrainEstimator.h"
#include "adaptive_locomanip/model/RobotParams.h"

namespace adaptive_locomanip {

Vec3 plannedFoothold(int leg, const RobotParams& params, const SwingSettings& swing, const BodyState& body,
                     const GaitOutput& gait, const DesiredSample& desired, const TerrainEstimator& terrain);

}  // namespace adaptive_locomanip
