#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/qp/KktLdlt.h"
#include "adaptive_locomanip/qp/Ma27Interface.h"

using namespace adaptive_locomanip;
using namespace adaptive_locomanip::kkt_ldlt;

namespace {

struct Triplets {
  std::vector<int> rows, cols;
  std::vector<double> values;
  void add(int r, int c, double v) {
    rows.push_back(r);
    cols.push_back(c);
    values.push_back(v);
  }
};

// Lower triangle of a dense symmetric matrix as triplets (exact zeros off the diagonal skipped, the
// diagonal always present: Ipopt's KKT structure does the same).
Triplets lowerTriplets(const MatX& K) {
  Triplets t;
  for (int j = 0; j < K.cols(); ++j) {
    for (int i = j; i < K.rows(); ++i) {
      if (i == j || K(i, j) != 0.0) t.add(i, j, K(i, j));
    }
  }
  return t;
}

int negativeEigenvalues(const MatX& K) {
  Eigen::SelfAdjointEigenSolver<MatX> es(K);
  int neg = 0;
  for (int i = 0; i < K.rows(); ++i) neg += es.eigenvalues()[i] < 0.0;
  return neg;
}

MatX randomSpd(int n, std::mt19937& rng, double shift) {
  std::normal_distribution<double> nd;
  MatX M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = nd(rng);
  return M * M.transpose() + shift * MatX::Identity(n, n);
}

// Ipopt's augmented system of a QP with nx variables and nd two-sided inequality rows:
//   [W + Sx      0     J' ]  x
//   [  0        Ss    -I  ]  s
//   [  J        -I   -dd I]  y_d
// W dense (a condensed MPC Hessian), each row of J touching `per_row` variables of its own.
MatX ipoptKkt(int nx, int nd, int per_row, double delta_d, std::mt19937& rng) {
  std::uniform_real_distribution<double> ud(0.1, 10.0);
  const int n = nx + 2 * nd;
  MatX K = MatX::Zero(n, n);
  K.topLeftCorner(nx, nx) = randomSpd(nx, rng, 1e-3);
  for (int i = 0; i < nx; ++i) K(i, i) += ud(rng);
  for (int r = 0; r < nd; ++r) {
    const int s = nx + r, y = nx + nd + r;
    K(s, s) = ud(rng);
    K(s, y) = K(y, s) = -1.0;
    K(y, y) = -delta_d;
    for (int k = 0; k < per_row; ++k) {
      const int col = (r * per_row + k) % nx;
      K(y, col) = K(col, y) = 1.0;
    }
  }
  return K;
}

}  // namespace

TEST(KktLdltOrder, ArrowMatrixEliminatesTheHubLast) {
  // Node 0 is coupled to every other node; the others only to node 0.
  const int n = 6;
  Triplets t;
  for (int i = 0; i < n; ++i) t.add(i, i, 1.0);
  for (int i = 1; i < n; ++i) t.add(i, 0, 1.0);
  std::vector<int> perm(n);
  int dense_from = -1;
  ASSERT_EQ(minimumDegreeOrder(n, static_cast<int>(t.rows.size()), t.rows.data(), t.cols.data(), 0, perm.data(),
                               &dense_from),
            Result::Ok);
  EXPECT_EQ(dense_from, n - 2);  // the last two (hub and one leaf) are a clique
  // The leaves go first; the hub is one of the last two (at the end it has one neighbour left).
  EXPECT_TRUE(perm[n - 1] == 0 || perm[n - 2] == 0);
  std::vector<int> sorted = perm;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i) EXPECT_EQ(sorted[i], i);  // a permutation
}

TEST(KktLdltOrder, IpoptKktEliminatesSlacksThenMultipliersThenHessian) {
  std::mt19937 rng(1);
  const int nx = 16, nd = 4;
  const Triplets t = lowerTriplets(ipoptKkt(nx, nd, 4, 0.0, rng));
  std::vector<int> perm(nx + 2 * nd);
  int dense_from = -1;
  ASSERT_EQ(minimumDegreeOrder(nx + 2 * nd, static_cast<int>(t.rows.size()), t.rows.data(), t.cols.data(), 0,
                               perm.data(), &dense_from),
            Result::Ok);
  EXPECT_EQ(dense_from, 2 * nd);  // the Hessian block is the dense tail
  for (int k = 0; k < nd; ++k) EXPECT_GE(perm[k], nx) << k;                    // slacks first
  for (int k = 0; k < nd; ++k) EXPECT_LT(perm[k], nx + nd) << k;
  for (int k = nd; k < 2 * nd; ++k) EXPECT_GE(perm[k], nx + nd) << k;          // then multipliers
  for (int k = 2 * nd; k < nx + 2 * nd; ++k) EXPECT_LT(perm[k], nx) << k;      // the Hessian block last
}

