#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/mpc/UnifiedMpc.h"
#include "adaptive_locomanip/qp/IpoptQpSolver.h"

using namespace adaptive_locomanip;

namespace {

constexpr double kG = 9.81;
constexpr double kHeight = 0.3;

SrbModelParams a1Model() {
  SrbModelParams m;
  m.mass = 12.45;
  m.inertia_body = Eigen::Vector3d(0.0168, 0.0565, 0.064).asDiagonal();
  return m;
}

YAML::Node controllerYaml() { return yaml::loadFile("config/controller.yaml"); }

MpcSettings mpcSettings(bool manipulation_states = true) {
  MpcSettings s = MpcSettings::load(yaml::child(controllerYaml(), "", "mpc"), "mpc");
  s.manipulation_states = manipulation_states;
  return s;
}

IpoptQpSettings qpSettings() { return IpoptQpSettings::load(yaml::child(controllerYaml(), "", "qp"), "qp"); }

// The solver is owned by the MPC; `raw` lets a test look at the full QP solution.
UnifiedMpc makeMpc(const MpcSettings& s, IpoptQpSolver** raw = nullptr, const IpoptQpSettings& qp = qpSettings()) {
  auto solver = std::make_unique<IpoptQpSolver>(qp);
  if (raw) *raw = solver.get();
  return UnifiedMpc(s, a1Model(), std::move(solver));
}

PerLeg<Vec3> symmetricFeet() {
  return {Vec3(0.183, -0.13, -kHeight), Vec3(0.183, 0.13, -kHeight), Vec3(-0.183, -0.13, -kHeight),
          Vec3(-0.183, 0.13, -kHeight)};
}

SrbState standingState() {
  SrbState x = SrbState::Zero();
  x[2] = kHeight;
  x[12] = kG;
  return x;
}

// x0 on a constant-velocity trajectory along x; x_des continues it.
MpcInput constantVelocityInput(const MpcSettings& s, double vx, const PerLeg<bool>& stance) {
  MpcInput in;
  in.x0 = standingState();
  in.x0[6] = vx;
  for (int k = 0; k < s.horizon; ++k) {
    SrbState x = in.x0;
    x[0] += vx * (k + 1) * s.dt;
    in.x_des.push_back(x);
    in.contact.push_back(stance);
  }
  in.foot_rel_world = symmetricFeet();
  return in;
}

// Trot with period = horizon: FR+RL stance in the first half, FL+RR in the second.
std::vector<PerLeg<bool>> trotTable(int horizon) {
  std::vector<PerLeg<bool>> table;
  for (int k = 0; k < horizon; ++k) {
    const bool first = k < horizon / 2;
    table.push_back({first, !first, !first, first});
  }
  return table;
}

Vec3 sumForces(const MpcOutput& out) {
  Vec3 s = Vec3::Zero();
  for (const Vec3& f : out.force_world) s += f;
  return s;
}

const PerLeg<bool> kAllStance = {true, true, true, true};

// The pyramid's edge rays in the terrain frame, as columns, from their definition (UnifiedMpc.h).
Eigen::Matrix<double, 3, 4> edgeRays(const MpcSettings& s) {
  Eigen::Matrix<double, 3, 4> rays;
  if (s.pyramid == FrictionPyramid::Octagon) {
    // The square of the octagon's faces at 67.5 + 90 i deg (distance mu cos 22.5): corners at 22.5 + 90 i
    // deg, sqrt2 mu cos 22.5 out.
    for (int i = 0; i < 4; ++i) {
      const double a = (22.5 + 90.0 * i) * M_PI / 180.0, r = std::sqrt(2.0) * std::cos(M_PI / 8.0) * s.mu;
      rays.col(i) << r * std::cos(a), r * std::sin(a), 1.0;
    }
  } else if (s.pyramid == FrictionPyramid::Inscribed) {
    rays << s.mu, 0, -s.mu, 0,  //
        0, s.mu, 0, -s.mu,      //
        1, 1, 1, 1;
  } else {
    rays << s.mu, s.mu, -s.mu, -s.mu,  //
        s.mu, -s.mu, -s.mu, s.mu,      //
        1, 1, 1, 1;
  }
  return rays;
}

// The QP of the MPC problem `in` built the straightforward way, from its definition: Ad, Bd by the matrix
// exponential, the whole prediction matrices by powers of Ad, H and g by dense products, in forces F and then
// in ray weights u (F = T u).
QpProblem denseReferenceQp(const MpcSettings& s, const MpcInput& in) {
  const int nx = s.manipulation_states ? kUnifiedStates : kSrbStates;
  const int h = s.horizon;
  MatX A, B, Ad, Bd;
  srbContinuousDynamics(a1Model(), in.x0[5], in.foot_rel_world, nx, &A, &B);
  zohDiscretize(A, B, s.dt, &Ad, &Bd);
  std::vector<std::pair<int, int>> forces;  // (step, leg), step-major
  for (int k = 0; k < h; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (in.contact[k][leg]) forces.emplace_back(k, leg);
    }
  }
  const int nf = static_cast<int>(forces.size());
  std::vector<MatX> ad_pow(h + 1, MatX::Identity(nx, nx));
  for (int i = 1; i <= h; ++i) ad_pow[i] = Ad * ad_pow[i - 1];
  MatX Aqp(nx * h, nx);
  MatX Bqp = MatX::Zero(nx * h, 3 * nf);
  for (int k = 0; k < h; ++k) Aqp.middleRows(k * nx, nx) = ad_pow[k + 1];
  for (int f = 0; f < nf; ++f) {
    const int j = forces[f].first;
    for (int k = j; k < h; ++k) Bqp.block(k * nx, 3 * f, nx, 3) = ad_pow[k - j] * Bd.middleCols(3 * forces[f].second, 3);
  }
  VecX x0 = VecX::Zero(nx);
  x0.head(kSrbStates) = in.x0;
  if (nx == kUnifiedStates) x0.tail(3) = in.F_b / a1Model().mass;
  VecX L = VecX::Zero(nx * h);
  VecX x_des = VecX::Zero(nx * h);
  for (int k = 0; k < h; ++k) {
    L.segment(k * nx, kSrbStates) = s.Q;
    x_des.segment(k * nx, kSrbStates) = in.x_des[k];
  }
  const MatX Hf = 2.0 * (Bqp.transpose() * L.asDiagonal() * Bqp + s.R * MatX::Identity(3 * nf, 3 * nf));
  const VecX gf = 2.0 * Bqp.transpose() * L.asDiagonal() * (Aqp * x0 - x_des);
  // The rays in the terrain frame G of the ground normal (GroundFrameOfAHandDerivedSlope checks G).
  Mat3 G;
  EXPECT_TRUE(groundFrame(in.ground_normal, &G));
  const Eigen::Matrix<double, 3, 4> rays = edgeRays(s);
  MatX T = MatX::Zero(3 * nf, 4 * nf);
  for (int f = 0; f < nf; ++f) T.block<3, 4>(3 * f, 4 * f) = G * rays;
  QpProblem p;
  p.H = T.transpose() * Hf * T;
  p.g = T.transpose() * gf;
  p.lb = VecX::Zero(4 * nf);
  p.ub = VecX::Constant(4 * nf, 1e20);
  // Per force: n.f = sum of the ray weights; for the octagon then its four faces that the rays' square does
  // not make, n_i . (t1.f, t2.f) <= mu cos(22.5 deg) n.f with n_i along ray i, over mu cos(22.5 deg).
  const int rows = UnifiedMpc::rowsPerForce(s.pyramid);
  p.A = MatX::Zero(rows * nf, 4 * nf);
  p.lbA = VecX::Constant(rows * nf, -1e20);
  p.ubA = VecX::Zero(rows * nf);
  for (int f = 0; f < nf; ++f) {
    p.A.block<1, 4>(rows * f, 4 * f).setOnes();
    p.lbA[rows * f] = s.fz_min;
    p.ubA[rows * f] = s.fz_max;
    const double face = s.mu * std::cos(M_PI / 8.0);
    for (int i = 0; i + 1 < rows; ++i) {
      const Eigen::Vector2d n = rays.col(i).head<2>().normalized();
      p.A.block<1, 4>(rows * f + 1 + i, 4 * f) = (n.transpose() * rays.topRows<2>() - face * rays.row(2)) / face;
    }
  }
  return p;
}

}  // namespace

