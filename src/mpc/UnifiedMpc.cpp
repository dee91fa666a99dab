#include "adaptive_locomanip/mpc/UnifiedMpc.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace {
constexpr int kForceInputs = 3 * kNumLegs;
constexpr double kNoBound = 1e20;     // QpProblem's "no bound"
constexpr int kMaxHorizon = 50;
constexpr double kMaxMu = 2.0;
constexpr int kGravityState = 12;
constexpr int kYawState = 5;
// Bound multiplier guess for a force that has no previous solution (Ipopt lifts it to at least
// warm_start_mult_bound_push).
constexpr double kNewForceMultiplier = 1e-3;

// A ground normal closer than this to horizontal (its z component, for a unit normal) is refused: no
// walkable ground is that steep (75 deg).
constexpr double kMinNormalZ = 0.25;

// The octagon (UnifiedMpc.h): its faces are at this fraction of mu from the axis, cos(22.5 deg); its rays'
// corner square reaches sqrt2 times that.
const double kSqrt2 = std::sqrt(2.0);
const double kOctagonFace = std::cos(M_PI / 8.0);
const double kOctagonRay = kSqrt2 * kOctagonFace;
// Row i of the octagon's cut of ray i's corner, coefficient of ray (i + j) mod 4: sqrt2 cos(90 j deg) - 1.
const double kOctagonCut[UnifiedMpc::kRays] = {kSqrt2 - 1.0, -1.0, -kSqrt2 - 1.0, -1.0};

bool finite(const PerLeg<Vec3>& v) {
  for (const Vec3& x : v) {
    if (!x.allFinite()) return false;
  }
  return true;
}
}  // namespace

bool groundFrame(const Vec3& normal, Mat3* R) {
  if (!normal.allFinite() || normal.norm() == 0.0) return false;
  const Vec3 n = normal.normalized();
  if (n.z() < kMinNormalZ) return false;
  const Vec3 t1 = (Vec3::UnitX() - n.x() * n).normalized();
  R->col(0) = t1;
  R->col(1) = n.cross(t1);
  R->col(2) = n;
  return true;
}

double pyramidRatio(FrictionPyramid pyramid, const Vec3& f_G) {
  if (!(f_G.z() > 0.0)) return 0.0;
  const double tx = std::abs(f_G.x()), ty = std::abs(f_G.y());
  switch (pyramid) {
    case FrictionPyramid::Inscribed:
      return (tx + ty) / f_G.z();
    case FrictionPyramid::Octagon:
      // The face at 22.5 deg from the larger axis: (big cos 22.5 + small sin 22.5) / cos 22.5.
      return (std::max(tx, ty) + (kSqrt2 - 1.0) * std::min(tx, ty)) / f_G.z();
    case FrictionPyramid::Square:
      break;
  }
  return std::max(tx, ty) / f_G.z();
}

void MpcWeights::validate(const std::string& prefix) const {
  for (int i = 0; i < kSrbStates; ++i) {
    yaml::checkRange(Q[i], yaml::join(prefix, "Q") + "[" + std::to_string(i) + "]", 0.0, yaml::kInf);
  }
  yaml::checkRange(R, yaml::join(prefix, "R"), 0.0, yaml::kInf);
  if (R <= 0.0) throw ConfigError(yaml::join(prefix, "R"), "must be > 0");
}

