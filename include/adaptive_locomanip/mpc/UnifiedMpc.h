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

struct MpcSettings {
  int horizon = 10;
  double dt = 0.04;                 // s per horizon step
  SrbState Q = SrbState::Zero();    // state weights, paper order
  double R = 1e-5;                  // force weight (same on every component)
  double mu = 0.4;                  // friction coefficient assumed by the MPC
  double fz_min = 5.0;              // N, stance leg normal force bounds
  double fz_max = 250.0;
  bool manipulation_states = true;  // true: 16 states (unified); false: 13 states (baseline)
  // Loads from the mapping `node` whose dotted name is `prefix`; throws ConfigError naming a bad key.
  static MpcSettings load(const YAML::Node& node, const std::string& prefix);
};

struct MpcInput {
  SrbState x0 = SrbState::Zero();               // current state (X[12] = |g|)
  std::vector<SrbState> x_des;                   // desired X at steps 1..horizon
  std::vector<PerLeg<bool>> contact;             // contact table at steps 0..horizon-1
  PerLeg<Vec3> foot_rel_world{};                 // p_i - p_c, world frame, for the whole horizon
  Vec3 F_b = Vec3::Zero();                       // N, manipulation force on the object, world frame
};

struct MpcOutput {
  PerLeg<Vec3> force_world{};  // first-step ground reaction forces on the robot, world frame (0 in swing)
  QpStatus status = QpStatus::InvalidInput;
  int iterations = 0;
  int num_variables = 0;
};

class UnifiedMpc {
 public:
  UnifiedMpc(const MpcSettings& settings, const SrbModelParams& model, std::unique_ptr<QpSolver> solver);
  // Builds and solves the QP. On a failed solve, status says so and force_world is all zero:
  // the caller decides what is safe.
  MpcOutput solve(const MpcInput& input);
  const MpcSettings& settings() const { return settings_; }
  int numStates() const { return settings_.manipulation_states ? kUnifiedStates : kSrbStates; }
  // The input and the QP of the last solve() (for the benchmark's recorded problems).
  const MpcInput& lastInput() const { return last_input_; }
  const QpProblem& lastProblem() const { return problem_; }
  // The ground reaction forces per horizon step (world frame, 0 in swing) that a solution u of
  // lastProblem() stands for; forces must have horizon entries.
  void horizonForces(const VecX& u, std::vector<PerLeg<Vec3>>* forces) const;
  // The condensed prediction of the last solve(): X = [x_1; ...; x_h] = Aqp [x0; F_b/m] + Bqp U, where U
  // stacks only the stance forces, step-major, legs in order, (fx, fy, fz) each (the QP's variables).
  const MatX& condensedA() const { return Aqp_; }
  const MatX& condensedB() const { return Bqp_; }
  // The ZOH model (Ad, Bd) of the last solve(), Bd with all 12 force columns.
  const MatX& discreteA() const { return Ad_; }
  const MatX& discreteB() const { return Bd_; }
  // Column of the fx variable of `leg` at `step` in the last QP, or -1 when that leg is in swing.
  int variableIndex(int step, int leg) const;

 private:
  MpcSettings settings_;
  SrbModelParams model_;
  std::unique_ptr<QpSolver> solver_;
  QpProblem problem_;
  MpcInput last_input_;
  VecX warm_start_;
  // Preallocated work matrices.
  MatX A_, B_, Ad_, Bd_, Aqp_, Bqp_;
  MatX ad_pow_bd_;              // [Bd, Ad Bd, ..., Ad^{h-1} Bd]
  MatX weighted_bqp_;           // sqrt(L) Bqp
  VecX sqrt_l_;                 // sqrt of the diagonal of L over the horizon
  VecX x0_aug_, x_des_stack_, residual_;
  std::vector<PerLeg<int>> var_index_;  // per step and leg: fx column, -1 in swing
  // Last successful solution per step, for the shifted warm start.
  std::vector<PerLeg<Vec3>> prev_forces_;
  std::vector<PerLeg<bool>> prev_contact_;
  bool have_prev_ = false;
};

}  // namespace adaptive_locomanip
