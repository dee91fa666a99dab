#include "adaptive_locomanip/estimation/StateEstimator.h"

#include <algorithm>

#include "adaptive_locomanip/common/Rotation.h"
#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace {

// Cheetah-Software's process-noise shaping (PositionVelocityEstimator: Q0 = dt/20 for position,
// dt*g/20 for velocity, dt for the feet), which the settings' process_noise_* values then scale.
constexpr double kCheetahProcessScale = 1.0 / 20.0;

// Initial standard deviations after reset(). The horizontal origin is the reset position by definition;
// the height handed to reset() is a guess that the foot-height measurements correct within a few ticks.
constexpr double kInitialStdPosXy = 1e-3;  // m
constexpr double kInitialStdHeight = 0.1;  // m
constexpr double kInitialStdVel = 0.5;     // m/s, "at rest" is also an assumption
constexpr double kInitialStdFoot = 0.1;    // m, world foot positions

double positive(const YAML::Node& node, const std::string& prefix, const std::string& key) {
  const double v = yaml::getDouble(node, prefix, key, 0.0, yaml::kInf);
  if (v <= 0.0) throw ConfigError(yaml::join(prefix, key), "must be positive");
  return v;
}

}  // namespace

// Angular velocity of the calf relative to the trunk, trunk frame: the abduction joint turns about x,
// thigh and calf about the abduction-rotated y axis.
Vec3 StateEstimator::calfAngularVelocity(const LowState& state, int leg) {
  const Vec3 q = LegKinematics::legJoints(state.q, leg);
  const Vec3 dq = LegKinematics::legJoints(state.dq, leg);
  const Vec3 y_axis = Eigen::AngleAxisd(q[0], Vec3::UnitX()) * Vec3::UnitY();
  return dq[0] * Vec3::UnitX() + (dq[1] + dq[2]) * y_axis;
}

Vec3 StateEstimator::footRollingVelocity(const LowState& state, int leg) const {
  return (state_.R * (state.gyro + calfAngularVelocity(state, leg))).cross(Vec3(0.0, 0.0, params_.foot_radius));
}

EstimatorSettings EstimatorSettings::load(const YAML::Node& node, const std::string& prefix) {
  EstimatorSettings s;
  s.process_noise_pos = positive(node, prefix, "process_noise_pos");
  s.process_noise_vel = positive(node, prefix, "process_noise_vel");
  s.process_noise_foot = positive(node, prefix, "process_noise_foot");
  s.sensor_noise_foot_pos = positive(node, prefix, "sensor_noise_foot_pos");
  s.sensor_noise_foot_vel = positive(node, prefix, "sensor_noise_foot_vel");
  s.sensor_noise_foot_height = positive(node, prefix, "sensor_noise_foot_height");
  s.swing_noise_scale = yaml::getDouble(node, prefix, "swing_noise_scale", 0.0, yaml::kInf);
  return s;
}

StateEstimator::StateEstimator(const EstimatorSettings& settings, const RobotParams& params)
    : settings_(settings), params_(params), kinematics_(params) {
  C_.setZero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int f = 6 + 3 * leg;
    C_.block<3, 3>(3 * leg, 0) = Mat3::Identity();  // p - p_foot
    C_.block<3, 3>(3 * leg, f) = -Mat3::Identity();
    C_.block<3, 3>(3 * kNumLegs + 3 * leg, 3) = Mat3::Identity();  // v
    C_(6 * kNumLegs + leg, f + 2) = 1.0;                            // p_foot z
  }
  reset(LowState(), 0.0);
}

void StateEstimator::fillSensorState(const LowState& state) {
  state_.quat = state.imu_quat.normalized();
  state_.R = state_.quat.toRotationMatrix();
  state_.rpy = rpyFromRotation(state_.R);
  state_.omega_body = state.gyro;
  state_.omega_world = state_.R * state.gyro;
  kinematics_.footStates(state.q, state.dq, &state_.foot_pos_body, &state_.foot_vel_body);
}

void StateEstimator::reset(const LowState& state, double initial_height) {
  fillSensorState(state);
  x_.setZero();
  x_(2) = initial_height;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    x_.segment<3>(6 + 3 * leg) = x_.head<3>() + state_.R * state_.foot_pos_body[leg];
  }
  P_.setZero();
  P_.diagonal().segment<2>(0).setConstant(kInitialStdPosXy * kInitialStdPosXy);
  P_(2, 2) = kInitialStdHeight * kInitialStdHeight;
  P_.diagonal().segment<3>(3).setConstant(kInitialStdVel * kInitialStdVel);
  P_.diagonal().segment<12>(6).setConstant(kInitialStdFoot * kInitialStdFoot);
  state_.pos = x_.head<3>();
  state_.vel = x_.segment<3>(3);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    state_.foot_pos_world[leg] = x_.segment<3>(6 + 3 * leg);
  }
}

