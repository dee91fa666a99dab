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
      estimator_(settings.traction, settings.mpc.mu, params.srb_mass * params.gravity),
      slide_(FootSlideSettings{settings.traction.slip_speed, settings.traction.foot_slide_time}) {}

void TractionStage::reset() {
  estimator_.reset();
  slide_.reset();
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
  estimator_.setWeight(estimation.output().weight);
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
