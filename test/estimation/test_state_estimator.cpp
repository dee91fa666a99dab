#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/Rotation.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/estimation/StateEstimator.h"

// Counts heap allocations while g_count_mallocs is set (glibc: the executable's malloc interposes).
extern "C" void* __libc_malloc(std::size_t size);
namespace {
bool g_count_mallocs = false;
int g_malloc_count = 0;
}  // namespace
extern "C" void* malloc(std::size_t size) {
  if (g_count_mallocs) ++g_malloc_count;
  return __libc_malloc(size);
}

using namespace adaptive_locomanip;

namespace {

constexpr double kDt = 1e-3;  // 1 kHz, as the controller runs
const PerLeg<double> kFlatGround{{0.0, 0.0, 0.0, 0.0}};  // ground height under each foot

Quat quatFromRpy(double roll, double pitch, double yaw) {
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

class StateEstimatorTest : public ::testing::Test {
 protected:
  // The synthetic motions below keep the foot centres fixed in the world, which is only physical for
  // point feet (a sphere foot rolls, and the estimator accounts for that): use foot radius 0.
  RobotParams params_ = pointFeet(RobotParams::load(test::sourcePath("config/a1.yaml")));
  LegKinematics kin_{params_};
  static RobotParams pointFeet(RobotParams p) {
    p.foot_radius = 0.0;
    return p;
  }
  EstimatorSettings settings_ = EstimatorSettings::load(
      yaml::child(yaml::loadFile(test::sourcePath("config/controller.yaml")), "", "estimator"), "estimator");

  // Foot under the thigh joint, on flat ground (sphere centre one radius up), for a trunk at the origin.
  Vec3 nominalFootWorld(int leg, const Quat& quat) const {
    Vec3 p = params_.hipPosition(leg) + Vec3(0.0, legSideY(leg) * params_.thigh_offset_y, 0.0);
    p = quat * p;
    p.z() = params_.foot_radius;
    return p;
  }

  // Joint angles putting each foot at feet_world for a trunk pose (p, quat).
  Vec12 jointsFor(const Vec3& p, const Quat& quat, const PerLeg<Vec3>& feet_world) const {
    Vec12 q;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      Vec3 ql;
      EXPECT_TRUE(kin_.inverseKinematics(leg, quat.inverse() * (feet_world[leg] - p), &ql)) << "leg " << leg;
      q.segment<3>(3 * leg) = ql;
    }
    return q;
  }

  // Sensor reading of a trunk translating at constant velocity `vel` from p0 (fixed orientation, at rest
  // in the accelerometer: specific force = +g up, rotated into the body), feet fixed in the world.
  LowState translatingState(double t, const Vec3& p0, const Vec3& vel, const Quat& quat,
                            const PerLeg<Vec3>& feet_world) const {
    LowState s;
    s.time = t;
    s.imu_quat = quat;
    s.accel = quat.inverse() * Vec3(0.0, 0.0, params_.gravity);
    s.q = jointsFor(p0 + t * vel, quat, feet_world);
    s.dq = (jointsFor(p0 + (t + kDt) * vel, quat, feet_world) - jointsFor(p0 + (t - kDt) * vel, quat, feet_world)) /
           (2.0 * kDt);
    return s;
  }
};

// FR swinging through an arbitrary joint motion.
Vec3 swingJoints(const Vec3& stand, double t) {
  return stand + Vec3(0.2 * std::sin(2.0 * M_PI * 3.0 * t), 0.4 * std::sin(2.0 * M_PI * 2.0 * t + 1.0),
                      0.5 * std::sin(2.0 * M_PI * 2.5 * t));
}

using StateVec = Eigen::Matrix<double, 18, 1>;
using StateMat = Eigen::Matrix<double, 18, 18>;

// The estimator's Kalman filter written out densely: 18 states [p, v, p_foot(4 x 3)], 28 measurements
// [p - p_foot (4 x 3), v (4 x 3), p_foot z (4)], full matrix products and a 28 x 28 Cholesky solve.
// The sensor-derived fields (R, foot kinematics) come from the estimator's BodyState of the same reading.
class DenseReferenceFilter {
 public:
  using MeasVec = Eigen::Matrix<double, 28, 1>;
  using MeasMat = Eigen::Matrix<double, 28, 28>;

