#pragma once
// The unified loco-manipulation MPC (paper Sec. III-C): a condensed QP over the ground reaction forces
// of the stance legs, on the 16-state model with F_b/m held constant over the horizon, or on the
// 13-state convex MPC of Di Carlo 2018 when manipulation_states is false (the paper's baseline).
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/mpc/SrbDynamics.h"
#include "adaptive_locomanip/qp/QpSolver.h"

namespace adaptive_locomanip {

using SrbState = Eigen::Matrix<double, kSrbStates, 1>;

// The cost's weights, which a user may change while the robot runs (dynamic_reconfigure).
struct MpcWeights {
  SrbState Q = SrbState::Zero();  // state weights, paper order (|g| last)
  double R = 1e-5;                // force weight
  // Throws ConfigError naming the first bad weight (`prefix`.Q[i], `prefix`.R): NaN, infinite, negative,
  // or R not positive. The one rule for the loader and for a change at run time.
  void validate(const std::string& prefix) const;
};

// The friction pyramid the MPC bounds each stance force by, in the terrain frame (t1, t2, n):
//   Square     |t1.f| <= mu n.f and |t2.f| <= mu n.f (Cheetah-Software's): it holds the cone of mu but also
//              forces up to sqrt(2) mu n.f along a diagonal, beyond that cone;
//   Inscribed  |t1.f| + |t2.f| <= mu n.f: inside the cone of mu in every direction (touching it on the
//              axes); a foot's lateral force uses up friction its push along t1 then lacks.
//   Octagon    n_k . (t1.f, t2.f) <= mu cos(22.5 deg) n.f for the eight outward normals n_k at 22.5 + 45 k deg:
//              its vertices lie on the cone of mu at 0, 45, ..., 315 deg, so the full mu is there along t1,
//              t2 and the diagonals and no force outside the cone is allowed (between the vertices it
//              reaches down to cos(22.5 deg) mu = 0.924 mu).
enum class FrictionPyramid { Square, Inscribed, Octagon };

// The tangential/normal ratio of a terrain-frame force f_G in the pyramid's own measure (the smallest mu
// whose pyramid holds f_G): max(|t1.f|, |t2.f|), |t1.f| + |t2.f|, or for the octagon
// max + (sqrt2 - 1) min of the two (its face at 22.5 deg from the larger axis), over n.f; 0 for n.f <= 0.
double pyramidRatio(FrictionPyramid pyramid, const Vec3& f_G);

struct MpcSettings {
  int horizon = 10;
  double dt = 0.04;                 // s per horizon step
  SrbState Q = SrbState::Zero();    // state weights, paper order
  double R = 1e-5;                  // force weight (same on every component)
  double mu = 0.4;                  // friction coefficient assumed by the MPC
  FrictionPyramid pyramid = FrictionPyramid::Square;  // config: mpc.friction_pyramid (square | inscribed | octagon)
  double fz_min = 5.0;              // N, stance leg normal force bounds (along the ground normal)
  double fz_max = 250.0;
  bool manipulation_states = true;  // true: 16 states (unified); false: 13 states (baseline)
  MpcWeights weights() const { return {Q, R}; }
  // Loads from the mapping `node` whose dotted name is `prefix`; throws ConfigError naming a bad key.
  static MpcSettings load(const YAML::Node& node, const std::string& prefix);
};

struct MpcInput {
  SrbState x0 = SrbState::Zero();               // current state (X[12] = |g|)
  std::vector<SrbState> x_des;                   // desired X at steps 1..horizon
  std::vector<PerLeg<bool>> contact;             // contact table at steps 0..horizon-1
  PerLeg<Vec3> foot_rel_world{};                 // p_i - p_c, world frame, for the whole horizon
  Vec3 F_b = Vec3::Zero();                       // N, manipulation force on the object, world frame
  // Unit normal of the ground under the feet (world frame, z > 0): the friction pyramid and the normal
  // force bounds are in the terrain frame it defines (see groundFrame()).
  Vec3 ground_normal = Vec3::UnitZ();
  // Friction coefficient of the pyramid for this solve (the traction estimate); 0 = settings' mu.
  double mu = 0.0;
};

struct MpcOutput {
  PerLeg<Vec3> force_world{};  // first-step ground reaction forces on the robot, world frame (0 in swing)
  QpStatus status = QpStatus::InvalidInput;
  int iterations = 0;
  int num_variables = 0;
};

// The terrain frame of a ground normal n: columns t1, t2, n, with t1 the world x axis projected onto the
// ground plane and t2 = n x t1 (the identity on flat ground). Returns false (and leaves R) for a normal
// that is not finite or does not point upwards.
bool groundFrame(const Vec3& normal, Mat3* R);

// The QP's decision variables: for every stance leg at every horizon step (step-major, legs in order),
// the four non-negative weights lambda of the friction pyramid's edge rays in the terrain frame G of the
// ground normal (groundFrame()),
//   Square:    f = G sum_i lambda_i (s_i mu, t_i mu, 1),  (s, t) = (+,+), (+,-), (-,-), (-,+),   lambda >= 0,
//              which is exactly |t1.f| <= mu n.f, |t2.f| <= mu n.f;
//   Inscribed: f = G sum_i lambda_i (s_i mu, t_i mu, 1),  (s, t) = (+,0), (0,+), (-,0), (0,-),   lambda >= 0,
//              which is exactly |t1.f| + |t2.f| <= mu n.f;
//   Octagon:   f = G sum_i lambda_i (rho mu cos a_i, rho mu sin a_i, 1),  a_i = 22.5 + 90 i deg,
//              rho = sqrt2 cos(22.5 deg), lambda >= 0: the square whose faces are the octagon's four at
//              67.5 + 90 i deg; its corners (the rays) are cut by the other four faces, whose normals are
//              the rays' own directions: per force four general rows, for ray i (indices mod 4)
//                (sqrt2 - 1) lambda_i - lambda_{i+1} - (sqrt2 + 1) lambda_{i+2} - lambda_{i+3} <= 0
//              (n_i . (t1.f, t2.f) <= mu cos(22.5 deg) n.f divided by mu cos(22.5 deg): free of mu);
// one general row per force keeps fz_min <= n.f = sum lambda <= fz_max. A force's rows are contiguous
// (rowsPerForce(): the fz row, then the octagon's four), forces in variable order. The cost is the
// paper's, in f: sum_k |x_k - x_des,k|^2_Q + R |f|^2.
class UnifiedMpc {
 public:
  static constexpr int kRays = 4;  // QP variables per stance force
  static constexpr int kMaxRowsPerForce = 5;  // general rows per stance force: fz, and the octagon's 4 faces
  // General rows of the QP per stance force for this pyramid: 1, or 5 for the octagon.
  static int rowsPerForce(FrictionPyramid pyramid) { return pyramid == FrictionPyramid::Octagon ? 5 : 1; }
  // Rows of referenceProblem() per stance force for this pyramid: the pyramid's faces (4, or 8).
  static int referenceRowsPerForce(FrictionPyramid pyramid) { return pyramid == FrictionPyramid::Octagon ? 8 : 4; }

