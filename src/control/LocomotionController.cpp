#include "adaptive_locomanip/control/LocomotionController.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "adaptive_locomanip/common/Rotation.h"
#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

LocomotionController::LocomotionController(const RobotParams& params, const ControllerSettings& settings)
    : params_(params),
      settings_(settings),
      gait_(settings.gait),
      estimator_(settings.estimator, params),
      terrain_(params.foot_radius),
      desired_(settings.trajectory),
      adaptive_(settings.adaptive),
      legs_(params, settings) {
  SrbModelParams model;
  model.mass = params.srb_mass;
  model.inertia_body = params.srb_inertia.asDiagonal();
  MpcSettings mpc = settings.mpc;
  mpc.manipulation_states = settings.adaptive_enabled;
  mpc_ = std::make_unique<UnifiedMpc>(mpc, model, std::make_unique<IpoptQpSolver>(settings.qp));
  mpc_input_.x_des.resize(mpc.horizon);
  mpc_input_.contact.resize(mpc.horizon);
  mpc_stats_.solve_ms.reserve(100000);
  mpc_stats_.iterations.reserve(100000);
}

void LocomotionController::reset(const LowState& state) {
  t_ = 0.0;
  tick_ = 0;
  mode_ = ControlMode::Walking;
  last_mpc_time_ = last_good_mpc_time_ = -1e9;
  // Height from the leg kinematics of the four standing feet (the estimator refines it).
  LegKinematics kin(params_);
  const Mat3 R = state.imu_quat.toRotationMatrix();
  double height = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    height += -(R * kin.footPosition(leg, LegKinematics::legJoints(state.q, leg))).z();
  }
  height = height / kNumLegs + params_.foot_radius;
  estimator_.reset(state, height);
  body_ = &estimator_.state();
  const BodyState& body = *body_;
  terrain_.reset(body.foot_pos_world);
  desired_.reset(body.pos, body.rpy.z());
  adaptive_.reset();
  gait_.update(0.0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    contact_[leg] = true;
    liftoff_[leg] = body.foot_pos_world[leg];
    forces_[leg] = Vec3(0.0, 0.0, params_.srb_mass * params_.gravity / kNumLegs);
  }
  mpc_contact_ = contact_;
  F_b_world_.setZero();
  last_state_ = state;
}

void LocomotionController::setCommand(const VelocityCommand& cmd) {
  yaml::checkRange(cmd.vx, "command.vx", -settings_.safety.max_abs_vx, settings_.safety.max_abs_vx);
  yaml::checkRange(cmd.vy, "command.vy", -settings_.safety.max_abs_vy, settings_.safety.max_abs_vy);
  yaml::checkRange(cmd.yaw_rate, "command.yaw_rate", -settings_.safety.max_abs_yaw_rate,
                   settings_.safety.max_abs_yaw_rate);
  desired_.setCommand(cmd);
}

bool LocomotionController::scheduledContact(int leg, double t) const {
  if (t < settings_.startup_time) return true;
  return gait_.contactAt(leg, t - settings_.startup_time);
}

// A scheduled stance foot is trusted by the estimator once its contact force says it is on the ground
// (a late touchdown or an early lift-off would otherwise corrupt the leg odometry).
double LocomotionController::contactTrust(int leg, const LowState& state) const {
  if (!contact_[leg]) return 0.0;
  return std::clamp(state.foot_force[leg] / settings_.contact_force_threshold, 0.0, 1.0);
}

LowCmd LocomotionController::update(const LowState& state, const BodyState* external_state) {
  t_ = tick_ * settings_.dt;
  last_state_ = state;

  // Gait: four-leg stance during start-up, then the configured gait from phase zero.
  const bool walking = t_ >= settings_.startup_time;
  gait_.update(walking ? t_ - settings_.startup_time : 0.0);
  PerLeg<bool> firm{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool c = walking ? gait_.inContact(leg) : true;
    if (contact_[leg] && !c) liftoff_[leg] = body_->foot_pos_world[leg];
    contact_[leg] = c;
    const double ph = walking ? gait_.stancePhase(leg) : 0.5;
    firm[leg] = c && ph > 0.1 && ph < 0.9;
  }

  PerLeg<double> trust;
  for (int leg = 0; leg < kNumLegs; ++leg) trust[leg] = contactTrust(leg, state);
  estimator_.update(state, trust, settings_.dt);
  if (external_state) {
    external_body_ = *external_state;
    body_ = &external_body_;
  } else {
    body_ = &estimator_.state();
  }
  const BodyState& body = *body_;
  terrain_.update(body.foot_pos_world, firm);

  if (walking) desired_.update(settings_.dt);
  if (mode_ == ControlMode::Walking && fallen()) mode_ = ControlMode::SafeDamping;

  LowCmd cmd;
  if (mode_ == ControlMode::SafeDamping) {
    legs_.damping(&cmd);
    ++tick_;
    return cmd;
  }

  updateAdaptive();
  if (t_ - last_mpc_time_ >= settings_.mpc_period - 1e-9 || contact_ != mpc_contact_) solveMpc();

  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (contact_[leg]) {
      legs_.stance(leg, state.q, state.dq, body, forces_[leg], &cmd);
    } else {
      const Vec3 target = foothold(leg);
      const SwingPoint sp = footSwingPoint(liftoff_[leg], target, settings_.swing.height,
                                           gait_.swingPhase(leg), gait_.swingDuration());
      legs_.swing(leg, state.q, body, sp.pos, sp.vel, &cmd);
    }
  }
  ++tick_;
  return cmd;
}

