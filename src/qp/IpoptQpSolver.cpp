#include "adaptive_locomanip/qp/IpoptQpSolver.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <mutex>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/qp/Ma27Interface.h"

namespace adaptive_locomanip {

namespace {

// |bound| at or above this is "no bound" (Ipopt's nlp_lower/upper_bound_inf default is 1e19).
constexpr double kBoundInf = 1e19;
// What an absent bound is handed to Ipopt as.
constexpr double kIpoptInf = 1e20;
// Ipopt's default ma27_pivtol, also used as ma27_pivtolmax with kkt_ldlt (which ignores it).
constexpr double kMa27PivotTolerance = 1e-8;
// H must be symmetric to this relative tolerance (only its lower triangle reaches Ipopt).
constexpr double kSymmetryTol = 1e-9;

// MUMPS is not thread-safe (its sequential build keeps global state): one MUMPS solve at a time in the
// whole process. KktLdlt shares nothing between Ipopt instances (Ma27Interface.h), so solvers using it
// never take this lock: two robots' MPCs in one process solve in parallel (tested).
std::mutex& mumpsMutex() {
  static std::mutex m;
  return m;
}

bool boundsValid(const VecX& lo, const VecX& up) {
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    const double l = lo[i], u = up[i];
    if (std::isnan(l) || std::isnan(u)) return false;
    if (l >= kBoundInf || u <= -kBoundInf) return false;  // x >= +inf or x <= -inf
    if (l > u) return false;
  }
  return true;
}

double toIpoptBound(double b) {
  if (b <= -kBoundInf) return -kIpoptInf;
  if (b >= kBoundInf) return kIpoptInf;
  return b;
}

// Violation of lo <= v <= up, relative to max(1, |bound|); absent bounds are ignored.
double relativeViolation(double v, double lo, double up) {
  double viol = 0.0;
  if (lo > -kBoundInf) viol = std::max(viol, (lo - v) / std::max(1.0, std::abs(lo)));
  if (up < kBoundInf) viol = std::max(viol, (v - up) / std::max(1.0, std::abs(up)));
  return viol;
}

// The TNLP view of the current QpProblem. The problem is referenced (not copied) for the duration of
// one OptimizeTNLP; the sparsity triplets are rebuilt per problem into reused buffers.
class QpTnlp : public Ipopt::TNLP {
 public:
  void setProblem(const QpProblem* problem, const VecX* x0, const VecX* z_l, const VecX* z_u,
                  const VecX* lambda) {
    problem_ = problem;
    x0_ = x0;
    z_l0_ = z_l;
    z_u0_ = z_u;
    lambda0_ = lambda;
    const int n = static_cast<int>(problem->g.size());
    const int m = static_cast<int>(problem->A.rows());
    h_row_.clear();
    h_col_.clear();
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) {
        if (problem->H(i, j) != 0.0) {
          h_row_.push_back(i);
          h_col_.push_back(j);
        }
      }
    }
    a_row_.clear();
    a_col_.clear();
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) {
        if (problem->A(i, j) != 0.0) {
          a_row_.push_back(i);
          a_col_.push_back(j);
        }
      }
    }
    x_.resize(n);
    hx_.resize(n);
    hx_valid_ = false;
    z_l_.resize(n);
    z_u_.resize(n);
    lambda_.resize(m);
    x_.setZero();
    z_l_.setZero();
    z_u_.setZero();
    lambda_.setZero();
    objective_ = 0.0;
    finalized_ = false;
  }
  void clearProblem() { problem_ = nullptr; }
  void setIterationCallback(std::function<void(int)> cb) { iteration_callback_ = std::move(cb); }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (iteration_callback_) iteration_callback_(static_cast<int>(iter));
    return true;
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Ipopt::Index>(problem_->g.size());
    m = static_cast<Ipopt::Index>(problem_->A.rows());
    nnz_jac_g = static_cast<Ipopt::Index>(a_row_.size());
    nnz_h_lag = static_cast<Ipopt::Index>(h_row_.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = toIpoptBound(problem_->lb[i]);
      x_u[i] = toIpoptBound(problem_->ub[i]);
    }
    for (Ipopt::Index i = 0; i < m; ++i) {
      g_l[i] = toIpoptBound(problem_->lbA[i]);
      g_u[i] = toIpoptBound(problem_->ubA[i]);
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override {
    if (init_x) {
      for (Ipopt::Index i = 0; i < n; ++i) x[i] = x0_ ? (*x0_)[i] : 0.0;
    }
    if (init_z) {
      if (!z_l0_ || !z_u0_) return false;
      for (Ipopt::Index i = 0; i < n; ++i) {
        z_L[i] = (*z_l0_)[i];
        z_U[i] = (*z_u0_)[i];
      }
    }
    if (init_lambda) {
      if (!lambda0_) return false;
      for (Ipopt::Index i = 0; i < m; ++i) lambda[i] = (*lambda0_)[i];
    }
    return true;
  }

  bool get_constraints_linearity(Ipopt::Index m, LinearityType* const_types) override {
    for (Ipopt::Index i = 0; i < m; ++i) const_types[i] = LINEAR;
    return true;
  }

  // f and its gradient share H x: Ipopt asks for both at each point. new_x is true when x differs from
  // the last call of any eval_*, so every one of them invalidates the cached product on a new x.
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override {
    const Eigen::Map<const VecX> xv(x, n);
    updateHx(xv, new_x);
    obj_value = xv.dot(0.5 * hx_ + problem_->g);
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override {
    const Eigen::Map<const VecX> xv(x, n);
    updateHx(xv, new_x);
    Eigen::Map<VecX>(grad_f, n) = hx_ + problem_->g;
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override {
    if (new_x) hx_valid_ = false;
    const Eigen::Map<const VecX> xv(x, n);
    Eigen::Map<VecX> gv(g, m);
    gv.noalias() = problem_->A * xv;
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool new_x, Ipopt::Index, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (new_x) hx_valid_ = false;
    if (values == nullptr) {
      for (Ipopt::Index k = 0; k < nele_jac; ++k) {
        iRow[k] = a_row_[k];
        jCol[k] = a_col_[k];
      }
    } else {
      for (Ipopt::Index k = 0; k < nele_jac; ++k) values[k] = problem_->A(a_row_[k], a_col_[k]);
    }
    return true;
  }

  // Constraints are linear, so the Lagrangian's Hessian is obj_factor * H.
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool new_x, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override {
    if (new_x) hx_valid_ = false;
    if (values == nullptr) {
      for (Ipopt::Index k = 0; k < nele_hess; ++k) {
        iRow[k] = h_row_[k];
        jCol[k] = h_col_[k];
      }
    } else {
      for (Ipopt::Index k = 0; k < nele_hess; ++k) values[k] = obj_factor * problem_->H(h_row_[k], h_col_[k]);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number*,
                         const Ipopt::Number* lambda, Ipopt::Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const VecX>(x, n);
    z_l_ = Eigen::Map<const VecX>(z_L, n);
    z_u_ = Eigen::Map<const VecX>(z_U, n);
    lambda_ = Eigen::Map<const VecX>(lambda, m);
    objective_ = obj_value;
    finalized_ = true;
  }

  const VecX& x() const { return x_; }
  const VecX& zL() const { return z_l_; }
  const VecX& zU() const { return z_u_; }
  const VecX& lambda() const { return lambda_; }
  double objectiveValue() const { return objective_; }
  bool finalized() const { return finalized_; }

 private:
  void updateHx(const Eigen::Map<const VecX>& x, bool new_x) {
    if (new_x || !hx_valid_) {
      hx_.noalias() = problem_->H * x;
      hx_valid_ = true;
    }
  }

  std::function<void(int)> iteration_callback_;
  const QpProblem* problem_ = nullptr;
  const VecX* x0_ = nullptr;
  const VecX* z_l0_ = nullptr;
  const VecX* z_u0_ = nullptr;
  const VecX* lambda0_ = nullptr;
  std::vector<Ipopt::Index> h_row_, h_col_, a_row_, a_col_;
  VecX x_, z_l_, z_u_, lambda_;
  VecX hx_;  // H x at the last point Ipopt evaluated (valid once hx_valid_)
  bool hx_valid_ = false;
  double objective_ = 0.0;
  bool finalized_ = false;
};

QpStatus mapStatus(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return QpStatus::Success;
    case Ipopt::Infeasible_Problem_Detected:
      return QpStatus::Infeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
      return QpStatus::MaxIterations;
    default:
      return QpStatus::NumericalError;
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------
IpoptQpSettings IpoptQpSettings::ipoptDefaults() { return IpoptQpSettings(); }

IpoptQpSettings IpoptQpSettings::productionDefaults() {
  IpoptQpSettings s;
  s.constant_derivatives = true;
  s.warm_start = true;
  s.warm_start_bound_push = 1e-5;
  s.warm_start_bound_frac = 1e-5;
  s.warm_start_slack_bound_push = 1e-5;
  s.warm_start_slack_bound_frac = 1e-5;
  s.warm_start_mult_bound_push = 1e-3;
  s.mu_init = 1e-4;
  s.fallback_without_mehrotra = true;
  s.mumps_pivot_order = 0;
  s.mumps_scaling = 0;
  s.mumps_permuting_scaling = 7;
  s.min_refinement_steps = 0;
  s.reoptimize = true;
  return s;
}

IpoptQpSettings IpoptQpSettings::load(const YAML::Node& node, const std::string& prefix) {
  IpoptQpSettings s = productionDefaults();
  s.tol = yaml::getDouble(node, prefix, "tol", 0.0, 1.0);
  if (s.tol <= 0.0) throw ConfigError(yaml::join(prefix, "tol"), "must be > 0");
  s.max_iter = yaml::getInt(node, prefix, "max_iter", 0);
  s.mehrotra = yaml::getBool(node, prefix, "mehrotra");
  s.print_level = yaml::getInt(node, prefix, "print_level", 0, 12);
  if (node["linear_solver"]) {
    s.linear_solver = yaml::getString(node, prefix, "linear_solver");
    if (s.linear_solver != "mumps" && s.linear_solver != "kkt_ldlt") {
      throw ConfigError(yaml::join(prefix, "linear_solver"), "must be mumps or kkt_ldlt, got '" + s.linear_solver + "'");
    }
  }
  s.constant_derivatives = yaml::getBool(node, prefix, "constant_derivatives", s.constant_derivatives);
  s.warm_start = yaml::getBool(node, prefix, "warm_start", s.warm_start);
  auto positive = [&](const char* key, double fallback) {
    const double v = yaml::getDouble(node, prefix, key, 0.0, 1.0, fallback);
    if (v <= 0.0) throw ConfigError(yaml::join(prefix, key), "must be > 0");
    return v;
  };
  s.warm_start_bound_push = positive("warm_start_bound_push", s.warm_start_bound_push);
  s.warm_start_bound_frac = positive("warm_start_bound_frac", s.warm_start_bound_frac);
  s.warm_start_slack_bound_push = positive("warm_start_slack_bound_push", s.warm_start_slack_bound_push);
  s.warm_start_slack_bound_frac = positive("warm_start_slack_bound_frac", s.warm_start_slack_bound_frac);
  s.warm_start_mult_bound_push = positive("warm_start_mult_bound_push", s.warm_start_mult_bound_push);
  s.mu_init = yaml::getDouble(node, prefix, "mu_init", 0.0, yaml::kInf, s.mu_init);
  if (s.mu_init <= 0.0) throw ConfigError(yaml::join(prefix, "mu_init"), "must be > 0");
  s.solution_check_tol = positive("solution_check_tol", s.solution_check_tol);
  s.fallback_without_mehrotra =
      yaml::getBool(node, prefix, "fallback_without_mehrotra", s.fallback_without_mehrotra);
  // Integer options: optional, and only values Ipopt 3.11 accepts.
  auto oneOf = [&](const char* key, int fallback, std::initializer_list<int> allowed) {
    if (!node[key]) return fallback;
    const int v = yaml::getInt(node, prefix, key);
    for (int a : allowed) {
      if (v == a) return v;
    }
    std::string list;
    for (int a : allowed) list += (list.empty() ? "" : ", ") + std::to_string(a);
    throw ConfigError(yaml::join(prefix, key), "must be one of " + list + ", got " + std::to_string(v));
  };
  s.mumps_pivot_order = oneOf("mumps_pivot_order", s.mumps_pivot_order, {0, 1, 2, 3, 4, 5, 6, 7});
  s.mumps_scaling = oneOf("mumps_scaling", s.mumps_scaling, {-2, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 77});
  s.mumps_permuting_scaling =
      oneOf("mumps_permuting_scaling", s.mumps_permuting_scaling, {0, 1, 2, 3, 4, 5, 6, 7});
  if (node["min_refinement_steps"]) {
    s.min_refinement_steps = yaml::getInt(node, prefix, "min_refinement_steps", 0, 10);
  }
  s.reoptimize = yaml::getBool(node, prefix, "reoptimize", s.reoptimize);
  return s;
}

// ---------------------------------------------------------------------------------------------------
namespace {
Ipopt::SmartPtr<Ipopt::IpoptApplication> makeApplication(const IpoptQpSettings& s, bool mehrotra) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::SmartPtr<Ipopt::OptionsList> o = app->Options();
  o->SetStringValue("option_file_name", "");
  o->SetStringValue("sb", "yes");
  o->SetIntegerValue("print_level", s.print_level);
  o->SetNumericValue("tol", s.tol);
  o->SetIntegerValue("max_iter", s.max_iter);
  o->SetStringValue("mehrotra_algorithm", mehrotra ? "yes" : "no");
  if (s.linear_solver == "kkt_ldlt") {
    // KktLdlt fills Ipopt's MA27 slot (Ma27Interface.h). It pivots statically, so MA27's pivot
    // tolerance means nothing to it (pivtolmax = pivtol: no "quality increase" to ask for), it needs
    // exactly the workspace it asks for, and it is not combined with MC19 scaling.
    if (!registerKktLdltAsMa27().empty()) return nullptr;
    o->SetStringValue("linear_solver", "ma27");
    o->SetStringValue("linear_system_scaling", "none");
    o->SetNumericValue("ma27_la_init_factor", 1.0);
    o->SetNumericValue("ma27_liw_init_factor", 1.0);
    o->SetNumericValue("ma27_pivtolmax", kMa27PivotTolerance);
    o->SetNumericValue("ma27_pivtol", kMa27PivotTolerance);
  } else {
    o->SetStringValue("linear_solver", s.linear_solver);
  }
  const char* constant = s.constant_derivatives ? "yes" : "no";
  o->SetStringValue("hessian_constant", constant);
  o->SetStringValue("jac_c_constant", constant);
  o->SetStringValue("jac_d_constant", constant);
  o->SetStringValue("warm_start_init_point", "no");
  o->SetIntegerValue("mumps_pivot_order", s.mumps_pivot_order);
  o->SetIntegerValue("mumps_scaling", s.mumps_scaling);
  o->SetIntegerValue("mumps_permuting_scaling", s.mumps_permuting_scaling);
  o->SetIntegerValue("min_refinement_steps", s.min_refinement_steps);
  if (s.warm_start) {
    o->SetNumericValue("warm_start_bound_push", s.warm_start_bound_push);
    o->SetNumericValue("warm_start_bound_frac", s.warm_start_bound_frac);
    o->SetNumericValue("warm_start_slack_bound_push", s.warm_start_slack_bound_push);
    o->SetNumericValue("warm_start_slack_bound_frac", s.warm_start_slack_bound_frac);
    o->SetNumericValue("warm_start_mult_bound_push", s.warm_start_mult_bound_push);
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) return nullptr;
  return app;
}
}  // namespace

struct IpoptQpSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> fallback_app;  // without Mehrotra; null when unused
  QpTnlp* tnlp_raw = nullptr;
  bool reoptimize = false;
  // Whether app / fallback_app have optimized the TNLP before (ReOptimizeTNLP needs that).
  bool app_used = false, fallback_used = false;
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp;

  VecX solution;
  VecX last_iterate;
  double objective = 0.0;
  int iterations = 0;
  QpStatus status = QpStatus::InvalidInput;
  int ipopt_status = 0;

  // Multipliers of the last successful solve, for warm starts of same-sized problems.
  bool have_multipliers = false;
  QpDuals duals;

  // One OptimizeTNLP; adds its iterations to `iterations`.
  Ipopt::ApplicationReturnStatus run(Ipopt::IpoptApplication& application, const QpProblem& problem,
                                     const VecX* x0, const QpDuals* start_duals) {
    tnlp_raw->setProblem(&problem, x0, start_duals ? &start_duals->z_lower : nullptr,
                         start_duals ? &start_duals->z_upper : nullptr, start_duals ? &start_duals->y : nullptr);
    Ipopt::ApplicationReturnStatus rc;
    try {
      bool& used = &application == Ipopt::GetRawPtr(app) ? app_used : fallback_used;
      rc = reoptimize && used ? application.ReOptimizeTNLP(tnlp) : application.OptimizeTNLP(tnlp);
      // Only an application whose last run ended normally is reused as it is.
      used = rc >= Ipopt::Solve_Succeeded || rc == Ipopt::Maximum_Iterations_Exceeded;
    } catch (...) {
      rc = Ipopt::NonIpopt_Exception_Thrown;
      (&application == Ipopt::GetRawPtr(app) ? app_used : fallback_used) = false;
    }
    tnlp_raw->clearProblem();
    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = application.Statistics();
    if (Ipopt::IsValid(stats)) iterations += stats->IterationCount();
    return rc;
  }
};

IpoptQpSolver::IpoptQpSolver(const IpoptQpSettings& settings) : settings_(settings), impl_(new Impl) {
  impl_->app = makeApplication(settings_, settings_.mehrotra);
  if (settings_.mehrotra && settings_.fallback_without_mehrotra) {
    impl_->fallback_app = makeApplication(settings_, false);
  }
  impl_->reoptimize = settings_.reoptimize;
  impl_->tnlp_raw = new QpTnlp();
  impl_->tnlp = impl_->tnlp_raw;
}

IpoptQpSolver::~IpoptQpSolver() = default;

void IpoptQpSolver::setIterationCallback(std::function<void(int)> callback) {
  impl_->tnlp_raw->setIterationCallback(std::move(callback));
}

QpStatus IpoptQpSolver::validate(const QpProblem& p) {
  const Eigen::Index n = p.g.size();
  const Eigen::Index m = p.A.rows();
  if (p.H.rows() != n || p.H.cols() != n) return QpStatus::InvalidInput;
  if (p.lb.size() != n || p.ub.size() != n) return QpStatus::InvalidInput;
  if (m > 0 && p.A.cols() != n) return QpStatus::InvalidInput;
  if (p.lbA.size() != m || p.ubA.size() != m) return QpStatus::InvalidInput;
  if (!p.g.allFinite() || !p.A.allFinite()) return QpStatus::InvalidInput;
  if (!boundsValid(p.lb, p.ub) || !boundsValid(p.lbA, p.ubA)) return QpStatus::InvalidInput;
  // H: finite and symmetric (to kSymmetryTol of its largest entry), in one pass over the lower triangle.
  double h_max = 1.0, asymmetry = 0.0;
  bool finite = true;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j; i < n; ++i) {
      const double a = p.H(i, j), b = p.H(j, i);
      finite = finite && std::isfinite(a) && std::isfinite(b);
      h_max = std::max(h_max, std::max(std::abs(a), std::abs(b)));
      asymmetry = std::max(asymmetry, std::abs(a - b));
    }
  }
  if (!finite || asymmetry > kSymmetryTol * h_max) return QpStatus::InvalidInput;
  return QpStatus::Success;
}