TEST(MpcSettingsTest, LoadsAndRejects) {
  const MpcSettings s = mpcSettings();
  EXPECT_EQ(s.horizon, 10);
  EXPECT_DOUBLE_EQ(s.dt, 0.04);
  EXPECT_DOUBLE_EQ(s.Q[2], 50.0);
  EXPECT_DOUBLE_EQ(s.Q[12], 0.0);
  EXPECT_DOUBLE_EQ(s.R, 1e-5);
  EXPECT_DOUBLE_EQ(s.mu, 0.5);
  EXPECT_TRUE(s.pyramid == FrictionPyramid::Square);  // Cheetah-Software's
  EXPECT_TRUE(s.manipulation_states);
  const YAML::Node good = yaml::child(controllerYaml(), "", "mpc");
  auto withValue = [&](const std::string& key, const std::string& value) {
    YAML::Node n = YAML::Clone(good);
    n[key] = YAML::Load(value);
    return n;
  };
  EXPECT_THROW(MpcSettings::load(withValue("horizon", "0"), "mpc"), ConfigError);
  EXPECT_THROW(MpcSettings::load(withValue("horizon", "51"), "mpc"), ConfigError);
  EXPECT_THROW(MpcSettings::load(withValue("dt", "0.0"), "mpc"), ConfigError);
  EXPECT_THROW(MpcSettings::load(withValue("R", "0.0"), "mpc"), ConfigError);
  EXPECT_THROW(MpcSettings::load(withValue("mu", "0.0"), "mpc"), ConfigError);
  EXPECT_THROW(MpcSettings::load(withValue("mu", "2.5"), "mpc"), ConfigError);
  EXPECT_THROW(MpcSettings::load(withValue("fz_min", "-1.0"), "mpc"), ConfigError);
  EXPECT_THROW(MpcSettings::load(withValue("fz_max", "5.0"), "mpc"), ConfigError);
  EXPECT_THROW(MpcSettings::load(withValue("Q", "[1.0, 2.0]"), "mpc"), ConfigError);
  EXPECT_THROW(MpcSettings::load(withValue("Q", "[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, -1]"), "mpc"), ConfigError);
  EXPECT_FALSE(MpcSettings::load(withValue("manipulation_states", "false"), "mpc").manipulation_states);
  EXPECT_TRUE(MpcSettings::load(withValue("friction_pyramid", "inscribed"), "mpc").pyramid ==
              FrictionPyramid::Inscribed);
  EXPECT_TRUE(MpcSettings::load(withValue("friction_pyramid", "octagon"), "mpc").pyramid == FrictionPyramid::Octagon);
  EXPECT_TRUE(MpcSettings::load(withValue("friction_pyramid", "square"), "mpc").pyramid == FrictionPyramid::Square);
  EXPECT_THROW(MpcSettings::load(withValue("friction_pyramid", "round"), "mpc"), ConfigError);
}

// The pyramids' measures of hand-derived forces (UnifiedMpc.h): the octagon's is max + (sqrt2 - 1) min of
// |t1.f|, |t2.f| over n.f, mu on its vertices (0, 45 deg: on the cone) and on its faces' middles
// (22.5 deg, mu cos 22.5 out), sqrt2 mu on the square's corner.
TEST(FrictionPyramidTest, RatiosOfHandDerivedForces) {
  const auto square = FrictionPyramid::Square, inscribed = FrictionPyramid::Inscribed;
  const auto octagon = FrictionPyramid::Octagon;
  const Vec3 f(0.3, -0.4, 1.0);
  EXPECT_NEAR(pyramidRatio(square, f), 0.4, 1e-15);
  EXPECT_NEAR(pyramidRatio(inscribed, f), 0.7, 1e-15);
  EXPECT_NEAR(pyramidRatio(octagon, f), 0.4 + (std::sqrt(2.0) - 1.0) * 0.3, 1e-15);
  const double mu = 0.5, c = std::cos(M_PI / 8.0);
  for (int k = 0; k < 8; ++k) {
    const double a = k * M_PI / 4.0, b = a + M_PI / 8.0;
    EXPECT_NEAR(pyramidRatio(octagon, Vec3(mu * std::cos(a), mu * std::sin(a), 1.0)), mu, 1e-15) << "vertex " << k;
    EXPECT_NEAR(pyramidRatio(octagon, Vec3(mu * c * std::cos(b), mu * c * std::sin(b), 1.0)), mu, 1e-15)
        << "face " << k;
  }
  EXPECT_NEAR(pyramidRatio(octagon, Vec3(mu, -mu, 2.0)), mu / std::sqrt(2.0), 1e-15);  // the square's corner at fz 2
  EXPECT_NEAR(pyramidRatio(octagon, Vec3(-mu, mu, 1.0)), std::sqrt(2.0) * mu, 1e-15);
  EXPECT_EQ(pyramidRatio(octagon, Vec3(1.0, 1.0, 0.0)), 0.0);
  EXPECT_EQ(pyramidRatio(octagon, Vec3(1.0, 1.0, -1.0)), 0.0);
}

// What one stance force's variables can make in the production QP: the first force (FR at step 0) of a
// standing solve, its rays (through horizonForces) and its rows.
struct OneForceSet {
  Eigen::Matrix<double, 3, 4> T;
  MatX A;
  VecX lbA, ubA;
};