TEST(KktLdltOrder, RejectsBadInput) {
  std::vector<int> perm(3);
  int dense_from = 0;
  const std::vector<int> rows{0, 1, 3}, cols{0, 1, 0};
  EXPECT_EQ(minimumDegreeOrder(3, 3, rows.data(), cols.data(), 0, perm.data(), &dense_from), Result::BadInput);
  EXPECT_EQ(minimumDegreeOrder(0, 0, rows.data(), cols.data(), 0, perm.data(), &dense_from), Result::BadInput);
  const std::vector<int> one_based{1, 2, 3}, cols1{1, 1, 1};
  EXPECT_EQ(minimumDegreeOrder(3, 3, one_based.data(), cols1.data(), 1, perm.data(), &dense_from), Result::Ok);
  EXPECT_EQ(minimumDegreeOrder(3, 3, one_based.data(), cols1.data(), 0, perm.data(), &dense_from), Result::BadInput);
}

TEST(KktLdltFactorization, SolvesIpoptKktAndCountsItsInertia) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int nx = 8 + trial * 4, nd = 2 + trial;
    const double delta_d = trial % 2 ? 0.0 : 1e-8;
    const MatX K = ipoptKkt(nx, nd, 4, delta_d, rng);
    const Triplets t = lowerTriplets(K);
    KktLdltFactorization f;
    ASSERT_EQ(f.analyse(static_cast<int>(K.rows()), t.rows, t.cols), Result::Ok);
    ASSERT_EQ(f.factorize(t.values), Result::Ok) << trial;
    EXPECT_EQ(f.denseFrom(), 2 * nd);
    EXPECT_EQ(f.negativePivots(), nd) << trial;  // Ipopt asks for exactly n_d negative eigenvalues
    EXPECT_EQ(f.negativePivots(), negativeEigenvalues(K));
    std::normal_distribution<double> nd01;
    VecX b(K.rows());
    for (int i = 0; i < b.size(); ++i) b[i] = nd01(rng);
    VecX x = b;
    f.solve(x.data());
    const VecX reference = K.fullPivLu().solve(b);
    EXPECT_LT((x - reference).norm(), 1e-9 * std::max(1.0, reference.norm())) << trial;
    EXPECT_LT((K * x - b).norm(), 1e-9 * std::max(1.0, b.norm())) << trial;
  }
}

TEST(KktLdltFactorization, QuasiDefiniteMatricesInAnyOrder) {
  // [A B'; B -C] with A, C positive definite is factorisable with 1x1 pivots in every order; its
  // inertia is (dim A, dim C).
  std::mt19937 rng(3);
  std::normal_distribution<double> nd;
  for (int trial = 0; trial < 10; ++trial) {
    const int na = 5 + trial, nc = 3 + trial;
    MatX K(na + nc, na + nc);
    K.topLeftCorner(na, na) = randomSpd(na, rng, 0.5);
    K.bottomRightCorner(nc, nc) = -randomSpd(nc, rng, 0.5);
    MatX B(nc, na);
    for (int i = 0; i < nc; ++i)
      for (int j = 0; j < na; ++j) B(i, j) = nd(rng);
    K.bottomLeftCorner(nc, na) = B;
    K.topRightCorner(na, nc) = B.transpose();
    const Triplets t = lowerTriplets(K);
    KktLdltFactorization f;
    ASSERT_EQ(f.analyse(na + nc, t.rows, t.cols), Result::Ok);
    EXPECT_EQ(f.denseFrom(), 0);  // a dense indefinite block: the Cholesky fails, 1x1 LDL' takes over
    ASSERT_EQ(f.factorize(t.values), Result::Ok);
    EXPECT_EQ(f.negativePivots(), nc);
    VecX b = VecX::LinSpaced(na + nc, -1.0, 2.0);
    VecX x = b;
    f.solve(x.data());
    EXPECT_LT((K * x - b).norm(), 1e-10 * b.norm());
  }
}

