#include "adaptive_locomanip/control/DesiredTrajectory.h"

#include <algorithm>
#include <cmath>

#include "adaptive_locomanip/common/Rotation.h"

namespace adaptive_locomanip {

namespace {
double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}
}  // namespace

DesiredTrajectory::DesiredTrajectory(const TrajectorySettings& settings) : settings_(settings) {}

void DesiredTrajectory::reset(const Vec3& position, double yaw) {
  pos_ = Vec3(position.x(), position.y(), settings_.body_height);
  yaw_ = yaw;
  v_heading_.setZero();
  accel_.setZero();
  yaw_rate_ = 0.0;
  command_ = VelocityCommand{};
}

DesiredSample DesiredTrajectory::sample() const {
  DesiredSample d;
  d.position = pos_;
  d.velocity = velocity();
  d.acceleration = accel_;
  d.heading_velocity = v_heading_;
  d.yaw = yaw_;
  d.yaw_rate = yaw_rate_;
  d.command = command_;
  return d;
}

void DesiredTrajectory::restore(const DesiredSample& d) {
  pos_ = d.position;
  accel_ = d.acceleration;
  v_heading_ = d.heading_velocity;
  yaw_ = d.yaw;
  yaw_rate_ = d.yaw_rate;
  command_ = d.command;
}

Vec3 DesiredTrajectory::velocity() const { return rotationZ(yaw_) * v_heading_; }

void DesiredTrajectory::update(double dt) {
  const Vec3 v_old = velocity();
  v_heading_.x() = approach(v_heading_.x(), command_.vx, settings_.max_accel * dt);
  v_heading_.y() = approach(v_heading_.y(), command_.vy, settings_.max_accel * dt);
  yaw_rate_ = approach(yaw_rate_, command_.yaw_rate, settings_.max_yaw_accel * dt);
  yaw_ += yaw_rate_ * dt;
  const Vec3 v_new = velocity();
  accel_ = (v_new - v_old) / dt;
  pos_.head<2>() += v_new.head<2>() * dt;
}

SrbState DesiredTrajectory::reference(int k, double dt, double ground_height, double ground_pitch,
                                      double gravity) const {
  const double tau = k * dt;
  const double yaw = yaw_ + yaw_rate_ * tau;
  // Integrate the heading-frame velocity along the turning heading (exact for constant yaw rate).
  Vec3 p = pos_;
  const int sub = std::max(1, k);
  for (int i = 0; i < sub; ++i) {
    const double yaw_i = yaw_ + yaw_rate_ * (i + 0.5) * tau / sub;
    p.head<2>() += (rotationZ(yaw_i) * v_heading_).head<2>() * (tau / sub);
  }
  const Vec3 v = rotationZ(yaw) * v_heading_;
  SrbState x = SrbState::Zero();
  x.segment<3>(0) = Vec3(p.x(), p.y(), ground_height + settings_.body_height);
  x.segment<3>(3) = Vec3(0.0, ground_pitch, yaw);
  x.segment<3>(6) = Vec3(v.x(), v.y(), v.x() * std::tan(-ground_pitch));
  x.segment<3>(9) = Vec3(0.0, 0.0, yaw_rate_);
  x[12] = gravity;
  return x;
}

}  // namespace adaptive_locomanip