MpcSettings MpcSettings::load(const YAML::Node& node, const std::string& prefix) {
  MpcSettings s;
  s.horizon = yaml::getInt(node, prefix, "horizon", 1, kMaxHorizon);
  s.dt = yaml::getDouble(node, prefix, "dt", 0.0, yaml::kInf);
  if (s.dt <= 0.0) throw ConfigError(yaml::join(prefix, "dt"), "must be > 0");
  MpcWeights w;
  const std::vector<double> q = yaml::getVector(node, prefix, "Q", kSrbStates, 0.0, yaml::kInf);
  for (int i = 0; i < kSrbStates; ++i) w.Q[i] = q[i];
  w.R = yaml::getDouble(node, prefix, "R", 0.0, yaml::kInf);
  w.validate(prefix);
  s.Q = w.Q;
  s.R = w.R;
  s.mu = yaml::getDouble(node, prefix, "mu", 0.0, kMaxMu);
  if (s.mu <= 0.0) throw ConfigError(yaml::join(prefix, "mu"), "must be > 0");
  const std::string pyramid = yaml::getString(node, prefix, "friction_pyramid");
  if (pyramid == "square") {
    s.pyramid = FrictionPyramid::Square;
  } else if (pyramid == "inscribed") {
    s.pyramid = FrictionPyramid::Inscribed;
  } else if (pyramid == "octagon") {
    s.pyramid = FrictionPyramid::Octagon;
  } else {
    throw ConfigError(yaml::join(prefix, "friction_pyramid"),
                      "must be square, inscribed or octagon, got '" + pyramid + "'");
  }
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
  const int max_forces = kNumLegs * h;
  rows_per_force_ = rowsPerForce(settings_.pyramid);
  setRays(settings_.mu);
  rays_ = rays_local_;
  slots_.resize(max_forces + 1);
  A_.setZero(nx, nx);
  B_.setZero(nx, kForceInputs);
  Ad_.setZero(nx, nx);
  Bd_.setZero(nx, kForceInputs);
  Aqp_.setZero(nx * h, nx);
  Bqp_.setZero(nx * h, 3 * max_forces);
  ad_pow_bd_.setZero(nx, kForceInputs * h);
  gram_.setZero(kForceInputs * h, kForceInputs * h);
  applyWeights();
  costate_.setZero(nx, h);
  force_gradient_.setZero(kForceInputs, h);
  x0_aug_.setZero(nx);
  x_des_stack_.setZero(nx * h);
  x_free_.setZero(nx * h);
  var_index_.assign(h, PerLeg<int>{});
  prev_weights_.assign(h, PerLeg<Eigen::Vector4d>{});
  prev_z_.assign(h, PerLeg<Eigen::Vector4d>{});
  prev_y_.assign(h, PerLeg<Eigen::Matrix<double, kMaxRowsPerForce, 1>>{});
  prev_contact_.assign(h, PerLeg<bool>{});
  last_input_.x_des.resize(h);
  last_input_.contact.resize(h);
}

void UnifiedMpc::applyWeights() {
  const int nx = numStates();
  const int h = settings_.horizon;
  sqrt_l_.setZero(nx * h);
  for (int k = 0; k < h; ++k) {
    sqrt_l_.segment(k * nx, kSrbStates) = settings_.Q.cwiseSqrt();  // F_b/m states carry no weight
  }
  weighted_states_.clear();
  for (int i = 0; i < kSrbStates; ++i) {
    if (settings_.Q[i] > 0.0) weighted_states_.push_back(i);
  }
  const int nq = static_cast<int>(weighted_states_.size());
  sqrt_q_.resize(nq);
  for (int r = 0; r < nq; ++r) sqrt_q_[r] = std::sqrt(settings_.Q[weighted_states_[r]]);
  weighted_pow_bd_.setZero(nq, kForceInputs * h);
  q_.setZero(nx);
  q_.head<kSrbStates>() = settings_.Q;
}

void UnifiedMpc::setWeights(const MpcWeights& weights) {
  weights.validate("mpc");
  settings_.Q = weights.Q;
  settings_.R = weights.R;
  applyWeights();
  prediction_built_ = false;
}

UnifiedMpc::QpSlot& UnifiedMpc::slotFor(int num_forces) {
  QpSlot& slot = slots_[num_forces];
  QpProblem& p = slot.problem;
  const int n = kRays * num_forces;
  const int rows = rows_per_force_;
  const int m = rows * num_forces;
  if (p.g.size() == n && p.lbA.size() == m) return slot;
  slot.x.setZero(n);
  slot.duals.z_lower.setZero(n);
  slot.duals.z_upper.setZero(n);
  slot.duals.y.setZero(m);
  p.H.setZero(n, n);
  p.g.setZero(n);
  p.lb.setZero(n);
  p.ub.setConstant(n, kNoBound);
  p.A.setZero(m, n);
  p.lbA.resize(m);
  p.ubA.resize(m);
  for (int f = 0; f < num_forces; ++f) {
    const int r = rows * f;
    p.A.block<1, kRays>(r, kRays * f).setOnes();  // fz = sum(lambda)
    p.lbA[r] = settings_.fz_min;
    p.ubA[r] = settings_.fz_max;
    for (int i = 0; i + 1 < rows; ++i) {  // the octagon's cut of ray i's corner
      for (int j = 0; j < kRays; ++j) p.A(r + 1 + i, kRays * f + (i + j) % kRays) = kOctagonCut[j];
      p.lbA[r + 1 + i] = -kNoBound;
      p.ubA[r + 1 + i] = 0.0;
    }
  }
  return slot;
}

