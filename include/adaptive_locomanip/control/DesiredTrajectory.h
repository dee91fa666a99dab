#pragma once
// The user's command (vx, vy in the heading frame, yaw rate) integrated into the desired trajectory
// (paper Sec. II): desired x, y, yaw by integration, z = body height, roll = pitch = 0 and their rates 0.
// Commanded velocities are reached with bounded acceleration so that a step command does not become an
// impulse in x_dd_d (which the adaptive law uses).
#include <vector>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/mpc/UnifiedMpc.h"

namespace adaptive_locomanip {

struct TrajectorySettings {
  double body_height = 0.3;    // m
  double max_accel = 1.0;      // m/s^2, per axis of the heading frame
  double max_yaw_accel = 2.0;  // rad/s^2
};

// The trajectory's whole state at one tick: what the gait stage hands to the stages after it (and the
// ROS DesiredState message carries), enough to rebuild an identical DesiredTrajectory with restore().
struct DesiredSample {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();           // world
  Vec3 acceleration = Vec3::Zero();       // world
  Vec3 heading_velocity = Vec3::Zero();
  double yaw = 0.0;
  double yaw_rate = 0.0;
  VelocityCommand command;
};

class DesiredTrajectory {
 public:
  explicit DesiredTrajectory(const TrajectorySettings& settings);
  void reset(const Vec3& position, double yaw);
  void setCommand(const VelocityCommand& cmd) { command_ = cmd; }
  void update(double dt);

  const Vec3& position() const { return pos_; }        // world; z = body height above the ground plane
  Vec3 velocity() const;                                // world
  const Vec3& acceleration() const { return accel_; }  // world
  double yaw() const { return yaw_; }
  double yawRate() const { return yaw_rate_; }
  // Heading-frame velocity actually being tracked (the command after the acceleration limit).
  const Vec3& headingVelocity() const { return v_heading_; }
  const VelocityCommand& command() const { return command_; }
  DesiredSample sample() const;
  // Takes over the state of another trajectory's sample() (velocity is derived, so not read).
  void restore(const DesiredSample& sample);

  // Desired SRB state `k` MPC steps of `dt` ahead, the current velocity held; ground height and
  // slope pitch come from the terrain estimate so that the body stays at body_height over the ground.
  SrbState reference(int k, double dt, double ground_height, double ground_pitch, double gravity) const;

 private:
  TrajectorySettings settings_;
  VelocityCommand command_;
  Vec3 pos_ = Vec3::Zero();
  Vec3 v_heading_ = Vec3::Zero();
  Vec3 accel_ = Vec3::Zero();
  double yaw_ = 0.0;
  double yaw_rate_ = 0.0;
};

}  // namespace adaptive_locomanip