OneForceSet productionForceSet(const MpcSettings& s) {
  UnifiedMpc mpc = makeMpc(s);
  EXPECT_EQ(mpc.solve(constantVelocityInput(s, 0.0, kAllStance)).status, QpStatus::Success);
  const QpProblem& p = mpc.lastProblem();
  const int col = mpc.variableIndex(0, FR);
  EXPECT_EQ(col, 0);
  OneForceSet set;
  std::vector<PerLeg<Vec3>> forces(s.horizon);
  for (int i = 0; i < UnifiedMpc::kRays; ++i) {
    VecX u = VecX::Zero(p.g.size());
    u[col + i] = 1.0;
    mpc.horizonForces(u, &forces);
    set.T.col(i) = forces[0][FR];
  }
  const int rows = UnifiedMpc::rowsPerForce(s.pyramid);
  set.A = p.A.block(0, col, rows, UnifiedMpc::kRays);
  set.lbA = p.lbA.head(rows);
  set.ubA = p.ubA.head(rows);
  return set;
}

// The distance from f to what `set` can make: min |T u - f| over u >= 0, lbA <= A u <= ubA (Ipopt's defaults,
// tol 1e-10).
double distanceTo(const OneForceSet& set, const Vec3& f) {
  QpProblem q;
  q.H = 2.0 * set.T.transpose() * set.T;
  q.g = -2.0 * set.T.transpose() * f;
  q.lb = VecX::Zero(UnifiedMpc::kRays);
  q.ub = VecX::Constant(UnifiedMpc::kRays, 1e20);
  q.A = set.A;
  q.lbA = set.lbA;
  q.ubA = set.ubA;
  IpoptQpSettings tight = IpoptQpSettings::ipoptDefaults();
  tight.tol = 1e-10;
  IpoptQpSolver solver(tight);
  EXPECT_EQ(solver.init(q), QpStatus::Success);
  return (set.T * solver.solution() - f).norm();
}

// The octagon's production rows against hand-derived forces (mu 0.5, fz 100 N, flat ground): every vertex of
// the cone at 0, 45, ..., 315 deg is feasible, the one at 0 deg with the hand-derived ray weights
// fz (1/sqrt2, 0, 0, 1 - 1/sqrt2) and its cut row met with equality; a force 0.1 % outside a face's middle
// is infeasible by its distance to that face, 0.1 % inside feasible; the square's diagonal corner is
// infeasible (18.52 N from the vertex's edge ray, hand-derived) while the square pyramid holds it; and over
// random forces the rows hold exactly those whose octagon measure (pyramidRatio) is at most mu.
TEST(FrictionPyramidTest, OctagonRowsHoldTheConeVerticesAndNothingOutside) {
  MpcSettings s = mpcSettings();
  s.pyramid = FrictionPyramid::Octagon;
  const double mu = s.mu, fz = 100.0, c = std::cos(M_PI / 8.0);
  ASSERT_DOUBLE_EQ(mu, 0.5);
  const OneForceSet set = productionForceSet(s);
  ASSERT_EQ(set.A.rows(), 5);

  const double r2 = std::sqrt(2.0);
  const Eigen::Vector4d lambda = fz * Eigen::Vector4d(1.0 / r2, 0.0, 0.0, 1.0 - 1.0 / r2);
  EXPECT_LT((set.T * lambda - Vec3(mu * fz, 0.0, fz)).norm(), 1e-12 * fz);
  const VecX rows = set.A * lambda;
  EXPECT_NEAR(rows[0], fz, 1e-12 * fz);  // n.f
  EXPECT_NEAR(rows[1], 0.0, 1e-12 * fz);  // ray 0's cut: the face at 22.5 deg through the vertex
  // The other cuts, hand-derived: -(1/sqrt2) - (sqrt2 + 1)(1 - 1/sqrt2) = -sqrt2; -(1 - 1/sqrt2) - (sqrt2 + 1)/sqrt2
  // = -2; (sqrt2 - 1)(1 - 1/sqrt2) - 1/sqrt2 = sqrt2 - 2 (times fz).
  EXPECT_NEAR(rows[2], -r2 * fz, 1e-12 * fz);
  EXPECT_NEAR(rows[3], -2.0 * fz, 1e-12 * fz);
  EXPECT_NEAR(rows[4], (r2 - 2.0) * fz, 1e-12 * fz);

  const double feasible = 1e-4;  // N: Ipopt's tolerance on a feasible force, far below the distances below
  for (int k = 0; k < 8; ++k) {
    const double a = k * M_PI / 4.0, b = a + M_PI / 8.0;
    EXPECT_LT(distanceTo(set, fz * Vec3(mu * std::cos(a), mu * std::sin(a), 1.0)), feasible) << "vertex " << k;
    // Outside the face at b by 0.1 % of mu cos 22.5 fz (0.0462 N) in the ground plane: the face's plane
    // (n_b, -mu cos 22.5) is that over sqrt(1 + (mu cos 22.5)^2) away, 0.04194 N.
    const Vec3 face_mid(mu * c * std::cos(b), mu * c * std::sin(b), 0.0);
    const double off = 1e-3 * mu * c * fz / std::sqrt(1.0 + mu * c * mu * c);
    EXPECT_NEAR(distanceTo(set, fz * (1.001 * face_mid + Vec3::UnitZ())), off, 1e-3) << "face " << k;
    EXPECT_LT(distanceTo(set, fz * (0.999 * face_mid + Vec3::UnitZ())), feasible) << "face " << k;
    if (k % 2 == 1) {
      // The square's corner (mu, mu, 1) fz (rotated): nearest the octagon's edge ray v = (mu/sqrt2, mu/sqrt2, 1)
      // by symmetry, fz sqrt(|p|^2 - (p.v)^2 / |v|^2) = 18.524 N (p = (mu, mu, 1)).
      const Vec3 corner = fz * Vec3(r2 * mu * std::cos(a), r2 * mu * std::sin(a), 1.0);
      EXPECT_NEAR(distanceTo(set, corner), 18.524, 1e-3) << "corner " << k;
    }
  }
  MpcSettings sq = s;
  sq.pyramid = FrictionPyramid::Square;
  EXPECT_LT(distanceTo(productionForceSet(sq), fz * Vec3(mu, mu, 1.0)), feasible);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), scale(0.9, 1.1);
  int inside = 0, outside = 0;
  for (int i = 0; i < 200; ++i) {
    const double a = angle(rng);
    Vec3 f(std::cos(a), std::sin(a), 0.0);
    f.head<2>() *= scale(rng) * mu / pyramidRatio(FrictionPyramid::Octagon, Vec3(f.x(), f.y(), 1.0));
    f.z() = 1.0;
    const double ratio = pyramidRatio(FrictionPyramid::Octagon, f);
    if (std::abs(ratio - mu) < 0.01 * mu) continue;
    const double d = distanceTo(set, fz * f);
    if (ratio < mu) {
      ++inside;
      EXPECT_LT(d, feasible) << "ratio " << ratio;
    } else {
      ++outside;
      EXPECT_GT(d, 100.0 * feasible) << "ratio " << ratio;
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 50);
}

TEST(UnifiedMpcTest, StandingSupportsWeightEvenly) {
  const MpcSettings s = mpcSettings();
  UnifiedMpc mpc = makeMpc(s);
  const MpcInput in = constantVelocityInput(s, 0.0, kAllStance);
  const MpcOutput out = mpc.solve(in);
  ASSERT_EQ(out.status, QpStatus::Success) << qpStatusName(out.status);
  EXPECT_EQ(out.num_variables, UnifiedMpc::kRays * kNumLegs * s.horizon);
  const Vec3 total = sumForces(out);
  const double mg = a1Model().mass * kG;
  EXPECT_NEAR(total.z(), mg, 0.02 * mg);
  EXPECT_NEAR(total.x(), 0.0, 0.5);
  EXPECT_NEAR(total.y(), 0.0, 0.5);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_NEAR(out.force_world[leg].z(), mg / 4, 0.05 * mg / 4) << leg;
}