const BodyState& StateEstimator::update(const LowState& state, const PerLeg<double>& contact_trust, double dt) {
  using StateMat = Eigen::Matrix<double, kNumStates, kNumStates>;
  using MeasVec = Eigen::Matrix<double, kNumMeasurements, 1>;
  using MeasMat = Eigen::Matrix<double, kNumMeasurements, kNumMeasurements>;

  // Orientation and angular velocity straight from the IMU, foot kinematics from the joint encoders.
  fillSensorState(state);
  const Mat3& R = state_.R;

  // Predict: the accelerometer reads the specific force, so gravity is added back in the world frame.
  const Vec3 a_world = R * state.accel + Vec3(0.0, 0.0, -params_.gravity);
  StateMat A = StateMat::Identity();
  A.block<3, 3>(0, 3) = dt * Mat3::Identity();
  x_.head<3>() += dt * x_.segment<3>(3);
  x_.segment<3>(3) += dt * a_world;
  // A stance foot's sphere rolls: its centre (the foot state) moves with omega_calf x (0, 0, radius).
  for (int leg = 0; leg < kNumLegs; ++leg) {
    x_.segment<3>(6 + 3 * leg) += dt * footRollingVelocity(state, leg);
  }
  StateMat Q = StateMat::Zero();
  Q.diagonal().segment<3>(0).setConstant(dt * kCheetahProcessScale * settings_.process_noise_pos);
  Q.diagonal().segment<3>(3).setConstant(dt * params_.gravity * kCheetahProcessScale * settings_.process_noise_vel);

  // Measurements from the leg kinematics. A foot's trust t in [0, 1] inflates its noises by
  // 1 + (1 - t) * swing_noise_scale (Cheetah's high_suspect_number) and blends an untrusted foot's
  // velocity/height measurements towards the current estimate, so a swing foot barely moves p and v.
  MeasVec y;
  MeasVec r_diag;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double trust = std::min(1.0, std::max(0.0, contact_trust[leg]));
    const double inflate = 1.0 + (1.0 - trust) * settings_.swing_noise_scale;
    const Vec3& r_body = state_.foot_pos_body[leg];
    const Vec3& v_rel_body = state_.foot_vel_body[leg];
    const Vec3 p_rel = R * r_body;
    // A stance foot is a sphere rolling without slip: its contact point is still, so its centre moves
    // with omega_calf x (0, 0, radius). Hence v = -R (omega x r + J dq) + omega_calf x (0, 0, radius).
    // Ignoring the rolling under-estimates walking speed by ~10 % (radius x calf rotation rate).
    const Vec3 v_from_foot = -R * (state.gyro.cross(r_body) + v_rel_body) + footRollingVelocity(state, leg);
    y.segment<3>(3 * leg) = -p_rel;
    y.segment<3>(3 * kNumLegs + 3 * leg) = trust * v_from_foot + (1.0 - trust) * x_.segment<3>(3);
    // Flat ground at z = 0: a stance foot's sphere centre sits one foot radius above it.
    y(6 * kNumLegs + leg) = trust * params_.foot_radius + (1.0 - trust) * (x_(2) + p_rel.z());

    Q.diagonal().segment<3>(6 + 3 * leg).setConstant(inflate * dt * settings_.process_noise_foot);
    r_diag.segment<3>(3 * leg).setConstant(inflate * settings_.sensor_noise_foot_pos);
    r_diag.segment<3>(3 * kNumLegs + 3 * leg).setConstant(inflate * settings_.sensor_noise_foot_vel);
    r_diag(6 * kNumLegs + leg) = inflate * settings_.sensor_noise_foot_height;
  }
  P_ = A * P_ * A.transpose() + Q;

  // Correct.
  const MeasVec innovation = y - C_ * x_;
  MeasMat S = C_ * P_ * C_.transpose();
  S.diagonal() += r_diag;
  const Eigen::LLT<MeasMat> llt(S);
  const Eigen::Matrix<double, kNumStates, kNumMeasurements> PCt = P_ * C_.transpose();
  x_ += PCt * llt.solve(innovation);
  const StateMat P_new = (StateMat::Identity() - PCt * llt.solve(C_)) * P_;
  P_ = 0.5 * (P_new + P_new.transpose());

  state_.pos = x_.head<3>();
  state_.vel = x_.segment<3>(3);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    state_.foot_pos_world[leg] = state_.pos + R * state_.foot_pos_body[leg];
  }
  return state_;
}

}  // namespace adaptive_locomanip
