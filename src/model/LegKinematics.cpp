#include "adaptive_locomanip/model/LegKinematics.h"

#include <algorithm>
#include <cmath>

#include "adaptive_locomanip/common/Rotation.h"

namespace adaptive_locomanip {

LegKinematics::LegKinematics(const RobotParams& params) : params_(params) {}

// Chain: hip position -> Rx(q0) -> thigh offset (0, side*l1, 0) -> Ry(q1) -> (0,0,-l2) -> Ry(q2) -> (0,0,-l3).
Vec3 LegKinematics::footPosition(int leg, const Vec3& q) const {
  const double l1 = legSideY(leg) * params_.thigh_offset_y;
  const double l2 = params_.thigh_length, l3 = params_.calf_length;
  const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
  const double s1 = std::sin(q[1]), c1 = std::cos(q[1]);
  const double s12 = std::sin(q[1] + q[2]), c12 = std::cos(q[1] + q[2]);
  const double x = -l2 * s1 - l3 * s12;
  const double zp = -l2 * c1 - l3 * c12;  // in the abduction-rotated frame
  return params_.hipPosition(leg) + Vec3(x, l1 * c0 - zp * s0, l1 * s0 + zp * c0);
}

Mat3 LegKinematics::footJacobian(int leg, const Vec3& q) const {
  const double l1 = legSideY(leg) * params_.thigh_offset_y;
  const double l2 = params_.thigh_length, l3 = params_.calf_length;
  const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
  const double s1 = std::sin(q[1]), c1 = std::cos(q[1]);
  const double s12 = std::sin(q[1] + q[2]), c12 = std::cos(q[1] + q[2]);
  const double zp = -l2 * c1 - l3 * c12;
  const double dzp_dq1 = l2 * s1 + l3 * s12, dzp_dq2 = l3 * s12;
  const double dx_dq1 = -l2 * c1 - l3 * c12, dx_dq2 = -l3 * c12;
  Mat3 J;
  J(0, 0) = 0.0;
  J(0, 1) = dx_dq1;
  J(0, 2) = dx_dq2;
  J(1, 0) = -l1 * s0 - zp * c0;
  J(1, 1) = -dzp_dq1 * s0;
  J(1, 2) = -dzp_dq2 * s0;
  J(2, 0) = l1 * c0 - zp * s0;
  J(2, 1) = dzp_dq1 * c0;
  J(2, 2) = dzp_dq2 * c0;
  return J;
}

void LegKinematics::footStates(const Vec12& q, const Vec12& dq, PerLeg<Vec3>* pos_body,
                               PerLeg<Vec3>* vel_body) const {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 ql = legJoints(q, leg);
    (*pos_body)[leg] = footPosition(leg, ql);
    (*vel_body)[leg] = footJacobian(leg, ql) * legJoints(dq, leg);
  }
}

bool LegKinematics::inverseKinematics(int leg, const Vec3& p_body, Vec3* q) const {
  const double l1 = legSideY(leg) * params_.thigh_offset_y;
  const double l2 = params_.thigh_length, l3 = params_.calf_length;
  const Vec3 p = p_body - params_.hipPosition(leg);
  bool reachable = true;
  // Abduction: in the y-z plane the foot lies at distance |l1| along the rotated y axis.
  const double r_yz2 = p.y() * p.y() + p.z() * p.z();
  double zp_sq = r_yz2 - l1 * l1;
  if (zp_sq < 1e-9) {
    zp_sq = 1e-9;
    reachable = false;
  }
  const double zp = -std::sqrt(zp_sq);  // foot below the hip
  // [y; z] = Rx(q0) [l1; zp]  =>  q0 = atan2(z, y) - atan2(zp, l1)
  const double q0 = std::atan2(p.z(), p.y()) - std::atan2(zp, l1);
  // Sagittal plane: x = -l2 s1 - l3 s12, zp = -l2 c1 - l3 c12.
  const double d2 = p.x() * p.x() + zp * zp;
  double c2 = (d2 - l2 * l2 - l3 * l3) / (2.0 * l2 * l3);
  if (c2 > 1.0 || c2 < -1.0) reachable = false;
  c2 = std::clamp(c2, -1.0, 1.0);
  const double q2 = -std::acos(c2);  // knee bent backwards: calf angle negative
  // With a = l2 + l3 c2, b = l3 s2: x = -(a s1 + b c1), zp = -(a c1 - b s1).
  const double a = l2 + l3 * std::cos(q2), b = l3 * std::sin(q2);
  const double q1 = std::atan2(-p.x(), -zp) - std::atan2(b, a);
  *q = Vec3(wrapAngle(q0), q1, q2);
  return reachable;
}

}  // namespace adaptive_locomanip
