#include "adaptive_locomanip/control/LegController.h"

#include <algorithm>

namespace adaptive_locomanip {

LegController::LegController(const RobotParams& params, const ControllerSettings& settings)
    : params_(params),
      kinematics_(params),
      swing_kp_(settings.swing.kp),
      swing_kd_(settings.swing.kd),
      stance_kd_(settings.stance_kd),
      damping_kd_(settings.safety.damping_kd),
      stand_kp_(settings.safety.stand_kp),
      stand_kd_(settings.safety.stand_kd) {}

void LegController::stance(int leg, const Vec12& q, const Vec12& dq, const BodyState& body,
                           const Vec3& force_world, LowCmd* cmd) const {
  const Vec3 qi = LegKinematics::legJoints(q, leg);
  const Mat3 J = kinematics_.footJacobian(leg, qi);
  // Only the contact force: the joints' own friction and damping are unknown on a real robot (and vary
  // with temperature and wear), so nothing here cancels them; the MPC's feedback absorbs them as a load.
  const Vec3 tau = J.transpose() * (-body.R.transpose() * force_world);
  // A foot fixed in the world moves in the body frame at -(v_body + w x r): damp deviations from that.
  const Vec3 r = body.foot_pos_body[leg];
  const Vec3 v_foot_des = -(body.R.transpose() * body.vel + body.omega_body.cross(r));
  const Vec3 dq_des = J.fullPivLu().solve(v_foot_des);
  for (int j = 0; j < kJointsPerLeg; ++j) {
    MotorCmd& m = cmd->motor[3 * leg + j];
    m.q = qi[j];
    m.kp = 0.0;
    m.dq = dq_des.allFinite() ? dq_des[j] : 0.0;
    m.kd = dq_des.allFinite() ? stance_kd_[j] : 0.0;
    m.tau = std::clamp(tau[j], -params_.torque_limit, params_.torque_limit);
  }
}

void LegController::swing(int leg, const Vec12& q, const BodyState& body, const Vec3& pos_world,
                          const Vec3& vel_world, LowCmd* cmd) const {
  const Vec3 p_body = body.R.transpose() * (pos_world - body.pos);
  const Vec3 v_body = body.R.transpose() * (vel_world - body.vel) - body.omega_body.cross(p_body);
  Vec3 q_des;
  kinematics_.inverseKinematics(leg, p_body, &q_des);  // closest reachable pose if out of reach
  for (int j = 0; j < kJointsPerLeg; ++j) {
    q_des[j] = std::clamp(q_des[j], params_.joint_min[j], params_.joint_max[j]);
  }
  const Mat3 J = kinematics_.footJacobian(leg, q_des);
  Vec3 dq_des = J.fullPivLu().solve(v_body);
  if (!dq_des.allFinite()) dq_des.setZero();
  for (int j = 0; j < kJointsPerLeg; ++j) {
    MotorCmd& m = cmd->motor[3 * leg + j];
    m.q = q_des[j];
    m.dq = std::clamp(dq_des[j], -params_.velocity_limit, params_.velocity_limit);
    m.kp = swing_kp_[j];
    m.kd = swing_kd_[j];
    m.tau = 0.0;
  }
}

void LegController::damping(LowCmd* cmd) const {
  for (int i = 0; i < kNumJoints; ++i) {
    cmd->motor[i] = MotorCmd{0.0, 0.0, 0.0, damping_kd_, 0.0};
  }
}

void LegController::stand(LowCmd* cmd) const {
  for (int i = 0; i < kNumJoints; ++i) {
    cmd->motor[i] = MotorCmd{params_.stand_pose[i % kJointsPerLeg], 0.0, stand_kp_, stand_kd_, 0.0};
  }
}

}  // namespace adaptive_locomanip
