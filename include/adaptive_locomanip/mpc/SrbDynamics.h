#pragma once
// Continuous single-rigid-body model of Di Carlo et al. 2018 in the paper's state order
//   X = [p (3), Theta = roll,pitch,yaw (3), p_dot (3), omega_world (3), |g| (1)]            (13)
// and the paper's augmented model eta = [X; F_b/m] (16), with the robot feeling -F_b:
//   p_dot_dot = sum(F_i)/m - F_b/m + g.
// Zero-order hold discretisation by the matrix exponential of [[A, B], [0, 0]] dt.
#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

constexpr int kSrbStates = 13;
constexpr int kUnifiedStates = 16;

struct SrbModelParams {
  double mass = 12.45;
  Mat3 inertia_body = Mat3::Identity();
};

// A (nx x nx), B (nx x 12) of the continuous model linearised at yaw `yaw`, with foot positions
// r_i = p_i - p_c in the world frame. nx is 13 (baseline) or 16 (unified).
void srbContinuousDynamics(const SrbModelParams& model, double yaw, const PerLeg<Vec3>& foot_rel_world,
                           int nx, MatX* A, MatX* B);

// Zero-order hold: Ad = e^{A dt}, Bd = int_0^dt e^{A s} ds B.
void zohDiscretize(const MatX& A, const MatX& B, double dt, MatX* Ad, MatX* Bd);

struct ZohWorkspace {
  MatX term, product, gamma;
};
// The same without allocating once `work`, Ad and Bd have held the sizes of an earlier call: the series of
// e^{[[A, B], [0, 0]] dt} in blocks, Ad = sum_k (A dt)^k / k!, Bd = sum_k (A dt)^k / (k+1)! B dt. It ends by
// itself, exactly, when A is nilpotent, as the models above are (A^3 = 0: p <- p_dot <- |g|, F_b/m and
// Theta <- omega, and nothing but the forces drives omega); any other A is exponentiated by scaling and
// squaring.
void zohDiscretize(const MatX& A, const MatX& B, double dt, MatX* Ad, MatX* Bd, ZohWorkspace* work);

}  // namespace adaptive_locomanip