TEST(KktLdltFactorization, IndefiniteHessianBlockGivesItsTrueInertia) {
  // Ipopt's first trial at a nonconvex point: W + Sigma_x has a negative eigenvalue, so the dense tail
  // is not positive definite; the count must say so (Ipopt then raises delta_x).
  std::mt19937 rng(5);
  MatX K = ipoptKkt(12, 3, 4, 0.0, rng);
  K.topLeftCorner(12, 12) -= 40.0 * MatX::Identity(12, 12);
  const Triplets t = lowerTriplets(K);
  KktLdltFactorization f;
  ASSERT_EQ(f.analyse(18, t.rows, t.cols), Result::Ok);
  ASSERT_EQ(f.factorize(t.values), Result::Ok);
  EXPECT_EQ(f.negativePivots(), negativeEigenvalues(K));
  EXPECT_GT(f.negativePivots(), 3);
  VecX b = VecX::LinSpaced(18, -2.0, 1.0);
  VecX x = b;
  f.solve(x.data());
  EXPECT_LT((K * x - b).norm(), 1e-9 * b.norm());
}

TEST(KktLdltFactorization, SumsDuplicatesAndAcceptsEitherTriangle) {
  // K = [4 1; 1 3], given as 2 + 2 on the diagonal, the off-diagonal in the upper triangle.
  KktLdltFactorization f;
  const std::vector<int> rows{0, 0, 0, 1}, cols{0, 0, 1, 1};
  ASSERT_EQ(f.analyse(2, rows, cols), Result::Ok);
  ASSERT_EQ(f.factorize({2.0, 2.0, 1.0, 3.0}), Result::Ok);
  EXPECT_EQ(f.negativePivots(), 0);
  double x[2] = {5.0, 4.0};  // K [1 1]' = [5 4]'
  f.solve(x);
  EXPECT_NEAR(x[0], 1.0, 1e-14);
  EXPECT_NEAR(x[1], 1.0, 1e-14);
}

TEST(KktLdltFactorization, ReportsSingularMatrices) {
  // An equality-constraint KKT [H a; a' 0] with no regularisation, H dense: minimum degree eliminates
  // the constraint row (fewest neighbours) first, on its zero diagonal, and reports "singular" although
  // the matrix is not (static pivoting's limit). Ipopt reacts to that by perturbing the (2,2) block
  // (delta_c), after which the matrix is quasi-definite and factorises.
  MatX K = MatX::Zero(4, 4);
  K.topLeftCorner(3, 3) = MatX::Constant(3, 3, 0.5) + MatX::Identity(3, 3) * 2.0;
  K(3, 0) = K(0, 3) = 1.0;
  Triplets t = lowerTriplets(K);
  KktLdltFactorization f;
  ASSERT_EQ(f.analyse(4, t.rows, t.cols), Result::Ok);
  EXPECT_EQ(f.factorize(t.values), Result::Singular);
  EXPECT_LT(f.rank(), 4);
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    if (t.rows[k] == 3 && t.cols[k] == 3) t.values[k] = -1e-8;  // delta_c
  }
  ASSERT_EQ(f.factorize(t.values), Result::Ok);
  EXPECT_EQ(f.negativePivots(), 1);

  // Exact cancellation: [1 1; 1 1] (rank 1).
  KktLdltFactorization g;
  ASSERT_EQ(g.analyse(2, {0, 1, 1}, {0, 0, 1}), Result::Ok);
  EXPECT_EQ(g.factorize({1.0, 1.0, 1.0}), Result::Singular);
  EXPECT_EQ(g.rank(), 1);
  // NaN
  EXPECT_EQ(g.factorize({std::nan(""), 1.0, 1.0}), Result::Singular);
}