int UnifiedMpc::variableIndex(int step, int leg) const {
  if (step < 0 || step >= static_cast<int>(var_index_.size()) || leg < 0 || leg >= kNumLegs) return -1;
  return var_index_[step][leg];
}

void UnifiedMpc::horizonForces(const VecX& u, std::vector<PerLeg<Vec3>>* forces) const {
  for (std::size_t k = 0; k < var_index_.size(); ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int col = var_index_[k][leg];
      (*forces)[k][leg] = col >= 0 ? Vec3(rays_ * u.segment<kRays>(col)) : Vec3::Zero();
    }
  }
}

void UnifiedMpc::lastSolutionForces(std::vector<PerLeg<Vec3>>* forces) const {
  for (std::size_t k = 0; k < forces->size(); ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const bool solved = have_prev_ && k < prev_contact_.size() && prev_contact_[k][leg];
      (*forces)[k][leg] = solved ? Vec3(rays_ * prev_weights_[k][leg]) : Vec3::Zero();
    }
  }
}

void UnifiedMpc::buildPrediction() const {
  if (prediction_built_) return;
  const int h = settings_.horizon;
  const int nx = numStates();
  // Aqp block k = Ad^{k+1}. Bqp: the column of the force of `leg` at step j affects x_{k+1} for k >= j
  // through Ad^{k-j} Bd.
  Aqp_.topRows(nx) = Ad_;
  for (int k = 1; k < h; ++k) Aqp_.middleRows(k * nx, nx).noalias() = Ad_ * Aqp_.middleRows((k - 1) * nx, nx);
  for (int j = 0; j < h; ++j) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int col = var_index_[j][leg];
      if (col < 0) continue;
      const int fcol = 3 * (col / kRays);
      Bqp_.block(0, fcol, nx * j, 3).setZero();
      for (int k = j; k < h; ++k) {
        Bqp_.block(k * nx, fcol, nx, 3) = ad_pow_bd_.block(0, (k - j) * kForceInputs + 3 * leg, nx, 3);
      }
    }
  }
  prediction_built_ = true;
}