TEST(UnifiedMpcTest, TrotRespectsContactBoundsAndFriction) {
  for (const auto pyramid : {FrictionPyramid::Square, FrictionPyramid::Octagon}) {
  MpcSettings s = mpcSettings();
  s.pyramid = pyramid;
  IpoptQpSolver* solver = nullptr;
  UnifiedMpc mpc = makeMpc(s, &solver);
  MpcInput in = constantVelocityInput(s, 0.4, kAllStance);
  in.contact = trotTable(s.horizon);
  in.x0[6] = 0.2;  // behind the desired velocity: the MPC must push forward
  in.x0[3] = 0.05;
  const MpcOutput out = mpc.solve(in);
  ASSERT_EQ(out.status, QpStatus::Success) << qpStatusName(out.status);
  EXPECT_EQ(out.num_variables, UnifiedMpc::kRays * 2 * s.horizon);
  EXPECT_TRUE(out.force_world[FL].isZero(0.0));
  EXPECT_TRUE(out.force_world[RR].isZero(0.0));
  EXPECT_GT(sumForces(out).x(), 0.0);
  const double tol = 1e-6;
  const VecX& u = solver->solution();
  ASSERT_EQ(u.size(), out.num_variables);
  std::vector<PerLeg<Vec3>> forces(s.horizon);
  mpc.horizonForces(u, &forces);
  for (int k = 0; k < s.horizon; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int col = mpc.variableIndex(k, leg);
      ASSERT_EQ(col >= 0, in.contact[k][leg]);
      if (col < 0) {
        EXPECT_TRUE(forces[k][leg].isZero(0.0));
        continue;
      }
      for (int r = 0; r < UnifiedMpc::kRays; ++r) EXPECT_GE(u[col + r], -tol);
      // The rays' weights stand for f = sum_r u_r ray_r.
      const Vec3 f = edgeRays(s) * u.segment<UnifiedMpc::kRays>(col);
      EXPECT_LT((f - forces[k][leg]).norm(), 1e-12 * (1.0 + f.norm()));
      EXPECT_GE(f.z(), s.fz_min - tol);
      EXPECT_LE(f.z(), s.fz_max + tol);
      EXPECT_LE(std::abs(f.x()), s.mu * f.z() + tol);
      EXPECT_LE(std::abs(f.y()), s.mu * f.z() + tol);
      EXPECT_LE(pyramidRatio(s.pyramid, f), s.mu + tol);
      if (pyramid == FrictionPyramid::Octagon) {
        EXPECT_LE(f.head<2>().norm(), s.mu * f.z() + tol);  // the cone
      }
    }
  }
  for (int leg : {FR, RL}) EXPECT_EQ(out.force_world[leg], forces[0][leg]);
  }
}

TEST(UnifiedMpcTest, UnifiedWithZeroForceEqualsBaseline) {
  const MpcSettings s16 = mpcSettings(true);
  const MpcSettings s13 = mpcSettings(false);
  UnifiedMpc mpc16 = makeMpc(s16);
  UnifiedMpc mpc13 = makeMpc(s13);
  EXPECT_EQ(mpc16.numStates(), 16);
  EXPECT_EQ(mpc13.numStates(), 13);
  MpcInput in = constantVelocityInput(s16, 0.3, kAllStance);
  in.contact = trotTable(s16.horizon);
  in.x0[0] = -0.02;
  in.x0[4] = 0.03;
  in.x0[11] = 0.1;
  const MpcOutput a = mpc16.solve(in);
  const MpcOutput b = mpc13.solve(in);
  ASSERT_EQ(a.status, QpStatus::Success);
  ASSERT_EQ(b.status, QpStatus::Success);
  double scale = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) scale = std::max(scale, b.force_world[leg].norm());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_LE((a.force_world[leg] - b.force_world[leg]).norm(), 1e-6 * scale) << leg;
  }
}

TEST(UnifiedMpcTest, SteadyPushingCompensatesManipulationForce) {
  // Four-leg stance: the pitch moment of the feet's fx is balanced by shifting fz to the rear legs,
  // so holding the trajectory needs exactly sum(fx) = F_b.
  const MpcSettings s = mpcSettings();
  const double mg = a1Model().mass * kG;
  UnifiedMpc mpc = makeMpc(s);
  MpcInput in = constantVelocityInput(s, 0.3, kAllStance);
  in.F_b = Vec3(30, 0, 0);
  const MpcOutput push = mpc.solve(in);
  ASSERT_EQ(push.status, QpStatus::Success);
  EXPECT_NEAR(sumForces(push).x(), 30.0, 3.0);
  EXPECT_NEAR(sumForces(push).z(), mg, 0.02 * mg);
  EXPECT_GT(push.force_world[RR].z() + push.force_world[RL].z(), push.force_world[FR].z() + push.force_world[FL].z());
  in.F_b.setZero();
  const MpcOutput free = mpc.solve(in);
  ASSERT_EQ(free.status, QpStatus::Success);
  EXPECT_NEAR(sumForces(free).x(), 0.0, 0.5);

  // Trot: one diagonal pair cannot balance that pitch moment without a roll moment, so the
  // compensation is partial, but the MPC still pushes clearly harder than without F_b.
  UnifiedMpc trot = makeMpc(s);
  in.contact = trotTable(s.horizon);
  in.F_b = Vec3(30, 0, 0);
  const MpcOutput trot_push = trot.solve(in);
  in.F_b.setZero();
  const MpcOutput trot_free = trot.solve(in);
  ASSERT_EQ(trot_push.status, QpStatus::Success);
  ASSERT_EQ(trot_free.status, QpStatus::Success);
  EXPECT_NEAR(sumForces(trot_free).x(), 0.0, 1.0);
  EXPECT_GT(sumForces(trot_push).x() - sumForces(trot_free).x(), 0.5 * 30.0);
}

// The terrain frame of a slope rising along x by alpha: n = (-sin a, 0, cos a), t1 = (cos a, 0, sin a)
// (up the slope), t2 = y; on flat ground the identity, exactly.
TEST(UnifiedMpcTest, GroundFrameOfAHandDerivedSlope) {
  const double a = 20.0 * M_PI / 180.0;
  Mat3 G;
  ASSERT_TRUE(groundFrame(Vec3(-std::sin(a), 0.0, std::cos(a)), &G));
  EXPECT_LT((G.col(0) - Vec3(std::cos(a), 0.0, std::sin(a))).norm(), 1e-15);
  EXPECT_LT((G.col(1) - Vec3::UnitY()).norm(), 1e-15);
  EXPECT_LT((G.col(2) - Vec3(-std::sin(a), 0.0, std::cos(a))).norm(), 1e-15);
  ASSERT_TRUE(groundFrame(Vec3(0.0, 0.0, 2.0), &G));  // any length
  EXPECT_EQ(G, Mat3::Identity());
  EXPECT_FALSE(groundFrame(Vec3(1.0, 0.0, 0.0), &G));  // a wall
  EXPECT_FALSE(groundFrame(Vec3(0.0, 0.0, -1.0), &G));
  EXPECT_FALSE(groundFrame(Vec3::Zero(), &G));
  EXPECT_FALSE(groundFrame(Vec3(0.0, std::nan(""), 1.0), &G));
}

