#include "adaptive_locomanip/estimation/FootSlideDetector.h"

#include <algorithm>
#include <cmath>

namespace adaptive_locomanip {

namespace {
// A commanded tangential force below this gives no direction to slide against.
constexpr double kMinTangentialForce = 1.0;  // N
}  // namespace

FootSlideDetector::FootSlideDetector(const FootSlideSettings& settings) : settings_(settings) {}

void FootSlideDetector::reset() {
  excess_.fill(0.0);
  trust_.fill(1.0);
}

const PerLeg<double>& FootSlideDetector::update(const PerLeg<Vec3>& leg_velocity, const PerLeg<bool>& stance,
                                                const PerLeg<double>& trust, const PerLeg<Vec3>& force_world,
                                                const Vec3& normal, double dt) {
  const double tau = settings_.time_constant;
  const Vec3 n = normal.norm() > 0.0 ? Vec3(normal.normalized()) : Vec3::UnitZ();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!(tau > 0.0) || !stance[leg]) {
      excess_[leg] = 0.0;
      trust_[leg] = 1.0;
      continue;
    }
    if (!(trust[leg] > 0.0)) continue;
    const Vec3& f = force_world[leg];
    const Vec3 tangential = f - f.dot(n) * n;
    double excess = 0.0;
    if (tangential.norm() >= kMinTangentialForce) {
      const Vec3 t = tangential.normalized();
      for (int other = 0; other < kNumLegs; ++other) {
        if (other == leg || !stance[other] || !(trust[other] > 0.0)) continue;
        excess = std::max(excess, (leg_velocity[leg] - leg_velocity[other]).dot(t));
      }
    }
    excess_[leg] += std::min(1.0, dt / tau) * (excess - excess_[leg]);
    trust_[leg] = std::clamp(2.0 - excess_[leg] / settings_.slide_speed, 0.0, 1.0);
  }
  return trust_;
}

}  // namespace adaptive_locomanip