  UnifiedMpc(const MpcSettings& settings, const SrbModelParams& model, std::unique_ptr<QpSolver> solver);
  // Builds and solves the QP. On a failed solve, status says so and force_world is all zero:
  // the caller decides what is safe.
  MpcOutput solve(const MpcInput& input);
  const MpcSettings& settings() const { return settings_; }
  // New cost weights from the next solve() on (the warm start is kept: the constraints are unchanged).
  // Throws ConfigError (MpcWeights::validate, "mpc.Q[i]", "mpc.R") and keeps the previous weights.
  // Allocates (the weighted states' rows): a reconfiguration, not a per-tick call.
  void setWeights(const MpcWeights& weights);
  int numStates() const { return settings_.manipulation_states ? kUnifiedStates : kSrbStates; }
  // The input and the QP of the last solve() (for the benchmark's recorded problems).
  const MpcInput& lastInput() const { return last_input_; }
  const QpProblem& lastProblem() const { return slots_[num_forces_].problem; }
  // The ground reaction forces per horizon step (world frame, 0 in swing) that a solution u of
  // lastProblem() stands for; forces must have horizon entries.
  void horizonForces(const VecX& u, std::vector<PerLeg<Vec3>>* forces) const;
  // The forces of the last successful solve() over its whole horizon (world frame, 0 in swing), from the
  // solution kept for the warm start; all zero when the last solve failed or had nothing to decide.
  // forces must have horizon entries; never allocates.
  void lastSolutionForces(std::vector<PerLeg<Vec3>>* forces) const;
  // The last solve()'s MPC problem in the textbook formulation (Di Carlo 2018): the stance forces
  // themselves, in the terrain frame (f_G = G' f; on flat ground the world forces of condensedB()), as
  // variables, fz_min <= n.f <= fz_max as bounds, the pyramid's faces as rows (referenceRowsPerForce()):
  //   n_k . (t1.f, t2.f) - c mu n.f <= 0 (square, inscribed: c = 1; octagon: c = cos(22.5 deg)). The reference the
  // production formulation is checked against (benchmark, tests); built on demand, it allocates.
  QpProblem referenceProblem() const;
  // horizonForces() for a solution of referenceProblem().
  void referenceForces(const VecX& f, std::vector<PerLeg<Vec3>>* forces) const;
  // The condensed prediction of the last solve(): X = [x_1; ...; x_h] = Aqp [x0; F_b/m] + Bqp F, where F
  // stacks only the stance forces, step-major, legs in order, (fx, fy, fz) each; F = T u for the QP's
  // variables u (T block diagonal, one 3 x 4 block of the rays above per force). solve() does not need
  // them: they are built on the first call after a solve().
  const MatX& condensedA() const {
    buildPrediction();
    return Aqp_;
  }
  Eigen::Block<const MatX, Eigen::Dynamic, Eigen::Dynamic, true> condensedB() const {
    buildPrediction();
    const MatX& bqp = Bqp_;
    return bqp.leftCols(3 * num_forces_);
  }
  // The ZOH model (Ad, Bd) of the last solve(), Bd with all 12 force columns.
  const MatX& discreteA() const { return Ad_; }
  const MatX& discreteB() const { return Bd_; }
  // Column of the first ray weight of `leg` at `step` in the last QP, or -1 when that leg is in swing.
  int variableIndex(int step, int leg) const;

