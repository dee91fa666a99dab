#include "adaptive_locomanip/control/EstimationStage.h"

#include <algorithm>
#include <cmath>

#include "adaptive_locomanip/model/LegKinematics.h"

namespace adaptive_locomanip {

EstimationStage::EstimationStage(const RobotParams& params, const ControllerSettings& settings)
    : params_(params),
      settings_(settings),
      estimator_(settings.estimator, params),
      terrain_(params.foot_radius),
      weight_(settings.weight, params.srb_mass * params.gravity) {}

const EstimationOutput& EstimationStage::reset(const LowState& state) {
  // Height from the leg kinematics of the four standing feet (the estimator refines it).
  LegKinematics kin(params_);
  const Mat3 R = state.imu_quat.toRotationMatrix();
  double height = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    height += -(R * kin.footPosition(leg, LegKinematics::legJoints(state.q, leg))).z();
  }
  height = height / kNumLegs + params_.foot_radius;
  estimator_.reset(state, height);
  out_.body = estimator_.state();
  terrain_.reset(out_.body.foot_pos_world);
  out_.terrain_footholds = out_.body.foot_pos_world;
  out_.liftoff = out_.body.foot_pos_world;
  out_.fallen = false;
  weight_.reset();
  out_.weight = weight_.weight();
  have_tick_ = false;
  contact_.fill(true);
  trust_.fill(0.0);
  accel_calibrated_ = false;
  return out_;
}

BodyState EstimationStage::initialBodyState(const RobotParams& params, const ControllerSettings& settings,
                                            const LowState& state) {
  EstimationStage stage(params, settings);
  return stage.reset(state).body;
}

// A scheduled stance foot is trusted by the estimator once its contact force says it is on the ground
// (a late touchdown or an early lift-off would otherwise corrupt the leg odometry).
// Near touchdown and lift-off (Cheetah's trust window) trust ramps with the stance phase.
double EstimationStage::contactTrust(int leg, const LowState& state, const GaitOutput& gait) const {
  if (!contact_[leg]) return 0.0;
  const double by_force = std::clamp(state.foot_force[leg] / settings_.contact_force_threshold, 0.0, 1.0);
  const double w = settings_.contact_trust_window;
  if (!gait.walking || gait.swing_duration <= 0.0 || w <= 0.0) return by_force;
  const double ph = gait.stance_phase[leg];
  return by_force * std::clamp(std::min(ph, 1.0 - ph) / w, 0.0, 1.0);
}

const EstimationOutput& EstimationStage::update(const LowState& state, const GaitOutput& gait,
                                                const BodyState* external, const PerLeg<double>* foot_trust,
                                                const MpcStageOutput* applied) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (contact_[leg] && !gait.contact[leg]) out_.liftoff[leg] = out_.body.foot_pos_world[leg];
    contact_[leg] = gait.contact[leg];
  }
  PerLeg<double>& trust = trust_;
  for (int leg = 0; leg < kNumLegs; ++leg) trust[leg] = contactTrust(leg, state, gait);
  // The accelerometer's bias is measured while the robot stands still at start-up (its mean specific
  // force there is gravity), and removed from then on.
  if (!gait.walking) {
    estimator_.accumulateStandingAccel(state);
  } else if (!accel_calibrated_) {
    estimator_.finishAccelCalibration();
    accel_calibrated_ = true;
  }
  // The ground under each foot from the terrain plane fitted so far (the feet's last estimated positions):
  // on a slope the stance feet are measured on the slope, not at z = 0.
  PerLeg<double> ground;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3& foot = estimator_.state().foot_pos_world[leg];
    ground[leg] = terrain_.heightAt(foot.x(), foot.y());
  }
  PerLeg<double> odometry_trust = trust;
  if (foot_trust) {
    for (int leg = 0; leg < kNumLegs; ++leg) odometry_trust[leg] *= std::clamp((*foot_trust)[leg], 0.0, 1.0);
  }
  estimator_.update(state, odometry_trust, ground, settings_.dt);
  out_.body = external ? *external : estimator_.state();
  terrain_.update(out_.body.foot_pos_world, gait.firm);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (gait.firm[leg]) out_.terrain_footholds[leg] = out_.body.foot_pos_world[leg];
  }
  if (!out_.fallen && tilted()) out_.fallen = true;
  if (applied && have_tick_ && !applied->safe_stand && !out_.fallen) {
    double vertical = 0.0;
    for (const Vec3& f : applied->force_world) vertical += f.z();
    weight_.update(vertical, settings_.dt);
  }
  have_tick_ = true;
  out_.weight = weight_.weight();
  return out_;
}

bool EstimationStage::tilted() const {
  const BodyState& body = out_.body;
  const double pitch_ground = terrain_.bodyPitch(body.rpy.z());
  return std::abs(body.rpy.x()) > settings_.safety.max_tilt ||
         std::abs(body.rpy.y() - pitch_ground) > settings_.safety.max_tilt;
}

}  // namespace adaptive_locomanip