  DenseReferenceFilter(const EstimatorSettings& settings, const RobotParams& params, const StateVec& x0,
                       const StateMat& P0)
      : x(x0), P(P0), settings_(settings), params_(params) {
    C_.setZero();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int f = 6 + 3 * leg;
      C_.block<3, 3>(3 * leg, 0) = Mat3::Identity();
      C_.block<3, 3>(3 * leg, f) = -Mat3::Identity();
      C_.block<3, 3>(12 + 3 * leg, 3) = Mat3::Identity();
      C_(24 + leg, f + 2) = 1.0;
    }
  }

  void update(const LowState& s, const BodyState& b, const PerLeg<double>& contact_trust,
              const PerLeg<double>& ground, double dt) {
    const Mat3& R = b.R;
    StateMat A = StateMat::Identity();
    A.block<3, 3>(0, 3) = dt * Mat3::Identity();
    StateVec u = StateVec::Zero();
    u.segment<3>(3) = dt * (R * s.accel - Vec3(0.0, 0.0, params_.gravity));
    PerLeg<Vec3> rolling;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 q = LegKinematics::legJoints(s.q, leg);
      const Vec3 dq = LegKinematics::legJoints(s.dq, leg);
      const Vec3 calf_axis = Eigen::AngleAxisd(q[0], Vec3::UnitX()) * Vec3::UnitY();
      const Vec3 omega_calf = dq[0] * Vec3::UnitX() + (dq[1] + dq[2]) * calf_axis;
      rolling[leg] = (R * (s.gyro + omega_calf)).cross(Vec3(0.0, 0.0, params_.foot_radius));
      u.segment<3>(6 + 3 * leg) = dt * rolling[leg];
    }
    x = A * x + u;
    StateVec q_diag;
    q_diag.head<3>().setConstant(dt * settings_.process_noise_pos / 20.0);
    q_diag.segment<3>(3).setConstant(dt * params_.gravity * settings_.process_noise_vel / 20.0);
    MeasVec y;
    MeasVec r_diag;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double trust = std::min(1.0, std::max(0.0, contact_trust[leg]));
      const double inflate = 1.0 + (1.0 - trust) * settings_.swing_noise_scale;
      const Vec3 p_rel = R * b.foot_pos_body[leg];
      const Vec3 v_foot = -R * (s.gyro.cross(b.foot_pos_body[leg]) + b.foot_vel_body[leg]) + rolling[leg];
      y.segment<3>(3 * leg) = -p_rel;
      y.segment<3>(12 + 3 * leg) = trust * v_foot + (1.0 - trust) * x.segment<3>(3);
      y(24 + leg) = trust * (ground[leg] + params_.foot_radius) + (1.0 - trust) * (x(2) + p_rel.z());
      q_diag.segment<3>(6 + 3 * leg).setConstant(inflate * dt * settings_.process_noise_foot);
      r_diag.segment<3>(3 * leg).setConstant(inflate * settings_.sensor_noise_foot_pos);
      r_diag.segment<3>(12 + 3 * leg).setConstant(inflate * settings_.sensor_noise_foot_vel);
      r_diag(24 + leg) = inflate * settings_.sensor_noise_foot_height;
    }
    P = A * P * A.transpose() + StateMat(q_diag.asDiagonal());
    // An untrusted foot is re-anchored: p_foot = p + R r + n, n with the swing's position noise.
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (contact_trust[leg] > 0.0) continue;
      const int f = 6 + 3 * leg;
      x.segment<3>(f) = x.head<3>() + R * b.foot_pos_body[leg];
      P.middleRows<3>(f) = P.topRows<3>();
      P.middleCols<3>(f) = P.leftCols<3>();
      P.block<3, 3>(f, f) += (1.0 + settings_.swing_noise_scale) * settings_.sensor_noise_foot_pos * Mat3::Identity();
    }
    const MeasMat S = C_ * P * C_.transpose() + MeasMat(r_diag.asDiagonal());
    const Eigen::Matrix<double, 18, 28> K = P * C_.transpose() * S.llt().solve(MeasMat::Identity());
    x += K * (y - C_ * x);
    P = (StateMat::Identity() - K * C_) * P;
  }

  StateVec x;
  StateMat P;

 private:
  EstimatorSettings settings_;
  RobotParams params_;
  Eigen::Matrix<double, 28, 18> C_;
};

}  // namespace