namespace {
// Standing still on a slope rising along x by `a`: feet on the slope, trunk pitched with it.
MpcInput standingOnSlope(const MpcSettings& s, double a) {
  MpcInput in = constantVelocityInput(s, 0.0, kAllStance);
  in.x0[4] = -a;
  for (SrbState& x : in.x_des) x[4] = -a;
  for (Vec3& f : in.foot_rel_world) f.z() += std::tan(a) * f.x();
  in.ground_normal = Vec3(-std::sin(a), 0.0, std::cos(a));
  return in;
}
}  // namespace

// On a 20 deg slope (tan 20 = 0.36 < mu = 0.5) standing still is feasible: the forces carry the weight
// straight up, i.e. m g cos a along the normal and m g sin a up the slope (hand-derived), and every force
// is inside the pyramid and the normal bounds of the terrain frame.
TEST(UnifiedMpcTest, StandingOnASlopeUsesTheTerrainPyramid) {
  const MpcSettings s = mpcSettings();
  const double a = 20.0 * M_PI / 180.0;
  const double mg = a1Model().mass * kG;
  const Vec3 n(-std::sin(a), 0.0, std::cos(a)), t1(std::cos(a), 0.0, std::sin(a));
  UnifiedMpc mpc = makeMpc(s);
  const MpcOutput out = mpc.solve(standingOnSlope(s, a));
  ASSERT_EQ(out.status, QpStatus::Success) << qpStatusName(out.status);
  const Vec3 total = sumForces(out);
  EXPECT_NEAR(total.dot(n), mg * std::cos(a), 0.02 * mg);
  EXPECT_NEAR(total.dot(t1), mg * std::sin(a), 0.02 * mg);
  EXPECT_NEAR(total.y(), 0.0, 0.5);
  const double tol = 1e-6;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3& f = out.force_world[leg];
    EXPECT_GE(f.dot(n), s.fz_min - tol) << leg;
    EXPECT_LE(f.dot(n), s.fz_max + tol) << leg;
    EXPECT_LE(std::abs(f.dot(t1)), s.mu * f.dot(n) + tol) << leg;
    EXPECT_LE(std::abs(f.y()), s.mu * f.dot(n) + tol) << leg;
  }
}

// On a 30 deg slope (tan 30 = 0.58 > mu = 0.5) holding still needs more friction than the pyramid
// allows: the MPC pushes every foot up the slope at the pyramid's edge, t1.f = mu n.f. A pyramid in
// world z (|fx| <= mu fz) would instead have allowed vertical forces that hold the robot, which on
// ground of friction 0.5 slip.
TEST(UnifiedMpcTest, SlopeSteeperThanThePyramidSaturatesInTheTerrainFrame) {
  const MpcSettings s = mpcSettings();
  const double a = 30.0 * M_PI / 180.0;
  const Vec3 n(-std::sin(a), 0.0, std::cos(a)), t1(std::cos(a), 0.0, std::sin(a));
  UnifiedMpc mpc = makeMpc(s);
  const MpcOutput out = mpc.solve(standingOnSlope(s, a));
  ASSERT_EQ(out.status, QpStatus::Success) << qpStatusName(out.status);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3& f = out.force_world[leg];
    EXPECT_GT(f.dot(n), s.fz_min) << leg;
    EXPECT_NEAR(f.dot(t1) / f.dot(n), s.mu, 1e-3) << leg;
  }
  const Vec3 total = sumForces(out);
  EXPECT_LT(total.x(), -1.0);  // n.f (mu cos a - sin a) < 0: not the vertical force a world pyramid gives
}

// The pyramid's mu per solve (the traction estimate): on the 20 deg slope, holding still needs
// t1.f / n.f = tan 20 = 0.364 (hand-derived). With MpcInput::mu = 0.3 that is beyond the pyramid, so every
// foot pushes up the slope at its edge, t1.f = 0.3 n.f; the next solve with mu = 0 is back on mpc.mu = 0.5
// and holds the robot (m g sin a up the slope). A mu beyond the MPC's range is refused.
TEST(UnifiedMpcTest, FrictionCoefficientPerSolve) {
  const MpcSettings s = mpcSettings();
  const double a = 20.0 * M_PI / 180.0;
  const double mg = a1Model().mass * kG;
  const Vec3 n(-std::sin(a), 0.0, std::cos(a)), t1(std::cos(a), 0.0, std::sin(a));
  UnifiedMpc mpc = makeMpc(s);
  MpcInput in = standingOnSlope(s, a);
  in.mu = 0.3;
  const MpcOutput low = mpc.solve(in);
  ASSERT_EQ(low.status, QpStatus::Success) << qpStatusName(low.status);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3& f = low.force_world[leg];
    EXPECT_GT(f.dot(n), s.fz_min) << leg;
    EXPECT_NEAR(f.dot(t1) / f.dot(n), 0.3, 1e-3) << leg;
  }
  in.mu = 0.0;
  const MpcOutput nominal = mpc.solve(in);
  ASSERT_EQ(nominal.status, QpStatus::Success) << qpStatusName(nominal.status);
  EXPECT_NEAR(sumForces(nominal).dot(t1), mg * std::sin(a), 0.02 * mg);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3& f = nominal.force_world[leg];
    EXPECT_LE(std::abs(f.dot(t1)), s.mu * f.dot(n) + 1e-6) << leg;
  }
  in.mu = 5.0;
  EXPECT_EQ(mpc.solve(in).status, QpStatus::InvalidInput);
  in.mu = -0.1;
  EXPECT_EQ(mpc.solve(in).status, QpStatus::InvalidInput);
}

