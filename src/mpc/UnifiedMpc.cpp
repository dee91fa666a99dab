#include "adaptive_locomanip/mpc/UnifiedMpc.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace {
constexpr int kForceInputs = 3 * kNumLegs;
constexpr int kFrictionRows = 4;      // |fx| <= mu fz, |fy| <= mu fz
constexpr double kNoBound = 1e20;     // QpProblem's "no bound"
constexpr int kMaxHorizon = 50;
constexpr double kMaxMu = 2.0;
constexpr int kGravityState = 12;
constexpr int kYawState = 5;

bool finite(const PerLeg<Vec3>& v) {
  for (const Vec3& x : v) {
    if (!x.allFinite()) return false;
  }
  return true;
}
}  // namespace

MpcSettings MpcSettings::load(const YAML::Node& node, const std::string& prefix) {
  MpcSettings s;
  s.horizon = yaml::getInt(node, prefix, "horizon", 1, kMaxHorizon);
  s.dt = yaml::getDouble(node, prefix, "dt", 0.0, yaml::kInf);
  if (s.dt <= 0.0) throw ConfigError(yaml::join(prefix, "dt"), "must be > 0");
  const std::vector<double> q = yaml::getVector(node, prefix, "Q", kSrbStates, 0.0, yaml::kInf);
  for (int i = 0; i < kSrbStates; ++i) s.Q[i] = q[i];
  s.R = yaml::getDouble(node, prefix, "R", 0.0, yaml::kInf);
  if (s.R <= 0.0) throw ConfigError(yaml::join(prefix, "R"), "must be > 0");
  s.mu = yaml::getDouble(node, prefix, "mu", 0.0, kMaxMu);
  if (s.mu <= 0.0) throw ConfigError(yaml::join(prefix, "mu"), "must be > 0");
  s.fz_min = yaml::getDouble(node, prefix, "fz_min", 0.0, yaml::kInf);
  s.fz_max = yaml::getDouble(node, prefix, "fz_max", 0.0, yaml::kInf);
  if (s.fz_max <= s.fz_min) throw ConfigError(yaml::join(prefix, "fz_max"), "must be above fz_min");
  s.manipulation_states = yaml::getBool(node, prefix, "manipulation_states", true);
  return s;
}

UnifiedMpc::UnifiedMpc(const MpcSettings& settings, const SrbModelParams& model, std::unique_ptr<QpSolver> solver)
    : settings_(settings), model_(model), solver_(std::move(solver)) {
  if (!solver_) throw std::invalid_argument("UnifiedMpc: solver is null");
  const int nx = numStates();
  const int h = settings_.horizon;
  A_.setZero(nx, nx);
  B_.setZero(nx, kForceInputs);
  Ad_.setZero(nx, nx);
  Bd_.setZero(nx, kForceInputs);
  Aqp_.setZero(nx * h, nx);
  Bqp_.resize(nx * h, kForceInputs * h);
  weighted_bqp_.resize(nx * h, kForceInputs * h);
  ad_pow_bd_.setZero(nx, kForceInputs * h);
  sqrt_l_.setZero(nx * h);
  for (int k = 0; k < h; ++k) {
    sqrt_l_.segment(k * nx, kSrbStates) = settings_.Q.cwiseSqrt();  // F_b/m states carry no weight
  }
  x0_aug_.setZero(nx);
  x_des_stack_.setZero(nx * h);
  residual_.setZero(nx * h);
  var_index_.assign(h, PerLeg<int>{});
  prev_forces_.assign(h, PerLeg<Vec3>{});
  prev_contact_.assign(h, PerLeg<bool>{});
}

int UnifiedMpc::variableIndex(int step, int leg) const {
  if (step < 0 || step >= static_cast<int>(var_index_.size()) || leg < 0 || leg >= kNumLegs) return -1;
  return var_index_[step][leg];
}

void UnifiedMpc::horizonForces(const VecX& u, std::vector<PerLeg<Vec3>>* forces) const {
  for (std::size_t k = 0; k < var_index_.size(); ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int col = var_index_[k][leg];
      (*forces)[k][leg] = col >= 0 ? Vec3(u.segment<3>(col)) : Vec3::Zero();
    }
  }
}

