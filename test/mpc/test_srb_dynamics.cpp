#include <gtest/gtest.h>

#include <cmath>

#include "adaptive_locomanip/common/Rotation.h"
#include "adaptive_locomanip/mpc/SrbDynamics.h"

using namespace adaptive_locomanip;

namespace {

constexpr double kG = 9.81;

SrbModelParams a1Model() {
  SrbModelParams m;
  m.mass = 12.45;
  m.inertia_body = Eigen::Vector3d(0.0168, 0.0565, 0.064).asDiagonal();
  return m;
}

PerLeg<Vec3> feet() {
  return {Vec3(0.18, -0.13, -0.3), Vec3(0.19, 0.14, -0.29), Vec3(-0.17, -0.12, -0.31), Vec3(-0.2, 0.13, -0.3)};
}

Vec12 someForces() {
  Vec12 u;
  u << 5, -3, 40, -4, 2, 35, 3, 1, 30, -2, -1, 25;
  return u;
}

// RK4 of x_dot = A x + B u with constant u.
VecX rk4(const MatX& A, const MatX& B, const VecX& x0, const VecX& u, double T, int steps) {
  VecX x = x0;
  const double h = T / steps;
  auto f = [&](const VecX& s) -> VecX { return A * s + B * u; };
  for (int i = 0; i < steps; ++i) {
    const VecX k1 = f(x);
    const VecX k2 = f(x + 0.5 * h * k1);
    const VecX k3 = f(x + 0.5 * h * k2);
    const VecX k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

VecX initialState(int nx) {
  VecX x = VecX::Zero(nx);
  x.head(13) << 0.1, -0.2, 0.3, 0.02, -0.03, 0.7, 0.4, 0.1, -0.05, 0.2, -0.1, 0.3, kG;
  return x;
}

}  // namespace

TEST(SrbDynamicsTest, ZohDoubleIntegrator) {
  MatX A(2, 2), B(2, 1), Ad, Bd;
  A << 0, 1, 0, 0;
  B << 0, 1;
  const double dt = 0.1;
  zohDiscretize(A, B, dt, &Ad, &Bd);
  MatX Ad_expected(2, 2), Bd_expected(2, 1);
  Ad_expected << 1, dt, 0, 1;
  Bd_expected << dt * dt / 2, dt;
  EXPECT_LT((Ad - Ad_expected).norm(), 1e-12);
  EXPECT_LT((Bd - Bd_expected).norm(), 1e-12);
}

TEST(SrbDynamicsTest, ZohScalarDecay) {
  // x_dot = -a x + u: Ad = e^{-a dt}, Bd = (1 - e^{-a dt}) / a.
  MatX A(1, 1), B(1, 1), Ad, Bd;
  const double a = 2.0, dt = 0.3;
  A << -a;
  B << 1;
  zohDiscretize(A, B, dt, &Ad, &Bd);
  EXPECT_NEAR(Ad(0, 0), std::exp(-a * dt), 1e-12);
  EXPECT_NEAR(Bd(0, 0), (1 - std::exp(-a * dt)) / a, 1e-12);
}

TEST(SrbDynamicsTest, ContinuousStructure) {
  const SrbModelParams model = a1Model();
  const double yaw = 0.7;
  MatX A, B;
  srbContinuousDynamics(model, yaw, feet(), kUnifiedStates, &A, &B);
  ASSERT_EQ(A.rows(), 16);
  ASSERT_EQ(A.cols(), 16);
  ASSERT_EQ(B.rows(), 16);
  ASSERT_EQ(B.cols(), 12);
  // p_dot = v
  EXPECT_TRUE(A.block(0, 6, 3, 3).isIdentity());
  // Theta_dot = Rz' omega: for omega = yaw-rate only, Theta_dot = (0, 0, r); for omega along the
  // heading x axis (world (cos, sin, 0)), Theta_dot = roll rate.
  const Mat3 T = A.block(3, 9, 3, 3);
  EXPECT_LT((T * Vec3(0, 0, 1) - Vec3(0, 0, 1)).norm(), 1e-12);
  EXPECT_LT((T * Vec3(std::cos(yaw), std::sin(yaw), 0) - Vec3(1, 0, 0)).norm(), 1e-12);
  // gravity and the manipulation force
  EXPECT_DOUBLE_EQ(A(8, 12), -1.0);
  EXPECT_TRUE((-A.block(6, 13, 3, 3)).isIdentity());
  // nothing drives omega, |g| or F_b/m
  EXPECT_TRUE(A.bottomRows(7).isZero());
  EXPECT_TRUE(A.middleRows(9, 3).isZero());
  EXPECT_TRUE(B.bottomRows(4).isZero());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_LT((B.block(6, 3 * leg, 3, 3) - Mat3::Identity() / model.mass).norm(), 1e-15);
  }
  EXPECT_TRUE(B.topRows(6).isZero());
}

TEST(SrbDynamicsTest, AngularBlockIsInverseWorldInertiaTimesCross) {
  const SrbModelParams model = a1Model();
  const double yaw = -1.1;
  const PerLeg<Vec3> r = feet();
  MatX A, B;
  srbContinuousDynamics(model, yaw, r, kSrbStates, &A, &B);
  const double c = std::cos(yaw), s = std::sin(yaw);
  Mat3 Rz;
  Rz << c, -s, 0, s, c, 0, 0, 0, 1;
  const Mat3 I_world = Rz * model.inertia_body * Rz.transpose();
  const Vec12 u = someForces();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 f = u.segment<3>(3 * leg);
    const Vec3 torque = r[leg].cross(f);  // independent of skew()
    const Vec3 expected = I_world.ldlt().solve(torque);
    EXPECT_LT((B.block(9, 3 * leg, 3, 3) * f - expected).norm(), 1e-10 * (1 + expected.norm()));
  }
}