void LocomotionController::updateAdaptive() {
  if (!settings_.adaptive_enabled) {
    F_b_world_.setZero();
    return;
  }
  const BodyState& body = *body_;
  const Mat3 Rz = rotationZ(desired_.yaw());
  const Mat3 Rt = Rz.transpose();
  const Vec3 F_heading = adaptive_.update(Rt * body.pos, Rt * body.vel, Rt * desired_.position(),
                                          Rt * desired_.velocity(), Rt * desired_.acceleration(), settings_.dt);
  F_b_world_ = Rz * F_heading;
}

void LocomotionController::solveMpc() {
  const BodyState& body = *body_;
  const MpcSettings& ms = mpc_->settings();
  SrbState& x0 = mpc_input_.x0;
  const double yaw = desired_.yaw() + wrapAngle(body.rpy.z() - desired_.yaw());
  x0 << body.pos, body.rpy.x(), body.rpy.y(), yaw, body.vel, body.omega_world, params_.gravity;
  const double pitch_ground = terrain_.bodyPitch(desired_.yaw());
  // As in Cheetah-Software's convex MPC, the MPC's reference starts at most max_position_error from
  // the robot (per horizontal axis): the locomotion MPC tracks velocity and recovers position gently.
  // The adaptive layer (F_b) tracks the unclamped desired trajectory.
  const Vec3 p_des = desired_.position();
  Vec3 shift = Vec3::Zero();
  for (int i = 0; i < 2; ++i) {
    const double err = p_des[i] - body.pos[i];
    shift[i] = std::clamp(err, -settings_.max_position_error, settings_.max_position_error) - err;
  }
  for (int k = 0; k < ms.horizon; ++k) {
    SrbState xd = desired_.reference(k + 1, ms.dt, 0.0, pitch_ground, params_.gravity);
    xd.head<3>() += shift;
    xd[2] = terrain_.heightAt(xd[0], xd[1]) + settings_.trajectory.body_height;
    mpc_input_.x_des[k] = xd;
    for (int leg = 0; leg < kNumLegs; ++leg) mpc_input_.contact[k][leg] = scheduledContact(leg, t_ + k * ms.dt);
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 foot = contact_[leg] ? body.foot_pos_world[leg] : foothold(leg);
    mpc_input_.foot_rel_world[leg] = foot - body.pos;
  }
  mpc_input_.F_b = F_b_world_;

  const auto start = std::chrono::steady_clock::now();
  const MpcOutput out = mpc_->solve(mpc_input_);
  const double ms_elapsed =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ++mpc_stats_.solves;
  mpc_stats_.solve_ms.push_back(ms_elapsed);
  mpc_stats_.iterations.push_back(out.iterations);
  last_mpc_time_ = t_;
  mpc_contact_ = contact_;

  if (out.status == QpStatus::Success) {
    forces_ = out.force_world;
    last_good_mpc_time_ = t_;
    return;
  }
  ++mpc_stats_.failures;
  if (t_ - last_good_mpc_time_ <= 2.0 * settings_.mpc_period) {
    // Keep the last good forces for legs still in stance: a short, bounded hold.
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!contact_[leg]) forces_[leg].setZero();
    }
    return;
  }
  // No recent good solution: share the weight evenly over the stance legs.
  int n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) n += contact_[leg] ? 1 : 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    forces_[leg] = (contact_[leg] && n > 0) ? Vec3(0.0, 0.0, params_.srb_mass * params_.gravity / n)
                                             : Vec3::Zero();
  }
}

Vec3 LocomotionController::foothold(int leg) const {
  const BodyState& body = *body_;
  const double t_stance = gait_.stanceDuration();
  const double t_remaining = (1.0 - gait_.swingPhase(leg)) * gait_.swingDuration();
  const Vec3 v = body.vel;
  const Vec3 v_des = desired_.velocity();
  const Vec3 hip_body = params_.hipPosition(leg) + Vec3(0.0, legSideY(leg) * params_.thigh_offset_y, 0.0);
  const double yaw_td = body.rpy.z() + desired_.yawRate() * (t_remaining + 0.5 * t_stance);
  const Vec3 hip_td = body.pos + v_des * t_remaining + rotationZ(yaw_td) * hip_body;
  Vec3 offset = settings_.swing.raibert_gain * t_stance * v + settings_.swing.velocity_feedback * (v - v_des);
  offset.z() = 0.0;
  const double n = offset.head<2>().norm();
  if (n > settings_.swing.max_step) offset *= settings_.swing.max_step / n;
  Vec3 p = hip_td + offset;
  p.z() = terrain_.heightAt(p.x(), p.y()) + params_.foot_radius;
  return p;
}

bool LocomotionController::fallen() const {
  const BodyState& body = *body_;
  const double pitch_ground = terrain_.bodyPitch(body.rpy.z());
  return std::abs(body.rpy.x()) > settings_.safety.max_tilt ||
         std::abs(body.rpy.y() - pitch_ground) > settings_.safety.max_tilt;
}

}  // namespace adaptive_locomanip