TEST(UnifiedMpcTest, FailuresReturnZeroForces) {
  const MpcSettings s = mpcSettings();
  {
    UnifiedMpc mpc = makeMpc(s);
    MpcInput in = constantVelocityInput(s, 0.0, kAllStance);
    in.x0[7] = std::numeric_limits<double>::quiet_NaN();
    const MpcOutput out = mpc.solve(in);
    EXPECT_NE(out.status, QpStatus::Success);
    for (const Vec3& f : out.force_world) EXPECT_TRUE(f.isZero(0.0));
  }
  {
    // Bounds that cannot be met (fz_min above fz_max; load() would refuse these settings).
    MpcSettings bad = s;
    bad.fz_min = 300.0;
    UnifiedMpc mpc = makeMpc(bad);
    const MpcOutput out = mpc.solve(constantVelocityInput(s, 0.0, kAllStance));
    EXPECT_NE(out.status, QpStatus::Success);
    for (const Vec3& f : out.force_world) EXPECT_TRUE(f.isZero(0.0));
  }
  {
    // The solver gives up: the failing status is passed on, forces are zero.
    IpoptQpSettings qp = qpSettings();
    qp.max_iter = 1;
    UnifiedMpc mpc = makeMpc(s, nullptr, qp);
    const MpcOutput out = mpc.solve(constantVelocityInput(s, 0.3, kAllStance));
    EXPECT_EQ(out.status, QpStatus::MaxIterations);
    for (const Vec3& f : out.force_world) EXPECT_TRUE(f.isZero(0.0));
  }
  {
    // A contact table of the wrong length.
    UnifiedMpc mpc = makeMpc(s);
    MpcInput in = constantVelocityInput(s, 0.0, kAllStance);
    in.contact.pop_back();
    EXPECT_EQ(mpc.solve(in).status, QpStatus::InvalidInput);
  }
}

TEST(UnifiedMpcTest, NoStanceLegs) {
  const MpcSettings s = mpcSettings();
  UnifiedMpc mpc = makeMpc(s);
  const PerLeg<bool> none = {false, false, false, false};
  MpcInput in = constantVelocityInput(s, 0.0, none);
  MpcOutput out = mpc.solve(in);
  EXPECT_EQ(out.status, QpStatus::Success);
  EXPECT_EQ(out.num_variables, 0);
  for (const Vec3& f : out.force_world) EXPECT_TRUE(f.isZero(0.0));
  // Flight at step 0 only: the later stance steps are still optimised, step 0 forces stay zero.
  in.contact.assign(s.horizon, kAllStance);
  in.contact[0] = none;
  out = mpc.solve(in);
  EXPECT_EQ(out.status, QpStatus::Success);
  EXPECT_EQ(out.num_variables, UnifiedMpc::kRays * kNumLegs * (s.horizon - 1));
  for (const Vec3& f : out.force_world) EXPECT_TRUE(f.isZero(0.0));
}

TEST(UnifiedMpcTest, CondensedPredictionMatchesStepwiseRollout) {
  for (const auto pyramid : {FrictionPyramid::Square, FrictionPyramid::Octagon})
  for (bool manipulation : {true, false}) {
    MpcSettings s = mpcSettings(manipulation);
    s.pyramid = pyramid;
    UnifiedMpc mpc = makeMpc(s);
    MpcInput in = constantVelocityInput(s, 0.3, kAllStance);
    in.contact = trotTable(s.horizon);
    in.contact[3] = kAllStance;
    in.x0[5] = 0.6;  // yaw
    in.x0[9] = 0.2;
    in.F_b = Vec3(20, -5, 3);
    ASSERT_EQ(mpc.solve(in).status, QpStatus::Success);
    const int nx = mpc.numStates();
    const int nvar = static_cast<int>(mpc.lastProblem().g.size());
    ASSERT_EQ(nvar % UnifiedMpc::kRays, 0);
    const int nforce_vars = 3 * nvar / UnifiedMpc::kRays;  // (fx, fy, fz) per stance force
    ASSERT_EQ(mpc.condensedA().rows(), nx * s.horizon);
    ASSERT_EQ(mpc.condensedB().cols(), nforce_vars);

    // Independent (Ad, Bd) and a step-by-step rollout with arbitrary stance forces.
    MatX A, B, Ad, Bd;
    srbContinuousDynamics(a1Model(), in.x0[5], in.foot_rel_world, nx, &A, &B);
    zohDiscretize(A, B, s.dt, &Ad, &Bd);
    VecX x = VecX::Zero(nx);
    x.head(kSrbStates) = in.x0;
    if (manipulation) x.tail(3) = in.F_b / a1Model().mass;
    const VecX x0 = x;
    VecX U(nforce_vars);
    for (int i = 0; i < nforce_vars; ++i) U[i] = std::sin(1.0 + 0.7 * i) * 20.0;
    VecX rollout(nx * s.horizon);
    for (int k = 0; k < s.horizon; ++k) {
      VecX u = VecX::Zero(12);
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const int col = mpc.variableIndex(k, leg);
        if (col >= 0) u.segment<3>(3 * leg) = U.segment<3>(3 * (col / UnifiedMpc::kRays));
      }
      x = Ad * x + Bd * u;
      rollout.segment(k * nx, nx) = x;
    }
    const VecX condensed = mpc.condensedA() * x0 + mpc.condensedB() * U;
    EXPECT_LT((condensed - rollout).norm(), 1e-9 * (1.0 + rollout.norm())) << "nx " << nx;

    // H and g of the QP from their definitions: in forces F, then in ray weights u with F = T u.
    VecX L = VecX::Zero(nx * s.horizon);
    VecX x_des = VecX::Zero(nx * s.horizon);
    for (int k = 0; k < s.horizon; ++k) {
      L.segment(k * nx, kSrbStates) = s.Q;
      x_des.segment(k * nx, kSrbStates) = in.x_des[k];
    }
    const MatX Bqp = mpc.condensedB();
    const MatX Hf = 2.0 * (Bqp.transpose() * L.asDiagonal() * Bqp + s.R * MatX::Identity(nforce_vars, nforce_vars));
    const VecX gf = 2.0 * Bqp.transpose() * L.asDiagonal() * (mpc.condensedA() * x0 - x_des);
    MatX T = MatX::Zero(nforce_vars, nvar);
    for (int f = 0; f < nvar / UnifiedMpc::kRays; ++f) {
      T.block<3, 4>(3 * f, 4 * f) = edgeRays(s);
    }
    const MatX H = T.transpose() * Hf * T;
    const VecX g = T.transpose() * gf;
    EXPECT_LT((mpc.lastProblem().H - H).norm(), 1e-9 * H.norm());
    EXPECT_LT((mpc.lastProblem().g - g).norm(), 1e-9 * g.norm());
    // Constraints: u >= 0 and fz_min <= sum(u of a force) <= fz_max, and for the octagon four rows per force
    // after its fz row (their coefficients: QpMatchesDenseReference), nothing else.
    const QpProblem& p = mpc.lastProblem();
    EXPECT_TRUE(p.lb.isZero(0.0));
    EXPECT_GE(p.ub.minCoeff(), 1e19);
    const int rows = pyramid == FrictionPyramid::Octagon ? 5 : 1;
    ASSERT_EQ(p.A.rows(), rows * nvar / UnifiedMpc::kRays);
    for (int f = 0; f < nvar / UnifiedMpc::kRays; ++f) {
      EXPECT_EQ(p.A.row(rows * f), T.row(3 * f + 2)) << f;
      EXPECT_DOUBLE_EQ(p.lbA[rows * f], s.fz_min);
      EXPECT_DOUBLE_EQ(p.ubA[rows * f], s.fz_max);
      for (int r = rows * f + 1; r < rows * (f + 1); ++r) {
        EXPECT_EQ((p.A.row(r).array() != 0.0).count(), 4) << "a cut row covers its own force's rays only";
        EXPECT_TRUE((p.A.row(r).segment<4>(4 * f).array() != 0.0).all()) << r;
        EXPECT_LE(p.lbA[r], -1e19);
        EXPECT_EQ(p.ubA[r], 0.0);
      }
    }
  }
}