TEST_F(StateEstimatorTest, UpdateMatchesDenseReferenceFilter) {
  // Sphere feet, so the rolling terms take part.
  const RobotParams params = RobotParams::load(test::sourcePath("config/a1.yaml"));
  ASSERT_GT(params.foot_radius, 0.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto randomVec3 = [&](double scale) { return Vec3(scale * unit(rng), scale * unit(rng), scale * unit(rng)); };
  const auto randomReading = [&]() {
    LowState s;
    const Vec3 rpy = randomVec3(0.3);
    s.imu_quat = quatFromRpy(rpy.x(), rpy.y(), 3.0 * rpy.z());
    s.gyro = randomVec3(1.0);
    s.accel = s.imu_quat.inverse() * Vec3(0.0, 0.0, params.gravity) + randomVec3(2.0);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      s.q.segment<3>(3 * leg) = params.stand_pose + randomVec3(0.3);
      s.dq.segment<3>(3 * leg) = randomVec3(5.0);
    }
    return s;
  };
  // Out-of-range trusts are clamped; exact 0 and 1 are the common cases.
  const std::vector<double> trust_values = {0.0, 1.0, 0.0, 1.0, 0.3, 0.9, -0.5, 1.5};

  StateEstimator est(settings_, params);
  est.reset(randomReading(), 0.28);
  DenseReferenceFilter ref(settings_, params, est.filterState(), est.covariance());
  double worst_x = 0.0;
  double worst_P = 0.0;
  for (int k = 0; k < 400; ++k) {
    const LowState s = randomReading();
    PerLeg<double> trust;
    for (double& t : trust) t = trust_values[static_cast<std::size_t>(rng() % trust_values.size())];
    const double dt = kDt * (1.0 + 0.5 * unit(rng));
    PerLeg<double> ground;
    for (double& g : ground) g = 0.2 * unit(rng);
    const BodyState& b = est.update(s, trust, ground, dt);
    ref.update(s, b, trust, ground, dt);
    const StateVec x = est.filterState();
    const StateMat P = est.covariance();
    const double err_x = (x - ref.x).cwiseAbs().maxCoeff() / std::max(1.0, ref.x.cwiseAbs().maxCoeff());
    const double err_P = (P - ref.P).cwiseAbs().maxCoeff() / ref.P.cwiseAbs().maxCoeff();
    ASSERT_LT(err_x, 1e-9) << "step " << k;
    ASSERT_LT(err_P, 1e-9) << "step " << k;
    ASSERT_EQ(P, P.transpose()) << "step " << k;
    EXPECT_LT((b.pos - x.head<3>()).norm(), 1e-15);
    EXPECT_LT((b.vel - x.segment<3>(3)).norm(), 1e-15);
    worst_x = std::max(worst_x, err_x);
    worst_P = std::max(worst_P, err_P);
  }
  std::printf("dense reference: max relative difference x %.2e, P %.2e\n", worst_x, worst_P);
}

TEST_F(StateEstimatorTest, StandingStillConvergesToRestAndTrueHeight) {
  const double height = 0.3;
  const Vec3 p(0.0, 0.0, height);
  PerLeg<Vec3> feet;
  for (int leg = 0; leg < kNumLegs; ++leg) feet[leg] = nominalFootWorld(leg, Quat::Identity());
  const LowState s = translatingState(0.0, p, Vec3::Zero(), Quat::Identity(), feet);
  const PerLeg<double> stance{{1.0, 1.0, 1.0, 1.0}};
  for (const double h0 : {0.3, 0.27}) {
    StateEstimator est(settings_, params_);
    est.reset(s, h0);
    EXPECT_NEAR(est.state().pos.z(), h0, 1e-12);
    EXPECT_EQ(est.state().vel, Vec3::Zero());
    for (int k = 0; k < 1000; ++k) est.update(s, stance, kFlatGround, kDt);
    const BodyState& b = est.state();
    EXPECT_LT(b.vel.norm(), 1e-3) << "reset height " << h0;
    EXPECT_NEAR(b.pos.z(), height, 5e-3) << "reset height " << h0;
    EXPECT_LT(b.pos.head<2>().norm(), 1e-3);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_NEAR(b.foot_pos_world[leg].z(), params_.foot_radius, 5e-3);
      EXPECT_LT((b.foot_pos_world[leg] - b.pos - b.foot_pos_body[leg]).norm(), 1e-12);
      EXPECT_LT(b.foot_vel_body[leg].norm(), 1e-9);
    }
    std::printf("reset %.2f: z = %.5f |v| = %.2e\n", h0, b.pos.z(), b.vel.norm());
  }
}