void UnifiedMpc::condense(QpProblem* p) {
  // In forces F: H = 2 (Bqp' L Bqp + R I), g = 2 Bqp' L (Aqp x0 - X_des); in ray weights u (F = T u): T' H T
  // and T' g. The forces of steps j <= l, d = l - j, meet in the states x_{k+1}, k >= l:
  //   (Bqp' L Bqp)_{jl} = sum_{k=l}^{h-1} (Ad^{k-j} Bd)' Q Ad^{k-l} Bd = sum_{m=0}^{h-1-l} gram_(m + d, m),
  // a running sum over m shared by all (j, l) of one d (l = h-1-m). The gradient by the backward recursion
  //   (Bqp' L (Aqp x0 - X_des))_j = Bd' c_j,  c_j = Q (x_{j+1} - x_des,j+1) + Ad' c_{j+1}.
  // H is filled block by block, each written with its mirror, so that it is exactly symmetric.
  using ForceBlock = Eigen::Matrix<double, kForceInputs, kForceInputs>;
  const int h = settings_.horizon;
  const int nx = numStates();
  for (int r = 0; r < static_cast<int>(weighted_states_.size()); ++r) {
    weighted_pow_bd_.row(r) = sqrt_q_[r] * ad_pow_bd_.row(weighted_states_[r]);
  }
  if (weighted_states_.empty()) {
    gram_.setZero();  // Eigen's product kernel divides by the inner size
  } else {
    gram_.triangularView<Eigen::Lower>() = weighted_pow_bd_.transpose() * weighted_pow_bd_;
  }
  for (int k = 0; k < h; ++k) {
    auto block = gram_.block<kForceInputs, kForceInputs>(kForceInputs * k, kForceInputs * k);
    block.triangularView<Eigen::StrictlyUpper>() = block.transpose();
  }

  const Eigen::Matrix<double, kRays, 3> two_rays_t = 2.0 * rays_.transpose();
  const Eigen::Matrix<double, kRays, kRays> diag_term = 2.0 * settings_.R * rays_gram_;
  for (int d = 0; d < h; ++d) {
    ForceBlock z = ForceBlock::Zero();
    for (int m = 0; m < h - d; ++m) {
      z += gram_.block<kForceInputs, kForceInputs>(kForceInputs * (m + d), kForceInputs * m);
      const int l = h - 1 - m;
      const int j = l - d;
      for (int a = 0; a < kNumLegs; ++a) {
        const int row = var_index_[j][a];
        if (row < 0) continue;
        for (int b = d == 0 ? a : 0; b < kNumLegs; ++b) {
          const int col = var_index_[l][b];
          if (col < 0) continue;
          const Eigen::Matrix<double, 3, kRays> zt = z.block<3, 3>(3 * a, 3 * b) * rays_;
          Eigen::Matrix<double, kRays, kRays> block = two_rays_t * zt;
          if (row == col) {
            block += diag_term;
            block.triangularView<Eigen::StrictlyUpper>() = block.transpose();
          }
          p->H.block<kRays, kRays>(row, col) = block;
          p->H.block<kRays, kRays>(col, row) = block.transpose();
        }
      }
    }
  }
  for (int j = h - 1; j >= 0; --j) {
    costate_.col(j) = q_.cwiseProduct(x_free_.segment(j * nx, nx) - x_des_stack_.segment(j * nx, nx));
    if (j + 1 < h) costate_.col(j).noalias() += Ad_.transpose() * costate_.col(j + 1);
  }
  force_gradient_.noalias() = Bd_.transpose() * costate_;
  for (int j = 0; j < h; ++j) {
    for (int a = 0; a < kNumLegs; ++a) {
      const int col = var_index_[j][a];
      if (col >= 0) p->g.segment<kRays>(col).noalias() = two_rays_t * force_gradient_.block<3, 1>(3 * a, j);
    }
  }
}

QpProblem UnifiedMpc::referenceProblem() const {
  buildPrediction();
  const int nf = num_forces_;
  const int n = 3 * nf;
  const MatX weighted = sqrt_l_.asDiagonal() * Bqp_.leftCols(n);
  VecX residual = Aqp_ * x0_aug_ - x_des_stack_;
  residual.array() *= sqrt_l_.array();
  // Variables f_G = G' f per force: the world columns of Bqp times G (block diagonal).
  MatX weighted_g(weighted.rows(), n);
  for (int f = 0; f < nf; ++f) weighted_g.middleCols<3>(3 * f) = weighted.middleCols<3>(3 * f) * ground_frame_;
  QpProblem p;
  p.H = 2.0 * weighted_g.transpose() * weighted_g;
  p.H = 0.5 * (p.H + p.H.transpose()).eval();
  p.H.diagonal().array() += 2.0 * settings_.R;  // |f|^2 = |f_G|^2
  p.g = 2.0 * weighted_g.transpose() * residual;
  p.lb.resize(n);
  p.ub.resize(n);
  const int faces = referenceRowsPerForce(settings_.pyramid);
  p.A.setZero(faces * nf, n);
  p.lbA.setConstant(faces * nf, -kNoBound);
  p.ubA.setZero(faces * nf);
  const double mu = rays_mu_;
  for (int f = 0; f < nf; ++f) {
    const int c = 3 * f;
    p.lb.segment<3>(c) << -kNoBound, -kNoBound, settings_.fz_min;
    p.ub.segment<3>(c) << kNoBound, kNoBound, settings_.fz_max;
    const int r = faces * f;
    if (settings_.pyramid == FrictionPyramid::Octagon) {
      for (int k = 0; k < faces; ++k) {  // n_k . (fx, fy) - mu cos(22.5 deg) fz <= 0, n_k at 22.5 + 45 k deg
        const double a = M_PI / 8.0 + k * M_PI / 4.0;
        p.A(r + k, c + 0) = std::cos(a);
        p.A(r + k, c + 1) = std::sin(a);
        p.A(r + k, c + 2) = -mu * kOctagonFace;
      }
      continue;
    }
    if (settings_.pyramid == FrictionPyramid::Inscribed) {
      const double sx[4] = {1.0, 1.0, -1.0, -1.0}, sy[4] = {1.0, -1.0, -1.0, 1.0};
      for (int k = 0; k < 4; ++k) {  // +-fx +-fy - mu fz <= 0
        p.A(r + k, c + 0) = sx[k];
        p.A(r + k, c + 1) = sy[k];
      }
    } else {
      p.A(r + 0, c + 0) = 1.0;   //  fx - mu fz <= 0
      p.A(r + 1, c + 0) = -1.0;  // -fx - mu fz <= 0
      p.A(r + 2, c + 1) = 1.0;
      p.A(r + 3, c + 1) = -1.0;
    }
    p.A.block(r, c + 2, 4, 1).setConstant(-mu);
  }
  return p;
}

