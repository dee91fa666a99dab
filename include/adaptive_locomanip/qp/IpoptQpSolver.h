#pragma once
// QpSolver on Ipopt's TNLP interface. One IpoptApplication is Initialize()d in the constructor and
// reused for every solve; each solve is a fresh OptimizeTNLP on a problem whose matrices are fixed
// during it, which is what makes hessian_constant / jac_c_constant / jac_d_constant safe.
//
// One instance is used by one thread at a time. Instances are independent: those with linear_solver
// kkt_ldlt solve in parallel; those with mumps (not thread-safe) serialise on one process-wide mutex.
//
// After a failed solve (status != Success) solution() and objective() keep the last *successful*
// solution (possibly of another problem, or empty); status() and the returned QpStatus say that the
// last solve failed. The rejected Ipopt iterate is available through lastIterate() for diagnostics.
#include <functional>
#include <memory>
#include <string>

#include <yaml-cpp/yaml.h>

#include "adaptive_locomanip/qp/QpSolver.h"

namespace adaptive_locomanip {

struct IpoptQpSettings {
  double tol = 1e-8;                  // Ipopt "tol"
  int max_iter = 3000;                // Ipopt "max_iter"
  bool mehrotra = false;              // Ipopt "mehrotra_algorithm" (suited to convex QPs)
  int print_level = 0;                // Ipopt "print_level"
  // "mumps", or "kkt_ldlt": KktLdlt (KktLdlt.h) in Ipopt's MA27 slot (Ma27Interface.h).
  std::string linear_solver = "mumps";
  // hessian_constant, jac_c_constant, jac_d_constant: each QP's matrices are evaluated once.
  bool constant_derivatives = false;
  // hotstart(): warm_start_init_point = yes with the given x and the given multipliers, or those of the
  // previous solve when the dimensions match it (otherwise the given x is only a plain starting point).
  bool warm_start = false;
  double warm_start_bound_push = 1e-3;       // Ipopt defaults; production: 1e-5, and 1e-3 for mult
  double warm_start_bound_frac = 1e-3;
  double warm_start_slack_bound_push = 1e-3;
  double warm_start_slack_bound_frac = 1e-3;
  double warm_start_mult_bound_push = 1e-3;
  double mu_init = 0.1;  // Ipopt "mu_init" of warm starts (Mehrotra's probing ignores it; the fallback uses it)
  // A returned x counts as a solution only if it violates no bound or constraint by more than
  // solution_check_tol * max(1, |bound|) (Ipopt's own constr_viol_tol default is 1e-4).
  double solution_check_tol = 1e-4;
  // MUMPS: "mumps_pivot_order" (ICNTL(7)), "mumps_scaling" (ICNTL(8)), "mumps_permuting_scaling"
  // (ICNTL(6)); Ipopt's defaults are 7 (automatic), 77 (automatic), 7 (automatic).
  int mumps_pivot_order = 7;
  int mumps_scaling = 77;
  int mumps_permuting_scaling = 7;
  // Ipopt "min_refinement_steps": iterative refinement steps always done per linear solve (Ipopt: 1).
  int min_refinement_steps = 1;
  // Solve with IpoptApplication::ReOptimizeTNLP after the first solve: the algorithm objects (and the
  // MUMPS instance) are reused instead of being rebuilt for every QP.
  bool reoptimize = false;
  // Ipopt's Mehrotra mode has no restoration phase, so it runs into max_iter on infeasible problems
  // instead of detecting them. With this set, a Mehrotra solve that ends in MaxIterations or
  // NumericalError is repeated once, cold, by a second (reused) IpoptApplication without Mehrotra,
  // whose result is returned (iterations() then counts both runs).
  bool fallback_without_mehrotra = false;

  // Reads `tol`, `max_iter`, `mehrotra`, `print_level` (required) and the optional keys
  // `linear_solver`, `constant_derivatives`, `warm_start`, `warm_start_bound_push`,
  // `warm_start_bound_frac`, `warm_start_slack_bound_push`, `warm_start_slack_bound_frac`,
  // `warm_start_mult_bound_push`, `mu_init`, `solution_check_tol`, `fallback_without_mehrotra`,
  // `mumps_pivot_order`, `mumps_scaling`, `mumps_permuting_scaling`, `min_refinement_steps`,
  // `reoptimize`. The optional keys fall back to productionDefaults() (docs/PERFORMANCE.md); a value
  // Ipopt would refuse throws ConfigError naming the key.
  static IpoptQpSettings load(const YAML::Node& node, const std::string& prefix);
  // Ipopt's own defaults (only print_level 0 and option_file_name "" are set): the benchmark baseline.
  static IpoptQpSettings ipoptDefaults();
  // The values the optional keys of load() fall back to.
  static IpoptQpSettings productionDefaults();
};

class IpoptQpSolver : public QpSolver {
 public:
  explicit IpoptQpSolver(const IpoptQpSettings& settings);
  ~IpoptQpSolver() override;
  IpoptQpSolver(const IpoptQpSolver&) = delete;
  IpoptQpSolver& operator=(const IpoptQpSolver&) = delete;

  // Cold solve from x = 0 (Ipopt pushes it into the bounds); forgets stored multipliers.
  QpStatus init(const QpProblem& problem) override;
  // Solve from warm_start (size n, finite, else InvalidInput); with settings.warm_start also reuses
  // the multipliers of the previous successful solve when n and m match it.
  QpStatus hotstart(const QpProblem& problem, const VecX& warm_start) override;
  // Solve from the primal-dual point (warm_start, duals): sizes n, n, n, m, finite, bound multipliers
  // >= 0, else InvalidInput. With settings.warm_start the multipliers seed Ipopt's warm start; without,
  // this is hotstart(problem, warm_start).
  QpStatus hotstart(const QpProblem& problem, const VecX& warm_start, const QpDuals& duals) override;
  const VecX& solution() const override;
  int iterations() const override;
  double objective() const override;
  const QpDuals& duals() const override;

  QpStatus status() const;           // of the last solve
  const VecX& lastIterate() const;   // Ipopt's final x of the last solve, whatever its status
  int ipoptStatus() const;           // Ipopt's ApplicationReturnStatus of the last solve (0 if none)
  const IpoptQpSettings& settings() const { return settings_; }
  // Called with Ipopt's iteration count at every iteration of later solves (diagnostics, tests).
  void setIterationCallback(std::function<void(int)> callback);

  // Validation applied before any solve; InvalidInput on dimension mismatch, NaN/Inf in H, g, A or a
  // finite bound, lb > ub, or a lower bound at +inf / upper bound at -inf. |bound| >= 1e19 = none.
  static QpStatus validate(const QpProblem& problem);

 private:
  struct Impl;
  QpStatus solve(const QpProblem& problem, const VecX* warm_start, const QpDuals* duals);

  IpoptQpSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adaptive_locomanip