// On a 12 deg slope rising along x (the feet on it, the trunk pitched with it), given the ground heights
// under the feet, the filter converges to the true trunk height: nothing in it assumes z = 0 ground.
TEST_F(StateEstimatorTest, StandingOnASlopeConvergesToTrueHeight) {
  const double slope = 12.0 * M_PI / 180.0;
  const double height = 0.3;  // trunk above the ground under it
  const Quat quat = quatFromRpy(0.0, -slope, 0.0);
  const Vec3 p(0.0, 0.0, height);
  PerLeg<Vec3> feet;
  PerLeg<double> ground;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 hip = params_.hipPosition(leg) + Vec3(0.0, legSideY(leg) * params_.thigh_offset_y, 0.0);
    feet[leg] = Vec3(hip.x(), hip.y(), std::tan(slope) * hip.x());  // on the slope through (0, 0, 0)
    ground[leg] = feet[leg].z();
  }
  const LowState s = translatingState(0.0, p, Vec3::Zero(), quat, feet);
  const PerLeg<double> stance{{1.0, 1.0, 1.0, 1.0}};
  StateEstimator est(settings_, params_);
  est.reset(s, 0.27);
  for (int k = 0; k < 1000; ++k) est.update(s, stance, ground, kDt);
  const BodyState& b = est.state();
  EXPECT_NEAR(b.pos.z(), height, 5e-3);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_NEAR(b.foot_pos_world[leg].z(), feet[leg].z(), 5e-3) << leg;
  // The old flat-ground measurement (every foot at z = 0) would put the trunk between the feet's heights
  // and tilt the fitted plane: here the front and rear feet are 7.7 cm apart in height.
  EXPECT_GT(b.foot_pos_world[FR].z() - b.foot_pos_world[RR].z(), 0.07);
  std::printf("slope: z = %.5f, front-rear foot rise %.4f m\n", b.pos.z(),
              b.foot_pos_world[FR].z() - b.foot_pos_world[RR].z());
}

TEST_F(StateEstimatorTest, TranslatingTrunkVelocityConverges) {
  const Vec3 vel(0.3, 0.0, 0.0);
  const PerLeg<double> stance{{1.0, 1.0, 1.0, 1.0}};
  // Also yawed and pitched, where R versus R' mistakes would show.
  for (const Quat& quat : {Quat::Identity(), quatFromRpy(0.05, 0.1, 0.6)}) {
    const Vec3 p0(0.0, 0.0, 0.3);
    PerLeg<Vec3> feet;
    for (int leg = 0; leg < kNumLegs; ++leg) feet[leg] = p0 + nominalFootWorld(leg, quat) + Vec3(0.075, 0.0, -p0.z());
    StateEstimator est(settings_, params_);
    est.reset(translatingState(0.0, p0, vel, quat, feet), p0.z());
    double t = 0.0;
    for (int k = 1; k <= 500; ++k) {
      t = k * kDt;
      est.update(translatingState(t, p0, vel, quat, feet), stance, kFlatGround, kDt);
    }
    const BodyState& b = est.state();
    EXPECT_LT((b.vel - vel).norm(), 0.01);
    EXPECT_LT((b.pos - (p0 + t * vel)).norm(), 0.01);
    std::printf("translating: |v err| = %.2e m/s, |p err| = %.2e m\n", (b.vel - vel).norm(),
                (b.pos - (p0 + t * vel)).norm());
  }
}

