#include "adaptive_locomanip/mpc/SrbDynamics.h"

#include <cmath>
#include <stdexcept>

#include <unsupported/Eigen/MatrixFunctions>

#include "adaptive_locomanip/common/Rotation.h"

namespace adaptive_locomanip {

namespace {
constexpr int kForceInputs = 3 * kNumLegs;
// Offsets of the state blocks (paper order).
constexpr int kPos = 0;
constexpr int kTheta = 3;
constexpr int kVel = 6;
constexpr int kOmega = 9;
constexpr int kGravity = 12;
constexpr int kManipulation = 13;
// Scaled series: ||[A B] dt / 2^s||_inf <= 1/2, so 16 terms leave < 1e-19.
constexpr int kTaylorTerms = 16;

// Phi = sum_{k<=terms} (A t)^k / k!, Gamma = sum_{k<terms} (A t)^k / (k+1)! B t. True when a term of Phi's
// series vanished exactly (A nilpotent): then both sums are the exact, infinite series.
bool zohSeries(const MatX& A, const MatX& B, double t, int terms, MatX* Phi, MatX* Gamma, ZohWorkspace* w) {
  Phi->setIdentity(A.rows(), A.cols());
  *Gamma = B * t;
  w->term = A * t;  // (A t)^k / k!
  for (int k = 1; k <= terms; ++k) {
    if (k > 1) {
      w->product.noalias() = (t / k) * w->term * A;
      w->term.swap(w->product);
    }
    if (w->term.isZero(0.0)) return true;
    *Phi += w->term;
    if (k < terms) Gamma->noalias() += (t / (k + 1)) * w->term * B;
  }
  return false;
}
}  // namespace

void srbContinuousDynamics(const SrbModelParams& model, double yaw, const PerLeg<Vec3>& foot_rel_world,
                           int nx, MatX* A, MatX* B) {
  if (nx != kSrbStates && nx != kUnifiedStates) {
    throw std::invalid_argument("srbContinuousDynamics: nx must be 13 or 16");
  }
  A->setZero(nx, nx);
  B->setZero(nx, kForceInputs);
  const Mat3 Rz = rotationZ(yaw);

  A->block<3, 3>(kPos, kVel).setIdentity();
  // Di Carlo 2018 (and the paper) print Theta_dot = R_z(psi) omega; the small-angle map from the world
  // angular velocity to ZYX Euler rates is the transpose (omega expressed in the yaw frame), as in
  // Cheetah-Software's convex MPC.
  A->block<3, 3>(kTheta, kOmega) = Rz.transpose();
  A->coeffRef(kVel + 2, kGravity) = -1.0;  // p_dot_dot_z gets -|g|
  if (nx == kUnifiedStates) {
    // The robot feels -F_b (F_r = -F_b): p_dot_dot = ... - F_b/m.
    A->block<3, 3>(kVel, kManipulation) = -Mat3::Identity();
  }

  const Mat3 I_world = Rz * model.inertia_body * Rz.transpose();
  const Mat3 I_world_inv = I_world.inverse();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    B->block<3, 3>(kVel, 3 * leg) = Mat3::Identity() / model.mass;
    B->block<3, 3>(kOmega, 3 * leg) = I_world_inv * skew(foot_rel_world[leg]);
  }
}

void zohDiscretize(const MatX& A, const MatX& B, double dt, MatX* Ad, MatX* Bd) {
  const Eigen::Index nx = A.rows();
  const Eigen::Index nu = B.cols();
  MatX M = MatX::Zero(nx + nu, nx + nu);
  M.topLeftCorner(nx, nx) = A * dt;
  M.topRightCorner(nx, nu) = B * dt;
  const MatX E = M.exp();
  *Ad = E.topLeftCorner(nx, nx);
  *Bd = E.topRightCorner(nx, nu);
}

void zohDiscretize(const MatX& A, const MatX& B, double dt, MatX* Ad, MatX* Bd, ZohWorkspace* work) {
  if (zohSeries(A, B, dt, kTaylorTerms, Ad, Bd, work)) return;
  // e^{M dt} = (e^{M dt / 2^s})^(2^s), squared in blocks: [[Phi, Gamma], [0, I]]^2 = [[Phi^2, Phi Gamma + Gamma], [0, I]].
  const double norm = (A.cwiseAbs().rowwise().sum() + B.cwiseAbs().rowwise().sum()).maxCoeff() * dt;
  int squarings = 0;
  while (norm / std::ldexp(1.0, squarings) > 0.5) ++squarings;
  zohSeries(A, B, dt / std::ldexp(1.0, squarings), kTaylorTerms, Ad, Bd, work);
  for (int i = 0; i < squarings; ++i) {
    work->gamma.noalias() = *Ad * *Bd;
    *Bd += work->gamma;
    work->product.noalias() = *Ad * *Ad;
    Ad->swap(work->product);
  }
}

}  // namespace adaptive_locomanip