TEST(UnifiedMpcTest, RepeatedSolveWithWarmStartIsConsistent) {
  const MpcSettings s = mpcSettings();
  UnifiedMpc mpc = makeMpc(s);
  MpcInput in = constantVelocityInput(s, 0.3, kAllStance);
  in.contact = trotTable(s.horizon);
  in.x0[6] = 0.25;
  const MpcOutput first = mpc.solve(in);
  const MpcOutput second = mpc.solve(in);  // warm-started from the (shifted) first solution
  ASSERT_EQ(first.status, QpStatus::Success);
  ASSERT_EQ(second.status, QpStatus::Success);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_LT((first.force_world[leg] - second.force_world[leg]).norm(), 1e-3 * (1 + first.force_world[leg].norm()));
  }
}

TEST(UnifiedMpcTest, RaysGiveTheForcesOfTheTextbookFormulation) {
  // The production QP (ray weights) and the textbook QP (forces, pyramid rows, fz bounds) of the same
  // MPC problem, the latter solved by Ipopt's defaults, must give the same forces over the horizon.
  // Flat, and on ground tilted 15 deg about y and 5 deg about x (the pyramid in the terrain frame); both
  // pyramids.
  const Vec3 tilted = (Eigen::AngleAxisd(5.0 * M_PI / 180.0, Vec3::UnitX()) *
                       Eigen::AngleAxisd(-15.0 * M_PI / 180.0, Vec3::UnitY()) * Vec3::UnitZ());
  for (const auto pyramid : {FrictionPyramid::Inscribed, FrictionPyramid::Square, FrictionPyramid::Octagon})
  for (const auto& [pushing, normal] : {std::pair<bool, Vec3>{false, Vec3::UnitZ()}, {true, Vec3::UnitZ()},
                                        {true, tilted}}) {
    MpcSettings s = mpcSettings();
    s.pyramid = pyramid;
    IpoptQpSolver* solver = nullptr;
    UnifiedMpc mpc = makeMpc(s, &solver);
    MpcInput in = constantVelocityInput(s, 0.3, kAllStance);
    in.contact = trotTable(s.horizon);
    in.contact[2] = kAllStance;
    in.x0[6] = 0.1;
    in.x0[4] = 0.04;
    in.ground_normal = normal;
    if (pushing) in.F_b = Vec3(40, 5, 0);
    const MpcOutput out = mpc.solve(in);
    ASSERT_EQ(out.status, QpStatus::Success);
    std::vector<PerLeg<Vec3>> f_prod(s.horizon), f_ref(s.horizon);
    mpc.horizonForces(solver->solution(), &f_prod);

    const QpProblem ref = mpc.referenceProblem();
    ASSERT_EQ(ref.g.size(), 3 * out.num_variables / UnifiedMpc::kRays);
    ASSERT_EQ(ref.A.rows(), (pyramid == FrictionPyramid::Octagon ? 8 : 4) * out.num_variables / UnifiedMpc::kRays);
    IpoptQpSolver reference(IpoptQpSettings::ipoptDefaults());
    ASSERT_EQ(reference.init(ref), QpStatus::Success);
    mpc.referenceForces(reference.solution(), &f_ref);
    double scale = 0.0, diff = 0.0;
    for (int k = 0; k < s.horizon; ++k) {
      for (int leg = 0; leg < kNumLegs; ++leg) {
        scale = std::max(scale, f_ref[k][leg].norm());
        diff = std::max(diff, (f_prod[k][leg] - f_ref[k][leg]).norm());
        EXPECT_EQ(f_ref[k][leg].isZero(0.0), !in.contact[k][leg]);
      }
    }
    EXPECT_GT(scale, 50.0);
    EXPECT_LT(diff, 2e-3 * scale) << "pushing " << pushing;
    // And the objective: the production optimum costs what the reference optimum costs.
    EXPECT_NEAR(solver->objective(), reference.objective(), 1e-6 * std::abs(reference.objective()) + 1e-6);
  }
}

TEST(UnifiedMpcTest, PrimalDualWarmStartReachesTheColdOptimum) {
  // A sequence of solves along a trajectory (warm-started from the shifted previous primal-dual
  // solution) gives, at each step, the forces of a cold solve of the same problem; the octagon's multipliers
  // of its rows are shifted with the fz row's.
  for (const auto pyramid : {FrictionPyramid::Square, FrictionPyramid::Octagon}) {
  MpcSettings s = mpcSettings();
  s.pyramid = pyramid;
  UnifiedMpc warm = makeMpc(s);
  MpcInput in = constantVelocityInput(s, 0.3, kAllStance);
  for (int step = 0; step < 6; ++step) {
    in.contact = trotTable(s.horizon);
    if (step % 2 == 1) std::rotate(in.contact.begin(), in.contact.begin() + 1, in.contact.end());
    in.x0[0] = 0.012 * step;
    in.x0[6] = 0.25 + 0.01 * step;
    in.x0[3] = 0.02 * std::sin(step);
    // The octagon's case pushes along the diagonal, up to 99 N at step 5 against mu m g = 61 N: its cut rows
    // hold the forces there.
    in.F_b = pyramid == FrictionPyramid::Octagon ? Vec3(14.0 * step, 14.0 * step, 0) : Vec3(5.0 * step, 0, 0);
    const MpcOutput a = warm.solve(in);
    UnifiedMpc cold_mpc = makeMpc(s);
    const MpcOutput b = cold_mpc.solve(in);
    ASSERT_EQ(a.status, QpStatus::Success) << step;
    ASSERT_EQ(b.status, QpStatus::Success) << step;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_LT((a.force_world[leg] - b.force_world[leg]).norm(), 1e-3 * (1.0 + b.force_world[leg].norm()))
          << "step " << step << " leg " << leg;
    }
    if (pyramid == FrictionPyramid::Octagon && step == 5) {
      std::vector<PerLeg<Vec3>> horizon(s.horizon);
      warm.lastSolutionForces(&horizon);
      double ratio = 0.0;
      for (const PerLeg<Vec3>& row : horizon) {
        for (const Vec3& f : row) ratio = std::max(ratio, pyramidRatio(pyramid, f));
      }
      EXPECT_GT(ratio, 0.99 * s.mu) << "no force of the horizon on the octagon";
    }
  }
  }
}