TEST_F(StateEstimatorTest, OrientationReportedExactlyFromImu) {
  const Quat quat = quatFromRpy(-0.1, 0.25, 0.8);
  PerLeg<Vec3> feet;
  const Vec3 p(0.0, 0.0, 0.3);
  for (int leg = 0; leg < kNumLegs; ++leg) feet[leg] = p + nominalFootWorld(leg, Quat::Identity()) - Vec3(0, 0, 0.3);
  LowState s = translatingState(0.0, p, Vec3::Zero(), quat, feet);
  s.gyro = Vec3(0.3, -0.2, 0.5);
  s.dq.setConstant(0.1);
  StateEstimator est(settings_, params_);
  est.reset(s, 0.3);
  const BodyState& b = est.update(s, PerLeg<double>{{1.0, 1.0, 1.0, 1.0}}, kFlatGround, kDt);
  EXPECT_LT((b.R - quat.toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT(std::fabs(std::fabs(b.quat.dot(quat)) - 1.0), 1e-15);
  EXPECT_NEAR(b.rpy.x(), -0.1, 1e-12);
  EXPECT_NEAR(b.rpy.y(), 0.25, 1e-12);
  EXPECT_NEAR(b.rpy.z(), 0.8, 1e-12);
  EXPECT_LT((b.omega_body - s.gyro).norm(), 1e-15);
  EXPECT_LT((b.omega_world - quat.toRotationMatrix() * s.gyro).norm(), 1e-15);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q = LegKinematics::legJoints(s.q, leg);
    EXPECT_LT((b.foot_pos_body[leg] - kin_.footPosition(leg, q)).norm(), 1e-15);
    EXPECT_LT((b.foot_vel_body[leg] - kin_.footJacobian(leg, q) * LegKinematics::legJoints(s.dq, leg)).norm(), 1e-15);
    EXPECT_LT((b.foot_pos_world[leg] - (b.pos + b.R * b.foot_pos_body[leg])).norm(), 1e-15);
  }
  // A non-unit quaternion is normalised.
  LowState scaled = s;
  scaled.imu_quat.coeffs() *= 2.0;
  EXPECT_LT((est.update(scaled, PerLeg<double>{{1.0, 1.0, 1.0, 1.0}}, kFlatGround, kDt).R - quat.toRotationMatrix()).norm(), 1e-14);
}

TEST_F(StateEstimatorTest, UntrustedSwingLegDoesNotDisturbVelocity) {
  const Vec3 vel(0.3, 0.0, 0.0);
  const Vec3 p0(0.0, 0.0, 0.3);
  PerLeg<Vec3> feet;
  for (int leg = 0; leg < kNumLegs; ++leg) feet[leg] = nominalFootWorld(leg, Quat::Identity()) + Vec3(0.075, 0.0, 0.0);
  const auto sensed = [&](double t) {
    LowState s = translatingState(t, p0, vel, Quat::Identity(), feet);
    s.q.segment<3>(3 * FR) = swingJoints(params_.stand_pose, t);
    s.dq.segment<3>(3 * FR) =
        (swingJoints(params_.stand_pose, t + kDt) - swingJoints(params_.stand_pose, t - kDt)) / (2.0 * kDt);
    return s;
  };
  const auto maxVelocityError = [&](double fr_trust) {
    StateEstimator est(settings_, params_);
    est.reset(sensed(0.0), p0.z());
    double worst = 0.0;
    for (int k = 1; k <= 500; ++k) {
      est.update(sensed(k * kDt), PerLeg<double>{{fr_trust, 1.0, 1.0, 1.0}}, kFlatGround, kDt);
      if (k >= 400) worst = std::max(worst, (est.state().vel - vel).norm());
    }
    return worst;
  };
  const double untrusted = maxVelocityError(0.0);
  const double trusted = maxVelocityError(1.0);
  std::printf("swing FR: max |v err| over 0.4-0.5 s = %.2e (trust 0), %.2e (trust 1)\n", untrusted, trusted);
  EXPECT_LT(untrusted, 0.02);
  // The test would notice if the swing leg were believed.
  EXPECT_GT(trusted, 0.02);
}

TEST_F(StateEstimatorTest, UpdateDoesNotAllocate) {
  PerLeg<Vec3> feet;
  for (int leg = 0; leg < kNumLegs; ++leg) feet[leg] = nominalFootWorld(leg, Quat::Identity());
  const LowState s = translatingState(0.0, Vec3(0, 0, 0.3), Vec3::Zero(), Quat::Identity(), feet);
  StateEstimator est(settings_, params_);
  est.reset(s, 0.3);
  const PerLeg<double> trust{{1.0, 0.0, 0.5, 1.0}};
  g_malloc_count = 0;
  g_count_mallocs = true;
  for (int k = 0; k < 10; ++k) est.update(s, trust, kFlatGround, kDt);
  g_count_mallocs = false;
  EXPECT_EQ(g_malloc_count, 0);
}

TEST_F(StateEstimatorTest, SettingsLoadRejectsBadValues) {
  const YAML::Node node = yaml::child(yaml::loadFile(test::sourcePath("config/controller.yaml")), "", "estimator");
  EXPECT_DOUBLE_EQ(settings_.sensor_noise_foot_vel, node["sensor_noise_foot_vel"].as<double>());
  EXPECT_DOUBLE_EQ(settings_.swing_noise_scale, node["swing_noise_scale"].as<double>());
  for (const std::string key : {"process_noise_pos", "sensor_noise_foot_height", "swing_noise_scale"}) {
    for (const bool remove : {true, false}) {
      YAML::Node n = YAML::Clone(node);
      if (remove) {
        n.remove(key);
      } else {
        n[key] = -1.0;
      }
      try {
        EstimatorSettings::load(n, "estimator");
        ADD_FAILURE() << "no ConfigError for " << key;
      } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("estimator." + key), std::string::npos) << e.what();
      }
    }
  }
}
