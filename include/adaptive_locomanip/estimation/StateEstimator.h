#pragma once
// Floating-base state estimation from the A1's own sensors, never from simulator ground truth:
// orientation from the IMU quaternion, body position and linear velocity from the linear Kalman filter
// of Bledt et al. 2018 (Cheetah-Software PositionVelocityEstimator), which fuses IMU acceleration with
// the leg kinematics of the stance feet. The ground is not assumed flat: a stance foot's sphere centre is
// measured one foot radius above the ground height the caller gives for it (the terrain estimate, the
// plane through the footholds; Cheetah's filter measures it at world z = 0, a flat-ground assumption).
#include <string>

#include <yaml-cpp/yaml.h>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/model/LegKinematics.h"
#include "adaptive_locomanip/model/RobotParams.h"

namespace adaptive_locomanip {

struct EstimatorSettings {
  double process_noise_pos = 0.02;     // state covariance growth, per second scaled as in Cheetah
  double process_noise_vel = 0.02;
  double process_noise_foot = 0.002;
  double sensor_noise_foot_pos = 0.001;     // m, stance foot relative position
  double sensor_noise_foot_vel = 0.1;       // m/s, stance foot relative velocity
  double sensor_noise_foot_height = 0.001;  // m
  double swing_noise_scale = 100.0;         // trust divisor for swing legs
  static EstimatorSettings load(const YAML::Node& node, const std::string& prefix);
};

class StateEstimator {
 public:
  StateEstimator(const EstimatorSettings& settings, const RobotParams& params);
  // Initial state: trunk at (0, 0, height) at rest, orientation from the first IMU reading.
  void reset(const LowState& state, double initial_height);
  // contact_trust[leg] in [0, 1]: 1 = a stance foot fixed on the ground, 0 = swing. ground_height[leg]:
  // the height of the ground under that foot (world z of the contact point).
  const BodyState& update(const LowState& state, const PerLeg<double>& contact_trust,
                          const PerLeg<double>& ground_height, double dt);
  const BodyState& state() const { return state_; }
  // Start-up calibration of the accelerometer's bias: while the robot stands still, each reading's
  // specific force minus gravity (through the IMU's orientation) is averaged; finish...() makes the
  // mean the bias that update() removes from then on. reset() clears both.
  void accumulateStandingAccel(const LowState& state);
  void finishAccelCalibration();
  const Vec3& accelBias() const { return accel_bias_; }
  // Of the last update(): the trunk's acceleration from the accelerometer (bias and gravity removed,
  // world frame), and per leg the trunk velocity its kinematics give if its foot is still (world frame;
  // the rolling foot's centre as in the filter's measurement).
  const Vec3& accelWorld() const { return accel_world_; }
  const PerLeg<Vec3>& legVelocities() const { return leg_velocity_; }
  // The filter's state [p, v, p_foot(4 x 3)] (world) and its 18 x 18 covariance, for tests and diagnostics.
  Eigen::Matrix<double, 18, 1> filterState() const;
  Eigen::Matrix<double, 18, 18> covariance() const;

 private:
  // Orientation, angular velocity and the per-leg kinematic fields of state_ from one sensor reading.
  void fillSensorState(const LowState& state);
  // Angular velocity of the calf relative to the trunk, trunk frame.
  static Vec3 calfAngularVelocity(const LowState& state, int leg);
  // World velocity of a rolling stance foot's sphere centre (uses state_.R of this reading).
  Vec3 footRollingVelocity(const LowState& state, int leg) const;

  // The model, the noises and the initial covariance treat the world axes alike and never couple them
  // (A, Q, R and the selection matrix C act on each axis separately; the foot-height measurements only
  // on z), so the 18-state filter is exactly three independent 6-state filters over [p, v, p_foot(4)]
  // along one world axis. x and y also share their covariance: same model, noises and initial std.
  static constexpr int kAxisStates = 2 + kNumLegs;
  using AxisMat = Eigen::Matrix<double, kAxisStates, kAxisStates>;

  EstimatorSettings settings_;
  RobotParams params_;
  LegKinematics kinematics_;
  BodyState state_;
  Eigen::Matrix<double, kAxisStates, 3> x_;  // rows p, v, p_foot[leg]; columns world x, y, z
  AxisMat P_xy_;                             // covariance of column x and (identically) of column y
  AxisMat P_z_;
  Vec3 accel_bias_ = Vec3::Zero();  // body frame
  Vec3 accel_world_ = Vec3::Zero();
  PerLeg<Vec3> leg_velocity_{};
  Vec3 accel_sum_ = Vec3::Zero();
  long accel_samples_ = 0;
};

}  // namespace adaptive_locomanip
