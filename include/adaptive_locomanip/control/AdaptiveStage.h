#pragma once
// Stage 3 of the control tick: the adaptive manipulation force F_b (paper Sec. III-A), computed in the
// desired heading frame and handed on in the world frame; zero for the baseline controller.
#include "adaptive_locomanip/adaptive/AdaptiveForceEstimator.h"
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/StageTypes.h"
#include "adaptive_locomanip/estimation/TractionEstimator.h"

namespace adaptive_locomanip {

class AdaptiveStage {
 public:
  explicit AdaptiveStage(const ControllerSettings& settings);
  void reset();
  // Holds the last output once the robot has fallen. `traction` (optional; nullptr: none) bounds the
  // horizontal components of F_b by its force_limit; while that bound holds F_b back, the desired
  // position the law tracks is kept within control.max_position_error of the robot (as the MPC's anchor):
  // a robot that cannot push harder is not also asked to catch up afterwards.
  const AdaptiveOutput& update(const BodyState& body, const DesiredSample& desired, bool fallen,
                               const TractionEstimate* traction = nullptr);

  // New gains from the next update() on, the estimates kept; throws ConfigError (AdaptiveGains::validate)
  // and keeps the previous gains when one is bad.
  void setGains(const AdaptiveGains& gains) { adaptive_.setGains(gains); }
  const AdaptiveSettings& settings() const { return adaptive_.settings(); }

  const AdaptiveOutput& output() const { return out_; }
  const Vec3& steerOffset() const { return steer_offset_; }
  bool enabled() const { return enabled_; }

 private:
  bool enabled_;
  double dt_;
  double max_position_error_;
  Vec3 reference_offset_ = Vec3::Zero();  // heading frame: the law's desired position minus the command's
  Vec3 steer_offset_ = Vec3::Zero();      // world: the steering's sideways shift of that position (steer())
  AdaptiveForceEstimator adaptive_;
  AdaptiveOutput out_;
};

}  // namespace adaptive_locomanip