void UnifiedMpc::referenceForces(const VecX& f, std::vector<PerLeg<Vec3>>* forces) const {
  for (std::size_t k = 0; k < var_index_.size(); ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int col = var_index_[k][leg];
      (*forces)[k][leg] = col >= 0 ? Vec3(ground_frame_ * f.segment<3>(3 * (col / kRays))) : Vec3::Zero();
    }
  }
}

void UnifiedMpc::setRays(double mu) {
  rays_mu_ = mu;
  if (settings_.pyramid == FrictionPyramid::Octagon) {
    for (int i = 0; i < kRays; ++i) {
      const double a = M_PI / 8.0 + i * M_PI / 2.0;
      rays_local_.col(i) << kOctagonRay * mu * std::cos(a), kOctagonRay * mu * std::sin(a), 1.0;
    }
  } else if (settings_.pyramid == FrictionPyramid::Inscribed) {
    rays_local_ << mu, 0.0, -mu, 0.0,  //
        0.0, mu, 0.0, -mu,              //
        1.0, 1.0, 1.0, 1.0;
  } else {
    rays_local_ << mu, mu, -mu, -mu,  //
        mu, -mu, -mu, mu,              //
        1.0, 1.0, 1.0, 1.0;
  }
  rays_gram_ = rays_local_.transpose() * rays_local_;
}

