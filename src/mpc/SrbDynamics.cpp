#include "adaptive_locomanip/mpc/SrbDynamics.h"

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

}  // namespace adaptive_locomanip