// The MA27 protocol as Ipopt's Ma27TSolverInterface drives it: analyse, allocate what INFO asks for,
// factorise the values placed in A(1..NZ), solve; plus the workspace-too-small answers.
TEST(KktLdltMa27, ProtocolMatchesDenseSolve) {
  std::mt19937 rng(11);
  const MatX K = ipoptKkt(24, 6, 4, 1e-9, rng);
  const Triplets t = lowerTriplets(K);
  ipfint n = static_cast<ipfint>(K.rows()), nz = static_cast<ipfint>(t.rows.size());
  std::vector<ipfint> irn(nz), icn(nz);
  for (int k = 0; k < nz; ++k) {
    irn[k] = t.rows[k] + 1;  // Fortran indices
    icn[k] = t.cols[k] + 1;
  }
  ipfint icntl[30];
  double cntl[5];
  kkt_ldlt_ma27::ma27id(icntl, cntl);
  std::vector<ipfint> iw(2 * (2 * nz + 3 * n + 1)), ikeep(3 * n), iw1(2 * n);
  ipfint liw = static_cast<ipfint>(iw.size()), nsteps = 0, iflag = 0, info[20];
  double ops = 0.0;
  kkt_ldlt_ma27::ma27ad(&n, &nz, irn.data(), icn.data(), iw.data(), &liw, ikeep.data(), iw1.data(), &nsteps, &iflag,
                        icntl, cntl, info, &ops);
  ASSERT_EQ(info[0], 0);
  ASSERT_GE(info[4], nz);
  ipfint la = info[4];
  liw = info[5];
  std::vector<double> a(la, std::nan(""));  // Ipopt's workspace is not initialised either
  iw.assign(liw, 0);
  ipfint maxfrt = 0;

  // Too small: -4 (A) and -3 (IW), with the size needed in INFO(2).
  ipfint la_small = nz;
  std::copy(t.values.begin(), t.values.end(), a.begin());
  kkt_ldlt_ma27::ma27bd(&n, &nz, irn.data(), icn.data(), a.data(), &la_small, iw.data(), &liw, ikeep.data(), &nsteps,
                        &maxfrt, iw1.data(), icntl, cntl, info);
  EXPECT_EQ(info[0], -4);
  EXPECT_EQ(info[1], la);
  ipfint liw_small = 2;
  kkt_ldlt_ma27::ma27bd(&n, &nz, irn.data(), icn.data(), a.data(), &la, iw.data(), &liw_small, ikeep.data(), &nsteps,
                        &maxfrt, iw1.data(), icntl, cntl, info);
  EXPECT_EQ(info[0], -3);
  EXPECT_EQ(info[1], liw);

  kkt_ldlt_ma27::ma27bd(&n, &nz, irn.data(), icn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(), &nsteps,
                        &maxfrt, iw1.data(), icntl, cntl, info);
  ASSERT_EQ(info[0], 0);
  EXPECT_EQ(info[14], 6);  // negative eigenvalues
  ASSERT_GE(maxfrt, n);
  std::vector<double> w(maxfrt);
  VecX b = VecX::LinSpaced(n, 1.0, 3.0);
  VecX x = b;
  kkt_ldlt_ma27::ma27cd(&n, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, x.data(), iw1.data(), &nsteps, icntl,
                        cntl);
  EXPECT_LT((K * x - b).norm(), 1e-10 * b.norm());

  // A singular matrix: IFLAG = 3 (Ipopt: SYMSOLVER_SINGULAR, then it regularises).
  std::fill(a.begin(), a.end(), 0.0);
  kkt_ldlt_ma27::ma27bd(&n, &nz, irn.data(), icn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(), &nsteps,
                        &maxfrt, iw1.data(), icntl, cntl, info);
  EXPECT_EQ(info[0], 3);

  // Index out of range in the analysis: IFLAG = 1 (fatal for Ipopt).
  irn[0] = n + 1;
  liw = static_cast<ipfint>(iw.size());
  kkt_ldlt_ma27::ma27ad(&n, &nz, irn.data(), icn.data(), iw.data(), &liw, ikeep.data(), iw1.data(), &nsteps, &iflag,
                        icntl, cntl, info, &ops);
  EXPECT_EQ(info[0], 1);
}

TEST(KktLdltMa27, RegistersWithIpopt) { EXPECT_EQ(registerKktLdltAsMa27(), ""); }
