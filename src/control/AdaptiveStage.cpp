#include "adaptive_locomanip/control/AdaptiveStage.h"

#include "adaptive_locomanip/common/Rotation.h"

namespace adaptive_locomanip {

AdaptiveStage::AdaptiveStage(const ControllerSettings& settings)
    : enabled_(settings.adaptive_enabled), dt_(settings.dt), adaptive_(settings.adaptive) {}

void AdaptiveStage::reset() {
  adaptive_.reset();
  out_.F_b_world.setZero();
  out_.state = adaptive_.state();
}

const AdaptiveOutput& AdaptiveStage::update(const BodyState& body, const DesiredSample& desired, bool fallen) {
  if (fallen) return out_;
  if (!enabled_) {
    out_.F_b_world.setZero();
    return out_;
  }
  const Mat3 Rz = rotationZ(desired.yaw);
  const Mat3 Rt = Rz.transpose();
  const Vec3 F_heading = adaptive_.update(Rt * body.pos, Rt * body.vel, Rt * desired.position,
                                          Rt * desired.velocity, Rt * desired.acceleration, dt_);
  out_.F_b_world = Rz * F_heading;
  out_.state = adaptive_.state();
  return out_;
}

}  // namespace adaptive_locomanip