TEST(SrbDynamicsTest, StandingGivesZeroAcceleration) {
  const SrbModelParams model = a1Model();
  // Symmetric feet under the CoM, equal vertical forces summing to m g: no linear or angular acceleration.
  const PerLeg<Vec3> r = {Vec3(0.18, -0.13, -0.3), Vec3(0.18, 0.13, -0.3), Vec3(-0.18, -0.13, -0.3),
                          Vec3(-0.18, 0.13, -0.3)};
  for (int nx : {kSrbStates, kUnifiedStates}) {
    MatX A, B;
    srbContinuousDynamics(model, 0.3, r, nx, &A, &B);
    VecX x = VecX::Zero(nx);
    x[2] = 0.3;
    x[12] = kG;
    VecX u = VecX::Zero(12);
    for (int leg = 0; leg < kNumLegs; ++leg) u[3 * leg + 2] = model.mass * kG / 4;
    const VecX xdot = A * x + B * u;
    EXPECT_LT(xdot.segment(6, 6).norm(), 1e-12) << "nx " << nx;
  }
}

TEST(SrbDynamicsTest, ZohMatchesRk4For13And16States) {
  const SrbModelParams model = a1Model();
  const double dt = 0.04;
  for (int nx : {kSrbStates, kUnifiedStates}) {
    MatX A, B, Ad, Bd;
    srbContinuousDynamics(model, 0.7, feet(), nx, &A, &B);
    zohDiscretize(A, B, dt, &Ad, &Bd);
    VecX x0 = initialState(nx);
    if (nx == kUnifiedStates) x0.tail(3) = Vec3(30, -10, 5) / model.mass;
    const VecX u = someForces();
    const VecX expected = rk4(A, B, x0, u, dt, 1000);
    const VecX predicted = Ad * x0 + Bd * u;
    EXPECT_LT((predicted - expected).norm(), 1e-10) << "nx " << nx;
    if (nx == kUnifiedStates) {
      // F_b/m is constant, and it decelerates the robot along +x: delta v = -F_b/m dt on top of the rest.
      EXPECT_LT((predicted.tail(3) - x0.tail(3)).norm(), 1e-15);
    }
  }
}

