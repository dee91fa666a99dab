#include "adaptive_locomanip/control/FootSwingTrajectory.h"

#include <algorithm>

namespace adaptive_locomanip {

namespace {
// Cubic blend 3u^2 - 2u^3 and its derivative.
double blend(double u) { return u * u * (3.0 - 2.0 * u); }
double blendRate(double u) { return 6.0 * u * (1.0 - u); }
}  // namespace

SwingPoint footSwingPoint(const Vec3& start, const Vec3& end, double height, double phase, double duration) {
  const double u = std::clamp(phase, 0.0, 1.0);
  SwingPoint p;
  p.pos.head<2>() = start.head<2>() + (end.head<2>() - start.head<2>()) * blend(u);
  p.vel.head<2>() = (end.head<2>() - start.head<2>()) * blendRate(u) / duration;
  const double apex = std::max(start.z(), end.z()) + height;
  if (u < 0.5) {
    const double w = 2.0 * u;
    p.pos.z() = start.z() + (apex - start.z()) * blend(w);
    p.vel.z() = (apex - start.z()) * blendRate(w) * 2.0 / duration;
  } else {
    const double w = 2.0 * u - 1.0;
    p.pos.z() = apex + (end.z() - apex) * blend(w);
    p.vel.z() = (end.z() - apex) * blendRate(w) * 2.0 / duration;
  }
  return p;
}

}  // namespace adaptive_locomanip
