#include "adaptive_locomanip/estimation/StateEstimator.h"

#include <algorithm>
#include <cmath>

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

using AxisVec = Eigen::Matrix<double, 2 + kNumLegs, 1>;
using AxisMat = Eigen::Matrix<double, 2 + kNumLegs, 2 + kNumLegs>;

// The measurement rows of one world axis over its states [p, v, p_foot[0..3]], as C(j, kMeasPlus[j]) = 1 and
// C(j, kMeasMinus[j]) = -1 (none if < 0): p - p_foot[leg] for each leg, then v for each leg, then (z only)
// p_foot[leg] for each leg.
constexpr int kAxisPosRows = kNumLegs;
constexpr int kAxisVelRows = kNumLegs;
constexpr int kAxisHeightRows = kNumLegs;
constexpr int kMeasPlus[] = {0, 0, 0, 0, 1, 1, 1, 1, 2, 3, 4, 5};
constexpr int kMeasMinus[] = {2, 3, 4, 5, -1, -1, -1, -1, -1, -1, -1, -1};
static_assert(sizeof(kMeasPlus) / sizeof(int) == kAxisPosRows + kAxisVelRows + kAxisHeightRows, "");

// P = A P A' + Q with A = I + dt e_p e_v' (one axis).
void predictCovariance(double dt, const AxisVec& q, AxisMat* P) {
  P->row(0) += dt * P->row(1);
  P->col(0) += dt * P->col(1);
  P->diagonal() += q;
}

// In place: the lower triangle of S becomes L with S = L L', and B becomes L^-1 B. (Eigen's LLT plus
// triangular solve cost twice as much at these sizes.)
template <int M, int N>
void choleskyForwardSolve(Eigen::Matrix<double, M, M>* S, Eigen::Matrix<double, M, N>* B) {
  Eigen::Matrix<double, M, M>& L = *S;
  for (int j = 0; j < M; ++j) {
    for (int k = 0; k < j; ++k) {
      double sum = L(j, k);
      for (int m = 0; m < k; ++m) sum -= L(j, m) * L(k, m);
      L(j, k) = sum / L(k, k);
    }
    double d = L(j, j);
    for (int m = 0; m < j; ++m) d -= L(j, m) * L(j, m);
    L(j, j) = std::sqrt(d);
    for (int m = 0; m < j; ++m) B->row(j) -= L(j, m) * B->row(m);
    B->row(j) /= L(j, j);
  }
}

// Kalman correction of K state columns that share the covariance P, with the first M rows of the
// measurement table, measurements y (M x K) and noise variances r. With S = C P C' + R = L L' and
// [W, z] = L^-1 [C P, y - C x]: x += P C' S^-1 (y - C x) = W' z and P -= P C' S^-1 C P = W' W.
template <int M, int K>
void correct(const Eigen::Matrix<double, M, K>& y, const Eigen::Matrix<double, M, 1>& r, AxisMat* P,
             Eigen::Ref<Eigen::Matrix<double, 2 + kNumLegs, K>> x) {
  constexpr int n = 2 + kNumLegs;
  Eigen::Matrix<double, M, n + K> rhs;
  for (int j = 0; j < M; ++j) {
    rhs.row(j).template head<n>() = P->row(kMeasPlus[j]);
    rhs.row(j).template tail<K>() = y.row(j) - x.row(kMeasPlus[j]);
    if (kMeasMinus[j] >= 0) {
      rhs.row(j).template head<n>() -= P->row(kMeasMinus[j]);
      rhs.row(j).template tail<K>() += x.row(kMeasMinus[j]);
    }
  }
  Eigen::Matrix<double, M, M> S;
  for (int j = 0; j < M; ++j) {
    S.col(j) = rhs.col(kMeasPlus[j]);
    if (kMeasMinus[j] >= 0) S.col(j) -= rhs.col(kMeasMinus[j]);
  }
  S.diagonal() += r;
  choleskyForwardSolve(&S, &rhs);
  const auto W = rhs.template leftCols<n>();
  x.noalias() += W.transpose().lazyProduct(rhs.template rightCols<K>());
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      (*P)(i, j) -= W.col(i).dot(W.col(j));
      (*P)(j, i) = (*P)(i, j);
    }
  }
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

