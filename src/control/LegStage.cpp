#include "adaptive_locomanip/control/LegStage.h"

#include "adaptive_locomanip/control/FootSwingTrajectory.h"
#include "adaptive_locomanip/control/FootholdPlanner.h"

namespace adaptive_locomanip {

LegStage::LegStage(const RobotParams& params, const ControllerSettings& settings)
    : params_(params), swing_(settings.swing), legs_(params, settings) {}

LowCmd LegStage::safeStand(const EstimationOutput& estimation) const {
  LowCmd cmd;
  if (estimation.fallen) {
    legs_.damping(&cmd);
  } else {
    legs_.stand(&cmd);
  }
  return cmd;
}

LowCmd LegStage::update(const LowState& state, const EstimationOutput& estimation, const TerrainEstimator& terrain,
                        const GaitOutput& gait, const DesiredSample& desired,
                        const PerLeg<Vec3>& force_world) const {
  LowCmd cmd;
  if (estimation.fallen) {
    legs_.damping(&cmd);
    return cmd;
  }
  const BodyState& body = estimation.body;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (gait.contact[leg]) {
      legs_.stance(leg, state.q, state.dq, body, force_world[leg], &cmd);
    } else {
      const Vec3 target = plannedFoothold(leg, params_, swing_, body, gait, desired, terrain);
      const SwingPoint sp = footSwingPoint(estimation.liftoff[leg], target, swing_.height, gait.swing_phase[leg],
                                           gait.swing_duration);
      legs_.swing(leg, state.q, body, sp.pos, sp.vel, &cmd);
    }
  }
  return cmd;
}

}  // namespace adaptive_locomanip