MpcOutput UnifiedMpc::solve(const MpcInput& in) {
  last_input_ = in;
  MpcOutput out;
  for (Vec3& f : out.force_world) f.setZero();
  const int h = settings_.horizon;
  const int nx = numStates();

  if (static_cast<int>(in.x_des.size()) != h || static_cast<int>(in.contact.size()) != h ||
      !in.x0.allFinite() || !finite(in.foot_rel_world) || !in.F_b.allFinite()) {
    out.status = QpStatus::InvalidInput;
    have_prev_ = false;
    return out;
  }
  for (const SrbState& x : in.x_des) {
    if (!x.allFinite()) {
      out.status = QpStatus::InvalidInput;
      have_prev_ = false;
      return out;
    }
  }

  // Decision variables: stance forces only.
  int nvar = 0;
  for (int k = 0; k < h; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      var_index_[k][leg] = in.contact[k][leg] ? nvar : -1;
      if (in.contact[k][leg]) nvar += 3;
    }
  }
  out.num_variables = nvar;

  // One ZOH model for the whole horizon (current yaw, given feet).
  srbContinuousDynamics(model_, in.x0[kYawState], in.foot_rel_world, nx, &A_, &B_);
  zohDiscretize(A_, B_, settings_.dt, &Ad_, &Bd_);

  // Aqp block k = Ad^{k+1}; ad_pow_bd_ block i = Ad^i Bd.
  Aqp_.topRows(nx) = Ad_;
  ad_pow_bd_.leftCols(kForceInputs) = Bd_;
  for (int k = 1; k < h; ++k) {
    Aqp_.middleRows(k * nx, nx).noalias() = Ad_ * Aqp_.middleRows((k - 1) * nx, nx);
    ad_pow_bd_.middleCols(k * kForceInputs, kForceInputs).noalias() =
        Ad_ * ad_pow_bd_.middleCols((k - 1) * kForceInputs, kForceInputs);
  }
  // Bqp: the column of the force of `leg` at step j affects x_{k+1} for k >= j through Ad^{k-j} Bd.
  Bqp_.resize(nx * h, nvar);
  Bqp_.setZero();
  for (int j = 0; j < h; ++j) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int col = var_index_[j][leg];
      if (col < 0) continue;
      for (int k = j; k < h; ++k) {
        Bqp_.block(k * nx, col, nx, 3) = ad_pow_bd_.block(0, (k - j) * kForceInputs + 3 * leg, nx, 3);
      }
    }
  }

  x0_aug_.head<kSrbStates>() = in.x0;
  if (nx == kUnifiedStates) x0_aug_.tail<3>() = in.F_b / model_.mass;
  for (int k = 0; k < h; ++k) x_des_stack_.segment(k * nx, kSrbStates) = in.x_des[k];
  if (nvar == 0) {
    // Nothing to decide (all legs in swing over the whole horizon).
    problem_.H.resize(0, 0);
    problem_.g.resize(0);
    problem_.A.resize(0, 0);
    problem_.lb.resize(0);
    problem_.ub.resize(0);
    problem_.lbA.resize(0);
    problem_.ubA.resize(0);
    out.status = QpStatus::Success;
    have_prev_ = false;
    return out;
  }

  // H = 2 (Bqp' L Bqp + R I), g = 2 Bqp' L (Aqp x0 - X_des); built from sqrt(L) Bqp so H is exactly symmetric.
  residual_.noalias() = Aqp_ * x0_aug_;
  residual_ -= x_des_stack_;
  weighted_bqp_.resize(nx * h, nvar);
  weighted_bqp_.noalias() = sqrt_l_.asDiagonal() * Bqp_;
  QpProblem& p = problem_;
  p.H.resize(nvar, nvar);
  p.H.setZero();
  p.H.selfadjointView<Eigen::Lower>().rankUpdate(weighted_bqp_.transpose(), 2.0);
  p.H.triangularView<Eigen::StrictlyUpper>() = p.H.transpose();
  p.H.diagonal().array() += 2.0 * settings_.R;
  residual_.array() *= sqrt_l_.array();
  p.g.resize(nvar);
  p.g.noalias() = 2.0 * weighted_bqp_.transpose() * residual_;

  const int nforces = nvar / 3;
  p.lb.resize(nvar);
  p.ub.resize(nvar);
  p.A.resize(kFrictionRows * nforces, nvar);
  p.A.setZero();
  p.lbA.resize(kFrictionRows * nforces);
  p.ubA.resize(kFrictionRows * nforces);
  p.lbA.setConstant(-kNoBound);
  p.ubA.setZero();
  const double mu = settings_.mu;
  for (int f = 0; f < nforces; ++f) {
    const int c = 3 * f;
    p.lb.segment<3>(c) << -kNoBound, -kNoBound, settings_.fz_min;
    p.ub.segment<3>(c) << kNoBound, kNoBound, settings_.fz_max;
    const int r = kFrictionRows * f;
    p.A(r + 0, c + 0) = 1.0;
    p.A(r + 1, c + 0) = -1.0;
    p.A(r + 2, c + 1) = 1.0;
    p.A(r + 3, c + 1) = -1.0;
    p.A.block(r, c + 2, kFrictionRows, 1).setConstant(-mu);
  }

  // Warm start: previous solution shifted by one step where the leg was and is in stance, else standing.
  warm_start_.resize(nvar);
  for (int k = 0; k < h; ++k) {
    int n_stance = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) n_stance += in.contact[k][leg] ? 1 : 0;
    const double fz_stand =
        std::min(settings_.fz_max, std::max(settings_.fz_min, model_.mass * in.x0[kGravityState] / std::max(1, n_stance)));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int col = var_index_[k][leg];
      if (col < 0) continue;
      if (have_prev_ && k + 1 < h && prev_contact_[k + 1][leg]) {
        warm_start_.segment<3>(col) = prev_forces_[k + 1][leg];
      } else {
        warm_start_.segment<3>(col) << 0.0, 0.0, fz_stand;
      }
    }
  }

  out.status = have_prev_ ? solver_->hotstart(p, warm_start_) : solver_->init(p);
  out.iterations = solver_->iterations();
  if (out.status != QpStatus::Success || solver_->solution().size() != nvar) {
    if (out.status == QpStatus::Success) out.status = QpStatus::NumericalError;
    have_prev_ = false;
    return out;
  }

  const VecX& u = solver_->solution();
  for (int k = 0; k < h; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int col = var_index_[k][leg];
      prev_contact_[k][leg] = col >= 0;
      prev_forces_[k][leg] = col >= 0 ? Vec3(u.segment<3>(col)) : Vec3::Zero();
    }
  }
  have_prev_ = true;
  out.force_world = prev_forces_[0];
  return out;
}

}  // namespace adaptive_locomanip