void StateEstimator::accumulateStandingAccel(const LowState& state) {
  const Mat3 R = state.imu_quat.normalized().toRotationMatrix();
  accel_sum_ += state.accel - R.transpose() * Vec3(0.0, 0.0, params_.gravity);
  ++accel_samples_;
}

void StateEstimator::finishAccelCalibration() {
  if (accel_samples_ > 0) accel_bias_ = accel_sum_ / static_cast<double>(accel_samples_);
}

void StateEstimator::reset(const LowState& state, double initial_height) {
  accel_bias_.setZero();
  accel_world_.setZero();
  for (Vec3& v : leg_velocity_) v.setZero();
  accel_sum_.setZero();
  accel_samples_ = 0;
  fillSensorState(state);
  x_.setZero();
  x_(0, 2) = initial_height;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    x_.row(2 + leg) = (x_.row(0).transpose() + state_.R * state_.foot_pos_body[leg]).transpose();
  }
  AxisVec p0 = AxisVec::Constant(kInitialStdFoot * kInitialStdFoot);
  p0(0) = kInitialStdPosXy * kInitialStdPosXy;
  p0(1) = kInitialStdVel * kInitialStdVel;
  P_xy_ = p0.asDiagonal();
  p0(0) = kInitialStdHeight * kInitialStdHeight;
  P_z_ = p0.asDiagonal();
  state_.pos = x_.row(0).transpose();
  state_.vel = x_.row(1).transpose();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    state_.foot_pos_world[leg] = x_.row(2 + leg).transpose();
  }
}

Eigen::Matrix<double, 18, 1> StateEstimator::filterState() const {
  Eigen::Matrix<double, 18, 1> x;
  for (int i = 0; i < kAxisStates; ++i) x.segment<3>(3 * i) = x_.row(i).transpose();
  return x;
}

Eigen::Matrix<double, 18, 18> StateEstimator::covariance() const {
  Eigen::Matrix<double, 18, 18> P = Eigen::Matrix<double, 18, 18>::Zero();
  for (int i = 0; i < kAxisStates; ++i) {
    for (int j = 0; j < kAxisStates; ++j) {
      P(3 * i, 3 * j) = P_xy_(i, j);
      P(3 * i + 1, 3 * j + 1) = P_xy_(i, j);
      P(3 * i + 2, 3 * j + 2) = P_z_(i, j);
    }
  }
  return P;
}