TEST(UnifiedMpcTest, QpMatchesDenseReference) {
  // The condensed QP (block recursions over the horizon) is the QP of the textbook dense construction, for
  // contact tables of every kind, solve after solve (slots and warm starts change), and for other settings.
  std::vector<MpcSettings> variants;
  for (bool manipulation : {true, false}) variants.push_back(mpcSettings(manipulation));
  MpcSettings other = mpcSettings();
  other.horizon = 7;
  other.dt = 0.03;
  other.R = 1e-3;
  other.mu = 0.3;
  other.Q[0] = other.Q[4] = other.Q[10] = 0.0;
  other.Q[12] = 0.5;
  variants.push_back(other);
  MpcSettings no_weight = mpcSettings();
  no_weight.Q.setZero();
  variants.push_back(no_weight);
  MpcSettings inscribed = mpcSettings();
  inscribed.pyramid = FrictionPyramid::Inscribed;
  variants.push_back(inscribed);
  for (const auto pyramid : {FrictionPyramid::Square, FrictionPyramid::Octagon}) {
    MpcSettings v = mpcSettings();
    v.pyramid = pyramid;
    variants.push_back(v);
    v = other;
    v.pyramid = pyramid;
    variants.push_back(v);
  }
  std::mt19937 rng(7);
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const MpcSettings& s = variants[v];
    const int h = s.horizon;
    UnifiedMpc mpc = makeMpc(s);
    std::vector<std::vector<PerLeg<bool>>> tables;
    tables.push_back(trotTable(h));
    tables.push_back(std::vector<PerLeg<bool>>(h, kAllStance));
    tables.push_back(trotTable(h));
    tables.back()[2] = kAllStance;
    tables.push_back(trotTable(h));
    tables.back()[0] = tables.back()[h - 2] = {false, false, false, false};  // flight
    tables.push_back(std::vector<PerLeg<bool>>(h, {false, false, false, false}));
    tables.back()[h - 1][RL] = true;  // one force, at the last step
    for (int r = 0; r < 4; ++r) {
      tables.emplace_back(h);
      for (PerLeg<bool>& c : tables.back()) {
        for (bool& leg : c) leg = rng() % 3 != 0;
      }
    }
    for (std::size_t t = 0; t < tables.size(); ++t) {
      MpcInput in = constantVelocityInput(s, 0.3, kAllStance);
      in.contact = tables[t];
      in.x0[3] = 0.03 * std::sin(1.0 + t);
      in.x0[4] = -0.02;
      in.x0[5] = 0.4 + 0.3 * t;  // yaw
      in.x0[6] = 0.25;
      in.x0[9] = 0.1;
      in.x0[11] = -0.2;
      in.F_b = Vec3(25.0, -4.0, 2.0 * t);
      in.foot_rel_world[FL] += Vec3(0.02, -0.01, 0.01 * t);
      if (t % 2 == 1) in.ground_normal = Vec3(0.2, -0.1 * t, 1.0).normalized();  // a tilted ground
      mpc.solve(in);
      const QpProblem& p = mpc.lastProblem();
      const QpProblem ref = denseReferenceQp(s, in);
      const std::string what = "variant " + std::to_string(v) + " table " + std::to_string(t);
      ASSERT_EQ(p.H.rows(), ref.H.rows()) << what;
      ASSERT_EQ(p.H.cols(), ref.H.cols()) << what;
      ASSERT_EQ(p.g.size(), ref.g.size()) << what;
      EXPECT_LE((p.H - ref.H).norm(), 1e-9 * ref.H.norm()) << what;
      EXPECT_TRUE(p.H == p.H.transpose()) << what;
      EXPECT_LE((p.g - ref.g).norm(), 1e-9 * ref.g.norm()) << what;
      ASSERT_EQ(p.A.rows(), ref.A.rows()) << what;
      ASSERT_EQ(p.A.cols(), ref.A.cols()) << what;
      EXPECT_TRUE((p.A.array() == 0.0).matrix() == (ref.A.array() == 0.0).matrix()) << what;  // Ipopt's structure
      EXPECT_LE((p.A - ref.A).cwiseAbs().maxCoeff(), 1e-12) << what;
      EXPECT_TRUE(p.lb == ref.lb) << what;
      EXPECT_TRUE(p.ub == ref.ub) << what;
      EXPECT_TRUE(p.lbA == ref.lbA) << what;
      EXPECT_TRUE(p.ubA == ref.ubA) << what;
    }
  }
}

// setWeights: the MPC re-weighted at run time solves the QP of an MPC built with those weights (same
// input, same warm-start history: one solve each before), and a bad weight is refused by name with the
// previous weights kept.
TEST(UnifiedMpcTest, SetWeightsGivesTheMpcBuiltWithThem) {
  const MpcSettings s1 = mpcSettings();
  MpcSettings s2 = s1;
  s2.Q[0] = s2.Q[1] = 200.0;  // 10x the position weights, x and y
  s2.Q[6] = 0.0;              // no weight on vx: a state leaves the weighted set
  s2.R = 1e-4;
  MpcInput in = constantVelocityInput(s1, 0.3, kAllStance);
  in.contact = trotTable(s1.horizon);
  in.x0[6] = 0.25;
  in.x0[0] = -0.05;  // behind the reference: the position weight matters

  UnifiedMpc reweighted = makeMpc(s1);
  ASSERT_EQ(reweighted.solve(in).status, QpStatus::Success);
  reweighted.setWeights(s2.weights());
  const MpcOutput a = reweighted.solve(in);

  UnifiedMpc built = makeMpc(s2);
  ASSERT_EQ(built.solve(in).status, QpStatus::Success);
  const MpcOutput b = built.solve(in);

  UnifiedMpc original = makeMpc(s1);
  original.solve(in);
  const MpcOutput o = original.solve(in);
  ASSERT_EQ(a.status, QpStatus::Success);
  ASSERT_EQ(b.status, QpStatus::Success);
  double differs_from_original = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_LT((a.force_world[leg] - b.force_world[leg]).norm(), 1e-3 * (1 + b.force_world[leg].norm())) << leg;
    differs_from_original = std::max(differs_from_original, (a.force_world[leg] - o.force_world[leg]).norm());
  }
  // The new weights change the forces (else the comparison above proves nothing).
  EXPECT_GT(differs_from_original, 1.0);
  EXPECT_EQ(reweighted.settings().R, 1e-4);
  EXPECT_EQ(reweighted.settings().Q[0], 200.0);
}

TEST(UnifiedMpcTest, SetWeightsRefusesABadWeightAndKeepsThePrevious) {
  const MpcSettings s = mpcSettings();
  UnifiedMpc mpc = makeMpc(s);
  const auto refused = [&](MpcWeights w, const std::string& field) {
    try {
      mpc.setWeights(w);
      ADD_FAILURE() << "accepted " << field;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), field);
    }
    EXPECT_EQ(mpc.settings().R, s.R);
    EXPECT_EQ(mpc.settings().Q, s.Q);
  };
  MpcWeights w = s.weights();
  w.R = 0.0;
  refused(w, "mpc.R");
  w = s.weights();
  w.Q[2] = -1.0;
  refused(w, "mpc.Q[2]");
  w = s.weights();
  w.Q[5] = std::numeric_limits<double>::quiet_NaN();
  refused(w, "mpc.Q[5]");
  // The loader's rule is the same one: R = 0 in a file is refused with the same field.
  YAML::Node node = yaml::child(controllerYaml(), "", "mpc");
  node["R"] = 0.0;
  EXPECT_THROW(
      {
        try {
          MpcSettings::load(node, "mpc");
        } catch (const ConfigError& e) {
          EXPECT_EQ(e.field(), "mpc.R");
          throw;
        }
      },
      ConfigError);
}
