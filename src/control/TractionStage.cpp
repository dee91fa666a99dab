#include "adaptive_locomanip/control/TractionStage.h"

#include <algorithm>
#include <cmath>

namespace adaptive_locomanip {

namespace {
// A force whose normal part is below this carries no friction information.
constexpr double kMinNormalForce = 1.0;  // N
}  // namespace

TractionStage::TractionStage(const RobotParams& params, const ControllerSettings& settings)
    : enabled_(settings.adaptive_enabled && settings.traction.enabled),
      dt_(settings.dt),
      pyramid_(settings.mpc.pyramid),
      // The margin is what the adaptive law leaves to its PD term inside its dead zone (K_D Phi).
      estimator_(settings.traction, settings.mpc.mu, params.srb_mass * params.gravity,
                 settings.adaptive.K_D * settings.adaptive.boundary_layer),
      slide_(FootSlideSettings{settings.traction.slip_speed, settings.traction.foot_slide_time}),
      weight_(settings.weight, params.srb_mass * params.gravity) {}

void TractionStage::reset() {
  estimator_.reset();
  slide_.reset();
  weight_.reset();
  have_applied_ = false;
}

double TractionStage::commandedRatio(const PerLeg<Vec3>& force_world, const PerLeg<bool>& contact,
                                     const Vec3& normal, FrictionPyramid pyramid) {
  Mat3 G;
  if (!groundFrame(normal, &G)) G.setIdentity();
  double ratio = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contact[leg]) continue;
    const Vec3 f = G.transpose() * force_world[leg];
    if (f.z() < kMinNormalForce) continue;
    ratio = std::max(ratio, pyramidRatio(pyramid, f));
  }
  return ratio;
}

double TractionStage::loadRatio(const PerLeg<Vec3>& force_world, const PerLeg<bool>& contact, const Vec3& normal,
                                FrictionPyramid pyramid) {
  Mat3 G;
  if (!groundFrame(normal, &G)) G.setIdentity();
  Vec3 sum = Vec3::Zero();
  double tangential = 0.0;  // Inscribed: sum of |t1.f| + |t2.f|
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contact[leg]) continue;
    const Vec3 f = G.transpose() * force_world[leg];
    sum += f;
    tangential += std::abs(f.x()) + std::abs(f.y());
  }
  if (sum.z() < kMinNormalForce) return 0.0;
  if (pyramid == FrictionPyramid::Inscribed) return tangential / sum.z();
  return pyramidRatio(pyramid, sum);
}

const TractionEstimate& TractionStage::update(const EstimationStage& estimation, const MpcStageOutput& applied) {
  if (!enabled_ || estimation.output().fallen) return estimator_.estimate();
  // The weight estimate as MpcStage keeps it: the vertical forces applied over the last tick. The first
  // tick has no last tick (MpcStage skips it too); in the ROS graph its forces are not there at all, so
  // counting the runner's held standing forces there would part the graph from the runner.
  if (have_applied_ && !applied.safe_stand) {
    double vertical = 0.0;
    for (const Vec3& f : applied.force_world) vertical += f.z();
    weight_.update(vertical, dt_);
  }
  have_applied_ = true;
  estimator_.setWeight(weight_.weight());
  const StateEstimator& est = estimation.estimator();
  const Vec3& normal = estimation.terrain().normal();
  const double ratio = commandedRatio(applied.force_world, applied.contact, normal, pyramid_);
  const double load = loadRatio(applied.force_world, applied.contact, normal, pyramid_);
  slide_.update(est.legVelocities(), estimation.scheduledContact(), estimation.trust(), applied.force_world, normal,
                dt_);
  return estimator_.update(est.accelWorld(), est.legVelocities(), estimation.trust(),
                           estimation.scheduledContact(), ratio, dt_, load, !applied.safe_stand, est.state().R);
}

}  // namespace adaptive_locomanip