const BodyState& StateEstimator::update(const LowState& state, const PerLeg<double>& contact_trust,
                                        const PerLeg<double>& ground_height, double dt) {
  // Orientation and angular velocity straight from the IMU, foot kinematics from the joint encoders.
  fillSensorState(state);
  const Mat3& R = state_.R;

  // Predict: the accelerometer reads the specific force, so gravity is added back in the world frame.
  const Vec3 a_world = R * (state.accel - accel_bias_) + Vec3(0.0, 0.0, -params_.gravity);
  accel_world_ = a_world;
  x_.row(0) += dt * x_.row(1);
  x_.row(1) += dt * a_world.transpose();
  // A stance foot's sphere rolls: its centre (the foot state) moves with omega_calf x (0, 0, radius).
  PerLeg<Vec3> rolling;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    rolling[leg] = footRollingVelocity(state, leg);
    x_.row(2 + leg) += dt * rolling[leg].transpose();
  }
  AxisVec q;
  q(0) = dt * kCheetahProcessScale * settings_.process_noise_pos;
  q(1) = dt * params_.gravity * kCheetahProcessScale * settings_.process_noise_vel;

  // Measurements from the leg kinematics. A foot's trust t in [0, 1] inflates its noises by
  // 1 + (1 - t) * swing_noise_scale (Cheetah's high_suspect_number) and blends an untrusted foot's
  // velocity/height measurements towards the current estimate, so a swing foot barely moves p and v.
  // Rows as in kMeasPlus/kMeasMinus; x and y share the noises r.
  constexpr int kXyRows = kAxisPosRows + kAxisVelRows;
  constexpr int kZRows = kXyRows + kAxisHeightRows;
  Eigen::Matrix<double, kXyRows, 2> y_xy;
  Eigen::Matrix<double, kZRows, 1> y_z;
  Eigen::Matrix<double, kZRows, 1> r;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double trust = std::min(1.0, std::max(0.0, contact_trust[leg]));
    const double inflate = 1.0 + (1.0 - trust) * settings_.swing_noise_scale;
    const Vec3& r_body = state_.foot_pos_body[leg];
    const Vec3& v_rel_body = state_.foot_vel_body[leg];
    const Vec3 p_rel = R * r_body;
    // A stance foot is a sphere rolling without slip: its contact point is still, so its centre moves
    // with omega_calf x (0, 0, radius). Hence v = -R (omega x r + J dq) + omega_calf x (0, 0, radius).
    // Ignoring the rolling under-estimates walking speed by ~10 % (radius x calf rotation rate).
    const Vec3 v_from_foot = -R * (state.gyro.cross(r_body) + v_rel_body) + rolling[leg];
    leg_velocity_[leg] = v_from_foot;
    const Vec3 v_meas = trust * v_from_foot + (1.0 - trust) * x_.row(1).transpose();
    y_xy.row(leg) = -p_rel.head<2>().transpose();
    y_z(leg) = -p_rel.z();
    y_xy.row(kAxisPosRows + leg) = v_meas.head<2>().transpose();
    y_z(kAxisPosRows + leg) = v_meas.z();
    // A stance foot's sphere centre sits one foot radius above the ground under it.
    y_z(kXyRows + leg) =
        trust * (ground_height[leg] + params_.foot_radius) + (1.0 - trust) * (x_(0, 2) + p_rel.z());

    q(2 + leg) = inflate * dt * settings_.process_noise_foot;
    r(leg) = inflate * settings_.sensor_noise_foot_pos;
    r(kAxisPosRows + leg) = inflate * settings_.sensor_noise_foot_vel;
    r(kXyRows + leg) = inflate * settings_.sensor_noise_foot_height;
  }
  predictCovariance(dt, q, &P_xy_);
  predictCovariance(dt, q, &P_z_);
  // A foot with no trust (in the air) is re-anchored at its kinematic position p + R r with the swing
  // noise: foot = p + R r + n. Left to the filter, its state followed the swinging foot through the
  // inflated measurement with a lag of ~22 ms (gain sqrt(q / r) per tick, and the inflation scales q and r
  // alike), about 2.7 cm at the swing's 1.2 m/s; the lag was then locked in by the stance and shifted p
  // back at every touchdown: the 120 s trot's estimate read 1.4 % slow although every stance foot's own
  // odometry read 0.1-0.8 % fast (docs/ARCHITECTURE.md, "The leg odometry's bias").
  const double swing_var = (1.0 + settings_.swing_noise_scale) * settings_.sensor_noise_foot_pos;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (contact_trust[leg] > 0.0) continue;
    const int f = 2 + leg;
    x_.row(f) = x_.row(0) + (R * state_.foot_pos_body[leg]).transpose();
    for (AxisMat* P : {&P_xy_, &P_z_}) {
      P->row(f) = P->row(0);
      P->col(f) = P->col(0);
      (*P)(f, f) += swing_var;
    }
  }

  // Correct.
  correct<kXyRows, 2>(y_xy, r.head<kXyRows>(), &P_xy_, x_.leftCols<2>());
  correct<kZRows, 1>(y_z, r, &P_z_, x_.rightCols<1>());

  state_.pos = x_.row(0).transpose();
  state_.vel = x_.row(1).transpose();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    state_.foot_pos_world[leg] = state_.pos + R * state_.foot_pos_body[leg];
  }
  return state_;
}

}  // namespace adaptive_locomanip