 private:
  // The QP, its warm start and multiplier guess for a number of stance forces over the horizon.
  struct QpSlot {
    QpProblem problem;
    VecX x;
    QpDuals duals;
  };
  QpSlot& slotFor(int num_forces);
  // sqrt_l_, weighted_states_, sqrt_q_, q_ from settings_.Q.
  void applyWeights();
  // Aqp_, Bqp_ from Ad_ and ad_pow_bd_, unless done since the last solve().
  void buildPrediction() const;
  // H and g of the QP of the current var_index_ from Ad_, Bd_, ad_pow_bd_, x_free_ and x_des_stack_.
  void condense(QpProblem* p);

  MpcSettings settings_;
  SrbModelParams model_;
  std::unique_ptr<QpSolver> solver_;
  // One slot per number of stance forces over the horizon, built on first use: the QP's sizes, bounds
  // and constraint rows depend on nothing else, so a solve only refills H, g and the warm start.
  std::vector<QpSlot> slots_;
  int num_forces_ = 0;
  MpcInput last_input_;
  // The edge rays for the friction coefficient mu (the terrain-frame rays and their Gram matrix).
  void setRays(double mu);
  double rays_mu_ = 0.0;                           // the mu of rays_local_
  Eigen::Matrix<double, 3, kRays> rays_local_;     // the edge rays in the terrain frame, as columns
  Eigen::Matrix<double, 3, kRays> rays_;           // the 3 x 4 block of T: G rays_local_ (world frame)
  Eigen::Matrix<double, kRays, kRays> rays_gram_;  // rays' rays (G is a rotation: frame-independent)
  Mat3 ground_frame_ = Mat3::Identity();           // G of the last solve()
  // Preallocated work matrices (sized for every leg in stance at every step).
  MatX A_, B_, Ad_, Bd_;
  ZohWorkspace zoh_work_;
  mutable MatX Aqp_, Bqp_;
  mutable bool prediction_built_ = false;
  MatX ad_pow_bd_;              // [Bd, Ad Bd, ..., Ad^{h-1} Bd]
  // Bqp is block lower triangular and block Toeplitz (block (k, j) = Ad^{k-j} Bd, on the columns of the legs
  // in stance at j), so Bqp' L Bqp is made of the products (Ad^i Bd)' Q (Ad^j Bd) only; the states with a
  // nonzero weight in Q are enough for them.
  std::vector<int> weighted_states_;
  VecX sqrt_q_;                 // sqrt(Q) of the weighted states
  MatX weighted_pow_bd_;        // E = [E_0, ..., E_{h-1}], E_i = sqrt(Q) Ad^i Bd on the weighted states
  MatX gram_;                   // E' E (12 x 12 blocks (i, j) = E_i' E_j; lower triangle)
  VecX q_;                      // diagonal of Q over the nx states (0 on F_b/m)
  MatX costate_;                // column j: c_j of the gradient's recursion in condense()
  MatX force_gradient_;         // column j: Bd' c_j
  VecX sqrt_l_;                 // sqrt of the diagonal of L over the horizon
  VecX x0_aug_, x_des_stack_;
  VecX x_free_;                 // the prediction without forces, Aqp [x0; F_b/m]
  std::vector<PerLeg<int>> var_index_;  // per step and leg: first ray column, -1 in swing
  // Last successful solution per step (ray weights, their bound multipliers, the force's rows' multipliers:
  // the first rows_per_force_), for the shifted primal-dual warm start.
  std::vector<PerLeg<Eigen::Vector4d>> prev_weights_, prev_z_;
  std::vector<PerLeg<Eigen::Matrix<double, kMaxRowsPerForce, 1>>> prev_y_;
  int rows_per_force_ = 1;
  bool have_prev_duals_ = false;
  std::vector<PerLeg<bool>> prev_contact_;
  bool have_prev_ = false;
};

}  // namespace adaptive_locomanip
