#pragma once
#include <cmath>

#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

// ZYX Euler angles [roll, pitch, yaw] of a body->world rotation.
inline Vec3 rpyFromRotation(const Mat3& R) {
  return Vec3(std::atan2(R(2, 1), R(2, 2)), std::asin(std::max(-1.0, std::min(1.0, -R(2, 0)))),
              std::atan2(R(1, 0), R(0, 0)));
}
inline Mat3 rotationZ(double yaw) { return Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix(); }
inline Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}
// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace adaptive_locomanip
