#pragma once
// Per-leg kinematics of the A1 in the trunk frame: forward kinematics, the 3x3 foot Jacobian and
// analytic inverse kinematics. The foot point is the centre of the foot sphere.
#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/model/RobotParams.h"

namespace adaptive_locomanip {

class LegKinematics {
 public:
  explicit LegKinematics(const RobotParams& params);

  // Foot position relative to the trunk origin, trunk frame. q = (hip, thigh, calf).
  Vec3 footPosition(int leg, const Vec3& q) const;
  // d footPosition / d q.
  Mat3 footJacobian(int leg, const Vec3& q) const;
  // Joint angles placing the foot at p (trunk frame), knee bent backwards as on the A1.
  // Returns false (and the closest reachable solution) when p is out of reach.
  bool inverseKinematics(int leg, const Vec3& p, Vec3* q) const;

  static Vec3 legJoints(const Vec12& q, int leg) { return q.segment<3>(3 * leg); }

  // Every foot's position and velocity relative to the trunk, trunk frame, from all 12 joints.
  void footStates(const Vec12& q, const Vec12& dq, PerLeg<Vec3>* pos_body, PerLeg<Vec3>* vel_body) const;

 private:
  RobotParams params_;
};

}  // namespace adaptive_locomanip
