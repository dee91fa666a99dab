#pragma once
// Turns per-leg targets into motor commands (LowCmd semantics): stance legs get the MPC's ground
// reaction force as feed-forward torque tau = J' (-R' f); swing legs track a foot path by joint PD
// (inverse kinematics for q_des, J^-1 for dq_des).
#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/model/LegKinematics.h"
#include "adaptive_locomanip/model/RobotParams.h"

namespace adaptive_locomanip {

class LegController {
 public:
  LegController(const RobotParams& params, const ControllerSettings& settings);

  // force_world: ground reaction force on the robot at this foot. The feed-forward also cancels a
  // configured fraction of the joints' viscous damping (a1.yaml), which otherwise resists walking.
  void stance(int leg, const Vec12& q, const Vec12& dq, const BodyState& body, const Vec3& force_world,
              LowCmd* cmd) const;
  // Foot target position / velocity in the world frame.
  void swing(int leg, const Vec12& q, const BodyState& body, const Vec3& pos_world, const Vec3& vel_world,
             LowCmd* cmd) const;
  // Safe mode: pure joint damping, no stiffness, no feed-forward.
  void damping(LowCmd* cmd) const;
  // Stand without a plan: every joint PD to the nominal stand pose (safety.stand_kp, stand_kd), no feed-forward.
  void stand(LowCmd* cmd) const;

 private:
  RobotParams params_;
  LegKinematics kinematics_;
  Vec3 swing_kp_, swing_kd_, stance_kd_;
  double damping_kd_;
  double stand_kp_, stand_kd_;
};

}  // namespace adaptive_locomanip
