#include "adaptive_locomanip/control/AdaptiveStage.h"

#include <algorithm>
#include <cmath>

#include "adaptive_locomanip/common/Rotation.h"

namespace adaptive_locomanip {

AdaptiveStage::AdaptiveStage(const ControllerSettings& settings)
    : enabled_(settings.adaptive_enabled),
      dt_(settings.dt),
      max_position_error_(settings.max_position_error),
      max_accel_(settings.trajectory.max_accel),
      nominal_mu_(settings.mpc.mu),
      adaptive_(settings.adaptive) {}

void AdaptiveStage::reset() {
  adaptive_.reset();
  reference_offset_.setZero();
  velocity_offset_.setZero();
  steer_offset_.setZero();
  steering_ = false;
  push_force_ = 0.0;
  learnt_force_ = 0.0;
  out_.F_b_world.setZero();
  out_.state = adaptive_.state();
}

double AdaptiveStage::forceBound(const TractionEstimate& traction) const {
  const AdaptiveSettings& p = adaptive_.settings();
  const double margin = traction.mu >= nominal_mu_ ? p.K_D * p.boundary_layer : 0.0;
  return std::min(p.force_max, traction.force_limit + margin);
}

const AdaptiveOutput& AdaptiveStage::update(const BodyState& body, const DesiredSample& desired, bool fallen,
                                            const TractionEstimate* traction, bool legs_stood) {
  if (fallen) return out_;
  if (!enabled_) {
    out_.F_b_world.setZero();
    return out_;
  }
  const Mat3 Rz = rotationZ(desired.yaw);
  const Mat3 Rt = Rz.transpose();
  const Vec3 x = Rt * body.pos;
  const AdaptiveState& last = adaptive_.state();
  // Keeping the box on the head: a box that slides to one side of the head pushes on the head off the
  // trunk's centre line, and its moment turns the robot towards that side (yaw below yaw_d when the box is
  // on the right). While pushing, the desired position moves sideways towards that side, so that the
  // head moves back under the box: measured on push_arc, the box's offset and the heading error have the
  // same sign from the first centimetre (docs/ARCHITECTURE.md "Keeping the box").
  const AdaptiveSettings& p = adaptive_.settings();
  // Engaged at steer_min_push_force, released below steer_release_push_force: a light box's push force
  // hovers about the engage level (3.2 kg at mu 0.6, 18.8 N of friction: Y_f theta_hat_x 15-37 N on
  // push_arc at -0.18 rad/s), and a steer that switches off mid-turn lets the box's offset run off the head.
  // The push force is the law's whole F_b along the commanded direction of travel, low-passed: the dead zone
  // leaves up to K_D boundary_layer (14 N) of a light box's push to -K_D s, so theta_hat alone read 4-10 N
  // for 2-4 kg boxes up 5-15 deg slopes (box friction 0.2) that F_b pushed with 12-24 N, and never steered.
  const Vec3 v_command = Rt * desired.velocity;
  const double speed = v_command.head<2>().norm();
  const double push_now = speed > 0.0 ? last.F_b.head<2>().dot(v_command.head<2>()) / speed : 0.0;
  const double tau = p.steer_force_time_constant;
  push_force_ += (tau > 0.0 ? std::min(1.0, dt_ / tau) : 1.0) * (push_now - push_force_);
  // The learnt force also gates, unfiltered (theta_hat is an integral, it has no gait ripple): a heavy box's
  // push is steered from its first contact. Through the low-pass alone the steer of push_5kg engaged 0.9-1.5
  // s after the contact instead of at it (theta_hat past 2 kg at 2.0 s), and that changed the contact's
  // transient enough to move the robot matrix's lossy corners past their bound (pos_err_rmse light_damped
  // 1 ms 0.1355, heavy_frictionless 3 ms 0.330; both gates 0.1025 / 0.0896; test_robot_matrix, seed 1).
  // The learnt force on the push axis (the heading's x, as the gate read it before the low-passed one) along
  // the commanded direction (against the motion it is no push). With the learnt lateral share too, the
  // cmd_vel limits' corner (0.5, -0.3, 0.8) was steered without a box and ran 6.4 % fast
  // (test_command_limits; vx_mean 0.620 of 0.583).
  const double learnt = speed > 0.0 ? p.Y_f * last.theta_hat[0] * v_command.x() / speed : 0.0;
  learnt_force_ = learnt;
  const bool learnt_gates = p.steer_min_learnt_force > 0.0;
  if (push_force_ >= p.steer_min_push_force || (learnt_gates && learnt >= p.steer_min_learnt_force)) {
    steering_ = true;
  } else if (push_force_ < p.steer_release_push_force &&
             (!learnt_gates || learnt < p.steer_release_learnt_force)) {
    steering_ = false;
  }
  double lateral_rate = 0.0;
  if (p.heading_steer_gain > 0.0 && steering_) {
    lateral_rate = p.heading_steer_gain * wrapAngle(body.rpy.z() - desired.yaw);
  }
  // Never steer the reference further than max_position_error beside the robot (as the MPC's anchor): a
  // robot that cannot follow (stalled, slipping) is not dragged sideways.
  const double lateral_error = (Rt * (desired.position + steer_offset_))[1] + reference_offset_[1] - x[1];
  if (std::abs(lateral_error) >= max_position_error_ && lateral_rate * lateral_error > 0.0) lateral_rate = 0.0;
  if (legs_stood) {
    // On the adapted axes x_d = x - e (e: x - x_d at the last tick the legs walked) and x_dot_d the robot's
    // velocity, through the offsets.
    const Vec3 x_d_command = Rt * (desired.position + steer_offset_);
    const Vec3 v = Rt * body.vel;
    for (int i = 0; i < 3; ++i) {
      if (adaptive_.settings().active_axes[i] == 0.0) continue;
      reference_offset_[i] = x[i] - last.e[i] - x_d_command[i];
      // The steering's sideways rate is part of the law's desired velocity too: it returns with the rest (the
      // stand turns the trunk, 0.06-0.13 rad in rostest a1_sim; at heading_steer_gain 4 m/s per rad its rate
      // at once had put K_D x 0.4 m/s = 80-100 N sideways into F_b, and the robot once drifted off the box).
      velocity_offset_[i] = v[i] - v_command[i] - (i == 1 ? lateral_rate : 0.0);
    }
    return out_;
  }
  // After a stand the law's desired velocity returns to the command's at control.max_accel (as the desired
  // trajectory approaches a new command) and its desired position follows it.
  Vec3 accel_offset = Vec3::Zero();
  const double step = max_accel_ * dt_;
  for (int i = 0; i < 3; ++i) {
    const double change = std::clamp(velocity_offset_[i], -step, step);
    velocity_offset_[i] -= change;
    accel_offset[i] = -change / dt_;
  }
  reference_offset_ += velocity_offset_ * dt_;
  const double force_max = adaptive_.settings().force_max;
  Vec3 limit = Vec3::Constant(force_max);
  if (traction) limit.head<2>().setConstant(forceBound(*traction));
  steer_offset_ += Rz * Vec3(0.0, lateral_rate * dt_, 0.0);
  Vec3 x_d = Rt * (desired.position + steer_offset_) + reference_offset_;
  const Vec3 x_dot_d = Rt * desired.velocity + velocity_offset_ + Vec3(0.0, lateral_rate, 0.0);
  // Only on ground the traction estimate finds slippery (mu_hat below mpc.mu): there the lost distance is
  // the ground's. At mpc.mu or above the bound (the MPC's own pyramid plus a margin) is passed only in
  // transients, and the robot is asked to catch up afterwards, as before that bound existed.
  const bool slippery = traction && traction->mu < nominal_mu_;
  for (int i = 0; i < 2 && slippery; ++i) {
    if (limit[i] >= force_max || std::abs(last.F_b_unclamped[i]) <= limit[i]) continue;
    const double clamped = x[i] - std::clamp(x[i] - x_d[i], -max_position_error_, max_position_error_);
    reference_offset_[i] += clamped - x_d[i];
    x_d[i] = clamped;
  }
  const Vec3 F_heading = adaptive_.update(x, Rt * body.vel, x_d, x_dot_d, Rt * desired.acceleration + accel_offset,
                                          dt_, limit);
  out_.F_b_world = Rz * F_heading;
  out_.state = adaptive_.state();
  return out_;
}

}  // namespace adaptive_locomanip
