#include "adaptive_locomanip/control/FootholdPlanner.h"

#include "adaptive_locomanip/common/Rotation.h"

namespace adaptive_locomanip {

Vec3 plannedFoothold(int leg, const RobotParams& params, const SwingSettings& swing, const BodyState& body,
                     const GaitOutput& gait, const DesiredSample& desired, const TerrainEstimator& terrain) {
  const double t_stance = gait.stance_duration;
  const double t_remaining = (1.0 - gait.swing_phase[leg]) * gait.swing_duration;
  const Vec3 v = body.vel;
  const Vec3 v_des = desired.velocity;
  const Vec3 hip_body = params.hipPosition(leg) + Vec3(0.0, legSideY(leg) * params.thigh_offset_y, 0.0);
  const double yaw_td = body.rpy.z() + desired.yaw_rate * (t_remaining + 0.5 * t_stance);
  const Vec3 hip_td = body.pos + v_des * t_remaining + rotationZ(yaw_td) * hip_body;
  Vec3 offset = swing.raibert_gain * t_stance * v + swing.velocity_feedback * (v - v_des);
  offset.z() = 0.0;
  const double n = offset.head<2>().norm();
  if (n > swing.max_step) offset *= swing.max_step / n;
  Vec3 p = hip_td + offset;
  p.z() = terrain.heightAt(p.x(), p.y()) + params.foot_radius;
  return p;
}

}  // namespace adaptive_locomanip