TEST(SrbDynamicsTest, UnifiedWithZeroForceReproducesBaseline) {
  const SrbModelParams model = a1Model();
  MatX A13, B13, Ad13, Bd13, A16, B16, Ad16, Bd16;
  srbContinuousDynamics(model, -0.4, feet(), kSrbStates, &A13, &B13);
  srbContinuousDynamics(model, -0.4, feet(), kUnifiedStates, &A16, &B16);
  zohDiscretize(A13, B13, 0.04, &Ad13, &Bd13);
  zohDiscretize(A16, B16, 0.04, &Ad16, &Bd16);
  const VecX x13 = initialState(kSrbStates);
  VecX x16 = VecX::Zero(kUnifiedStates);
  x16.head(13) = x13;
  const VecX u = someForces();
  const VecX y13 = Ad13 * x13 + Bd13 * u;
  const VecX y16 = Ad16 * x16 + Bd16 * u;
  EXPECT_LT((y16.head(13) - y13).norm(), 1e-12);
  EXPECT_LT((Ad16.topLeftCorner(13, 13) - Ad13).norm(), 1e-12);
  EXPECT_LT((Bd16.topRows(13) - Bd13).norm(), 1e-12);
}

TEST(SrbDynamicsTest, ManipulationForceEffectHandDerived) {
  // Only F_b acting (no GRF, no gravity): v(dt) = -F_b/m dt, p(dt) = -F_b/m dt^2 / 2.
  const SrbModelParams model = a1Model();
  MatX A, B, Ad, Bd;
  srbContinuousDynamics(model, 0.0, feet(), kUnifiedStates, &A, &B);
  const double dt = 0.04;
  zohDiscretize(A, B, dt, &Ad, &Bd);
  VecX x = VecX::Zero(kUnifiedStates);
  const Vec3 fb(30, 0, -12);
  x.tail(3) = fb / model.mass;
  const VecX y = Ad * x;
  EXPECT_LT((y.segment(6, 3) + fb / model.mass * dt).norm(), 1e-12);
  EXPECT_LT((y.head(3) + fb / model.mass * dt * dt / 2).norm(), 1e-12);
}

TEST(SrbDynamicsTest, ZohWithWorkspaceMatchesMatrixExponential) {
  ZohWorkspace work;
  MatX A, B, Ad, Bd, Ad_ref, Bd_ref;
  // The SRB models (A nilpotent: the series ends by itself), with the workspace reused across sizes.
  for (int nx : {kSrbStates, kUnifiedStates, kSrbStates}) {
    for (double yaw : {0.0, 0.7, -2.9}) {
      srbContinuousDynamics(a1Model(), yaw, feet(), nx, &A, &B);
      for (double dt : {0.04, 0.5}) {
        zohDiscretize(A, B, dt, &Ad_ref, &Bd_ref);
        zohDiscretize(A, B, dt, &Ad, &Bd, &work);
        EXPECT_LT((Ad - Ad_ref).norm(), 1e-13 * Ad_ref.norm()) << nx << " " << yaw << " " << dt;
        EXPECT_LT((Bd - Bd_ref).norm(), 1e-13 * Bd_ref.norm()) << nx << " " << yaw << " " << dt;
      }
    }
  }
  // A general A (not nilpotent): scaling and squaring, with and without squarings.
  A = MatX(3, 3);
  A << -0.5, 1.0, 0.2,  //
      -2.0, -0.3, 0.0,  //
      0.4, 0.1, -1.0;
  B = MatX(3, 2);
  B << 1.0, 0.0,  //
      0.5, -1.0,  //
      0.0, 2.0;
  for (double dt : {0.01, 0.3, 4.0}) {
    zohDiscretize(A, B, dt, &Ad_ref, &Bd_ref);
    zohDiscretize(A, B, dt, &Ad, &Bd, &work);
    EXPECT_LT((Ad - Ad_ref).norm(), 1e-12 * Ad_ref.norm()) << dt;
    EXPECT_LT((Bd - Bd_ref).norm(), 1e-12 * Bd_ref.norm()) << dt;
  }
  // x_dot = -a x + u.
  MatX a(1, 1), b(1, 1);
  a << -2.0;
  b << 1.0;
  zohDiscretize(a, b, 0.3, &Ad, &Bd, &work);
  EXPECT_NEAR(Ad(0, 0), std::exp(-0.6), 1e-14);
  EXPECT_NEAR(Bd(0, 0), (1 - std::exp(-0.6)) / 2.0, 1e-14);
}