QpStatus IpoptQpSolver::init(const QpProblem& problem) {
  impl_->have_multipliers = false;
  return solve(problem, nullptr, nullptr);
}

QpStatus IpoptQpSolver::hotstart(const QpProblem& problem, const VecX& warm_start) {
  if (warm_start.size() != problem.g.size() || !warm_start.allFinite()) {
    impl_->status = QpStatus::InvalidInput;
    impl_->iterations = 0;
    impl_->ipopt_status = 0;
    return impl_->status;
  }
  return solve(problem, &warm_start, nullptr);
}

QpStatus IpoptQpSolver::hotstart(const QpProblem& problem, const VecX& warm_start, const QpDuals& duals) {
  const Eigen::Index n = problem.g.size();
  const bool ok = warm_start.size() == n && warm_start.allFinite() && duals.z_lower.size() == n &&
                  duals.z_upper.size() == n && duals.y.size() == problem.A.rows() && duals.z_lower.allFinite() &&
                  duals.z_upper.allFinite() && duals.y.allFinite() && (n == 0 || duals.z_lower.minCoeff() >= 0.0) &&
                  (n == 0 || duals.z_upper.minCoeff() >= 0.0);
  if (!ok) {
    impl_->status = QpStatus::InvalidInput;
    impl_->iterations = 0;
    impl_->ipopt_status = 0;
    return impl_->status;
  }
  return solve(problem, &warm_start, settings_.warm_start ? &duals : nullptr);
}