MpcOutput UnifiedMpc::solve(const MpcInput& in) {
  MpcOutput out;
  for (Vec3& f : out.force_world) f.setZero();
  const int h = settings_.horizon;
  const int nx = numStates();

  if (static_cast<int>(in.x_des.size()) != h || static_cast<int>(in.contact.size()) != h ||
      !in.x0.allFinite() || !finite(in.foot_rel_world) || !in.F_b.allFinite() || !(in.mu >= 0.0) ||
      in.mu > kMaxMu ||
      !groundFrame(in.ground_normal, &ground_frame_)) {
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
  last_input_.x0 = in.x0;
  last_input_.F_b = in.F_b;
  last_input_.foot_rel_world = in.foot_rel_world;
  last_input_.ground_normal = in.ground_normal;
  last_input_.mu = in.mu;
  const double mu = in.mu > 0.0 ? in.mu : settings_.mu;
  if (mu != rays_mu_) setRays(mu);
  rays_.noalias() = ground_frame_ * rays_local_;
  for (int k = 0; k < h; ++k) {
    last_input_.x_des[k] = in.x_des[k];
    last_input_.contact[k] = in.contact[k];
  }

  // Decision variables: the ray weights of the stance forces only.
  int nforces = 0;
  for (int k = 0; k < h; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      var_index_[k][leg] = in.contact[k][leg] ? kRays * nforces : -1;
      if (in.contact[k][leg]) ++nforces;
    }
  }
  const int nvar = kRays * nforces;
  num_forces_ = nforces;
  out.num_variables = nvar;

  // One ZOH model for the whole horizon (current yaw, given feet).
  srbContinuousDynamics(model_, in.x0[kYawState], in.foot_rel_world, nx, &A_, &B_);
  zohDiscretize(A_, B_, settings_.dt, &Ad_, &Bd_, &zoh_work_);
  prediction_built_ = false;

  // ad_pow_bd_ block i = Ad^i Bd; x_free_ block k = Ad^{k+1} [x0; F_b/m].
  ad_pow_bd_.leftCols(kForceInputs) = Bd_;
  for (int k = 1; k < h; ++k) {
    ad_pow_bd_.middleCols(k * kForceInputs, kForceInputs).noalias() =
        Ad_ * ad_pow_bd_.middleCols((k - 1) * kForceInputs, kForceInputs);
  }
  x0_aug_.head<kSrbStates>() = in.x0;
  if (nx == kUnifiedStates) x0_aug_.tail<3>() = in.F_b / model_.mass;
  x_free_.head(nx).noalias() = Ad_ * x0_aug_;
  for (int k = 1; k < h; ++k) x_free_.segment(k * nx, nx).noalias() = Ad_ * x_free_.segment((k - 1) * nx, nx);
  for (int k = 0; k < h; ++k) x_des_stack_.segment(k * nx, kSrbStates) = in.x_des[k];
  QpSlot& slot = slotFor(nforces);
  QpProblem& p = slot.problem;
  if (nvar == 0) {
    // Nothing to decide (all legs in swing over the whole horizon).
    out.status = QpStatus::Success;
    have_prev_ = false;
    return out;
  }

  condense(&p);

  // Warm start: the previous solution and its multipliers shifted by one step where the leg was and is
  // in stance; elsewhere the weight shared evenly, straight up, with small bound multipliers.
  for (int k = 0; k < h; ++k) {
    int n_stance = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) n_stance += in.contact[k][leg] ? 1 : 0;
    const double fz_stand =
        std::min(settings_.fz_max, std::max(settings_.fz_min, model_.mass * in.x0[kGravityState] / std::max(1, n_stance)));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int col = var_index_[k][leg];
      if (col < 0) continue;
      const int row = col / kRays;
      const int j = k + 1;
      if (have_prev_ && j < h && prev_contact_[j][leg]) {
        slot.x.segment<kRays>(col) = prev_weights_[j][leg];
        slot.duals.z_lower.segment<kRays>(col) = prev_z_[j][leg];
        slot.duals.y.segment(rows_per_force_ * row, rows_per_force_) = prev_y_[j][leg].head(rows_per_force_);
      } else {
        slot.x.segment<kRays>(col).setConstant(fz_stand / kRays);
        slot.duals.z_lower.segment<kRays>(col).setConstant(kNewForceMultiplier);
        slot.duals.y.segment(rows_per_force_ * row, rows_per_force_).setZero();
      }
    }
  }

  if (!have_prev_) {
    out.status = solver_->init(p);
  } else if (have_prev_duals_) {
    out.status = solver_->hotstart(p, slot.x, slot.duals);
  } else {
    out.status = solver_->hotstart(p, slot.x);
  }
  out.iterations = solver_->iterations();
  if (out.status != QpStatus::Success || solver_->solution().size() != nvar) {
    if (out.status == QpStatus::Success) out.status = QpStatus::NumericalError;
    have_prev_ = false;
    return out;
  }

  const VecX& u = solver_->solution();
  const QpDuals& duals = solver_->duals();
  have_prev_duals_ = duals.z_lower.size() == nvar && duals.y.size() == rows_per_force_ * nforces;
  for (int k = 0; k < h; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int col = var_index_[k][leg];
      prev_contact_[k][leg] = col >= 0;
      if (col >= 0) {
        prev_weights_[k][leg] = u.segment<kRays>(col);
        if (have_prev_duals_) {
          prev_z_[k][leg] = duals.z_lower.segment<kRays>(col);
          prev_y_[k][leg].head(rows_per_force_) = duals.y.segment(rows_per_force_ * (col / kRays), rows_per_force_);
        }
      }
    }
  }
  have_prev_ = true;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int col = var_index_[0][leg];
    if (col >= 0) out.force_world[leg] = rays_ * u.segment<kRays>(col);
  }
  return out;
}

}  // namespace adaptive_locomanip