QpStatus IpoptQpSolver::solve(const QpProblem& problem, const VecX* warm_start, const QpDuals* start_duals) {
  Impl& d = *impl_;
  d.iterations = 0;
  d.ipopt_status = 0;
  d.status = validate(problem);
  if (d.status != QpStatus::Success) return d.status;
  if (!Ipopt::IsValid(d.app) || (settings_.mehrotra && settings_.fallback_without_mehrotra &&
                                  !Ipopt::IsValid(d.fallback_app))) {
    return d.status = QpStatus::NumericalError;
  }

  const Eigen::Index n = problem.g.size();
  const Eigen::Index m = problem.A.rows();
  if (n == 0) {
    // Nothing to optimise; feasible iff every constraint row admits A x = 0.
    bool feasible = true;
    for (Eigen::Index i = 0; i < m; ++i) feasible = feasible && relativeViolation(0.0, problem.lbA[i], problem.ubA[i]) <= 0.0;
    d.last_iterate.resize(0);
    if (!feasible) return d.status = QpStatus::Infeasible;
    d.solution.resize(0);
    d.objective = 0.0;
    return d.status;
  }

  if (!start_duals && warm_start != nullptr && settings_.warm_start && d.have_multipliers &&
      d.duals.z_lower.size() == n && d.duals.y.size() == m) {
    start_duals = &d.duals;
  }
  const bool use_multipliers = start_duals != nullptr;
  Ipopt::SmartPtr<Ipopt::OptionsList> o = d.app->Options();
  o->SetStringValue("warm_start_init_point", use_multipliers ? "yes" : "no");
  // A small initial barrier parameter only makes sense when starting next to the solution.
  o->SetNumericValue("mu_init", use_multipliers ? settings_.mu_init : IpoptQpSettings().mu_init);

  Ipopt::ApplicationReturnStatus rc;
  {
    std::unique_lock<std::mutex> lock(mumpsMutex(), std::defer_lock);
    if (settings_.linear_solver == "mumps") lock.lock();
    rc = d.run(*d.app, problem, warm_start, start_duals);
    const QpStatus first = mapStatus(rc);
    if (Ipopt::IsValid(d.fallback_app) && (first == QpStatus::MaxIterations || first == QpStatus::NumericalError)) {
      rc = d.run(*d.fallback_app, problem, nullptr, nullptr);
    }
  }
  d.ipopt_status = static_cast<int>(rc);
  d.status = mapStatus(rc);
  if (!d.tnlp_raw->finalized()) {
    d.last_iterate.resize(0);
    if (d.status == QpStatus::Success) d.status = QpStatus::NumericalError;
    d.have_multipliers = false;
    return d.status;
  }
  const VecX& x = d.tnlp_raw->x();
  d.last_iterate = x;

  if (d.status == QpStatus::Success) {
    bool ok = x.allFinite();
    if (ok) {
      double viol = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) viol = std::max(viol, relativeViolation(x[i], problem.lb[i], problem.ub[i]));
      for (Eigen::Index i = 0; i < m; ++i) {
        viol = std::max(viol, relativeViolation(problem.A.row(i).dot(x), problem.lbA[i], problem.ubA[i]));
      }
      ok = viol <= settings_.solution_check_tol;
    }
    if (!ok) d.status = QpStatus::NumericalError;
  }

  if (d.status == QpStatus::Success) {
    d.solution = x;
    d.objective = 0.5 * x.dot(problem.H * x) + problem.g.dot(x);
    d.duals.z_lower = d.tnlp_raw->zL();
    d.duals.z_upper = d.tnlp_raw->zU();
    d.duals.y = d.tnlp_raw->lambda();
    d.have_multipliers = true;
  } else {
    d.have_multipliers = false;
  }
  return d.status;
}

const VecX& IpoptQpSolver::solution() const { return impl_->solution; }
int IpoptQpSolver::iterations() const { return impl_->iterations; }
double IpoptQpSolver::objective() const { return impl_->objective; }
const QpDuals& IpoptQpSolver::duals() const { return impl_->duals; }
QpStatus IpoptQpSolver::status() const { return impl_->status; }
const VecX& IpoptQpSolver::lastIterate() const { return impl_->last_iterate; }
int IpoptQpSolver::ipoptStatus() const { return impl_->ipopt_status; }

}  // namespace adaptive_locomanip
