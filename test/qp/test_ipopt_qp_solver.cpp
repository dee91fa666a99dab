#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <limits>
#include <string>

#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/qp/IpoptClock.h"
#include "adaptive_locomanip/qp/IpoptQpSolver.h"

#include <IpUtils.hpp>

using namespace adaptive_locomanip;

namespace {

constexpr double kInf = 1e20;

IpoptQpSettings productionSettings() {
  const YAML::Node root = yaml::loadFile("config/controller.yaml");
  return IpoptQpSettings::load(yaml::child(root, "", "qp"), "qp");
}

QpProblem boxProblem(const MatX& H, const VecX& g) {
  QpProblem p;
  p.H = H;
  p.g = g;
  p.A.resize(0, g.size());
  p.lb = VecX::Constant(g.size(), -kInf);
  p.ub = VecX::Constant(g.size(), kInf);
  p.lbA.resize(0);
  p.ubA.resize(0);
  return p;
}

MatX spdMatrix() {
  MatX H(3, 3);
  H << 4, 1, 0.5,  //
      1, 3, 0.2,   //
      0.5, 0.2, 2;
  return H;
}

// "Production": config/controller.yaml as it is; "ProductionMumps" / "ProductionKktLdlt": with that
// linear solver; "IpoptDefaults": Ipopt's own options (MUMPS).
// Box -0.5 <= x <= 0.5 and x0 + x1 + x2 <= 0.2, with bounds and the row active at the optimum.
QpProblem boxAndRowProblem() {
  VecX g(3);
  g << -3, 3, -0.5;
  QpProblem p = boxProblem(spdMatrix(), g);
  p.lb.setConstant(-0.5);
  p.ub.setConstant(0.5);
  p.A.resize(1, 3);
  p.A << 1, 1, 1;
  p.lbA = VecX::Constant(1, -kInf);
  p.ubA = VecX::Constant(1, 0.2);
  return p;
}

class IpoptQpSolverTest : public ::testing::TestWithParam<std::string> {
 protected:
  IpoptQpSettings settings() const {
    if (GetParam() == "IpoptDefaults") return IpoptQpSettings::ipoptDefaults();
    IpoptQpSettings s = productionSettings();
    if (GetParam() == "ProductionMumps") s.linear_solver = "mumps";
    if (GetParam() == "ProductionKktLdlt") s.linear_solver = "kkt_ldlt";
    return s;
  }
};

}  // namespace

TEST(IpoptQpSettingsTest, LoadsControllerYaml) {
  const IpoptQpSettings s = productionSettings();
  EXPECT_DOUBLE_EQ(s.tol, 1e-6);
  EXPECT_EQ(s.max_iter, 100);
  EXPECT_TRUE(s.mehrotra);
  EXPECT_EQ(s.print_level, 0);
  EXPECT_TRUE(s.constant_derivatives);
  EXPECT_EQ(s.linear_solver, "kkt_ldlt");
  EXPECT_TRUE(s.warm_start);
  EXPECT_EQ(s.mumps_pivot_order, 0);
  EXPECT_EQ(s.mumps_scaling, 0);
  EXPECT_EQ(s.mumps_permuting_scaling, 7);
  EXPECT_EQ(s.min_refinement_steps, 0);
  EXPECT_TRUE(s.reoptimize);
  // Ipopt's own defaults stay Ipopt's.
  const IpoptQpSettings d = IpoptQpSettings::ipoptDefaults();
  EXPECT_EQ(d.mumps_pivot_order, 7);
  EXPECT_EQ(d.mumps_scaling, 77);
  EXPECT_EQ(d.mumps_permuting_scaling, 7);
  EXPECT_EQ(d.min_refinement_steps, 1);
  EXPECT_FALSE(d.reoptimize);
  EXPECT_FALSE(d.warm_start);
  auto refused = [](const std::string& extra, const std::string& key) {
    const YAML::Node n = YAML::Load("{tol: 1.0e-6, max_iter: 10, mehrotra: true, print_level: 0, " + extra + "}");
    try {
      IpoptQpSettings::load(n, "qp");
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), "qp." + key) << e.what();
      return;
    }
    ADD_FAILURE() << extra << " was accepted";
  };
  refused("mumps_pivot_order: 8", "mumps_pivot_order");
  refused("mumps_scaling: 9", "mumps_scaling");
  refused("mumps_permuting_scaling: -1", "mumps_permuting_scaling");
  refused("min_refinement_steps: -1", "min_refinement_steps");
  refused("reoptimize: maybe", "reoptimize");
  refused("linear_solver: ma57", "linear_solver");
  refused("warm_start_mult_bound_push: 0.0", "warm_start_mult_bound_push");
  YAML::Node bad = YAML::Load("{tol: -1.0, max_iter: 10, mehrotra: true, print_level: 0}");
  EXPECT_THROW(IpoptQpSettings::load(bad, "qp"), ConfigError);
  YAML::Node missing = YAML::Load("{tol: 1.0e-6, mehrotra: true, print_level: 0}");
  EXPECT_THROW(IpoptQpSettings::load(missing, "qp"), ConfigError);
}

TEST(QpStatusTest, Names) {
  EXPECT_STREQ(qpStatusName(QpStatus::Success), "Success");
  EXPECT_STREQ(qpStatusName(QpStatus::Infeasible), "Infeasible");
  EXPECT_STREQ(qpStatusName(QpStatus::InvalidInput), "InvalidInput");
}

TEST_P(IpoptQpSolverTest, UnconstrainedMatchesClosedForm) {
  IpoptQpSolver solver(settings());
  const MatX H = spdMatrix();
  VecX g(3);
  g << 1, -2, 3;
  ASSERT_EQ(solver.init(boxProblem(H, g)), QpStatus::Success);
  const VecX expected = -H.ldlt().solve(g);
  EXPECT_LT((solver.solution() - expected).norm(), 1e-6);
  EXPECT_NEAR(solver.objective(), -0.5 * g.dot(H.ldlt().solve(g)), 1e-8);
  EXPECT_GE(solver.iterations(), 0);
}

TEST_P(IpoptQpSolverTest, EqualityConstrainedMatchesKkt) {
  IpoptQpSolver solver(settings());
  const MatX H = spdMatrix();
  VecX g(3);
  g << 1, -2, 3;
  QpProblem p = boxProblem(H, g);
  p.A.resize(2, 3);
  p.A << 1, 1, 1,  //
      1, -1, 2;
  p.lbA.resize(2);
  p.lbA << 1.0, 0.5;
  p.ubA = p.lbA;
  ASSERT_EQ(solver.init(p), QpStatus::Success);
  // [H A'; A 0] [x; nu] = [-g; b]
  MatX K = MatX::Zero(5, 5);
  K.topLeftCorner(3, 3) = H;
  K.topRightCorner(3, 2) = p.A.transpose();
  K.bottomLeftCorner(2, 3) = p.A;
  VecX rhs(5);
  rhs << -g, p.lbA;
  const VecX sol = K.fullPivLu().solve(rhs);
  EXPECT_LT((solver.solution() - sol.head(3)).norm(), 1e-6);
  EXPECT_LT((p.A * solver.solution() - p.lbA).norm(), 1e-7);
}

TEST_P(IpoptQpSolverTest, ActiveBounds) {
  // min 1/2 |x|^2 - (3, -3, 0.5)'x  s.t. x in [-1, 1]^3  ->  x = clamp((3, -3, 0.5)) = (1, -1, 0.5).
  IpoptQpSolver solver(settings());
  VecX g(3);
  g << -3, 3, -0.5;
  QpProblem p = boxProblem(MatX::Identity(3, 3), g);
  p.lb.setConstant(-1.0);
  p.ub.setConstant(1.0);
  ASSERT_EQ(solver.init(p), QpStatus::Success);
  EXPECT_NEAR(solver.solution()[0], 1.0, 1e-6);
  EXPECT_NEAR(solver.solution()[1], -1.0, 1e-6);
  EXPECT_NEAR(solver.solution()[2], 0.5, 1e-6);
  // f = 1/2 (1 + 1 + 0.25) - 3 - 3 - 0.25
  EXPECT_NEAR(solver.objective(), 1.125 - 6.25, 1e-6);
}

TEST_P(IpoptQpSolverTest, ActiveGeneralInequality) {
  // min 1/2 |x - (2, 2)|^2  s.t. x1 + x2 <= 2  ->  projection onto the half-plane: x = (1, 1).
  IpoptQpSolver solver(settings());
  VecX g(2);
  g << -2, -2;
  QpProblem p = boxProblem(MatX::Identity(2, 2), g);
  p.A.resize(1, 2);
  p.A << 1, 1;
  p.lbA = VecX::Constant(1, -kInf);
  p.ubA = VecX::Constant(1, 2.0);
  ASSERT_EQ(solver.init(p), QpStatus::Success);
  EXPECT_NEAR(solver.solution()[0], 1.0, 1e-6);
  EXPECT_NEAR(solver.solution()[1], 1.0, 1e-6);
  EXPECT_NEAR(solver.objective(), 1.0 - 4.0, 1e-6);
}

TEST_P(IpoptQpSolverTest, InfeasibleIsNeverSuccess) {
  // x in [0, 1]^2 but x1 + x2 >= 3.
  IpoptQpSolver solver(settings());
  QpProblem p = boxProblem(MatX::Identity(2, 2), VecX::Zero(2));
  p.lb.setZero();
  p.ub.setOnes();
  p.A.resize(1, 2);
  p.A << 1, 1;
  p.lbA = VecX::Constant(1, 3.0);
  p.ubA = VecX::Constant(1, kInf);
  const QpStatus s = solver.init(p);
  EXPECT_EQ(s, QpStatus::Infeasible) << qpStatusName(s) << " ipopt " << solver.ipoptStatus();
  EXPECT_EQ(solver.status(), s);
  // The solution of an earlier success is not replaced by the rejected iterate.
  ASSERT_EQ(solver.init(boxProblem(MatX::Identity(2, 2), -VecX::Ones(2))), QpStatus::Success);
  const VecX good = solver.solution();
  EXPECT_NE(solver.init(p), QpStatus::Success);
  EXPECT_EQ(solver.solution(), good);
}

TEST_P(IpoptQpSolverTest, InvalidInputIsRejected) {
  IpoptQpSolver solver(settings());
  const QpProblem ok = boxProblem(spdMatrix(), VecX::Ones(3));
  QpProblem p = ok;
  p.g[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.init(p), QpStatus::InvalidInput);
  EXPECT_EQ(solver.iterations(), 0);
  p = ok;
  p.H(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(solver.init(p), QpStatus::InvalidInput);
  p = ok;
  p.lb[0] = 1.0;
  p.ub[0] = 0.0;
  EXPECT_EQ(solver.init(p), QpStatus::InvalidInput);
  p = ok;
  p.lb[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.init(p), QpStatus::InvalidInput);
  p = ok;
  p.g.resize(2);
  EXPECT_EQ(solver.init(p), QpStatus::InvalidInput);
  p = ok;
  p.A.resize(1, 3);
  p.A << 1, std::numeric_limits<double>::quiet_NaN(), 0;
  p.lbA = VecX::Zero(1);
  p.ubA = VecX::Ones(1);
  EXPECT_EQ(solver.init(p), QpStatus::InvalidInput);
  p = ok;
  p.H(0, 1) += 1.0;  // not symmetric
  EXPECT_EQ(solver.init(p), QpStatus::InvalidInput);
  EXPECT_EQ(solver.hotstart(ok, VecX::Zero(2)), QpStatus::InvalidInput);
  // Infinite bounds are "no bound", not invalid.
  p = ok;
  p.lb.setConstant(-std::numeric_limits<double>::infinity());
  p.ub.setConstant(std::numeric_limits<double>::infinity());
  EXPECT_EQ(solver.init(p), QpStatus::Success);
}

TEST_P(IpoptQpSolverTest, HotstartFromOptimumReturnsSameSolution) {
  IpoptQpSolver solver(settings());
  const QpProblem p = boxAndRowProblem();
  ASSERT_EQ(solver.init(p), QpStatus::Success);
  const VecX x = solver.solution();
  const int cold_iterations = solver.iterations();
  ASSERT_EQ(solver.hotstart(p, x), QpStatus::Success);
  EXPECT_LT((solver.solution() - x).norm(), 1e-6);
  EXPECT_LE(solver.iterations(), cold_iterations);
  // A poor warm start still reaches the same optimum.
  ASSERT_EQ(solver.hotstart(p, VecX::Constant(3, 0.4)), QpStatus::Success);
  EXPECT_LT((solver.solution() - x).norm(), 1e-6);
}

TEST_P(IpoptQpSolverTest, PrimalDualHotstart) {
  IpoptQpSolver solver(settings());
  const QpProblem p = boxAndRowProblem();
  ASSERT_EQ(solver.init(p), QpStatus::Success);
  const VecX x = solver.solution();
  const QpDuals duals = solver.duals();
  ASSERT_EQ(duals.z_lower.size(), 3);
  ASSERT_EQ(duals.z_upper.size(), 3);
  ASSERT_EQ(duals.y.size(), 1);
  EXPECT_GE(duals.z_lower.minCoeff(), 0.0);
  EXPECT_GE(duals.z_upper.minCoeff(), 0.0);
  const int cold_iterations = solver.iterations();
  ASSERT_EQ(solver.hotstart(p, x, duals), QpStatus::Success);
  EXPECT_LT((solver.solution() - x).norm(), 1e-6);
  EXPECT_LE(solver.iterations(), cold_iterations);
  // The multipliers of another problem (a poor guess) still lead to the optimum.
  QpDuals poor = duals;
  poor.z_lower.setConstant(1.0);
  poor.z_upper.setConstant(1.0);
  poor.y.setConstant(-1.0);
  ASSERT_EQ(solver.hotstart(p, VecX::Constant(3, 0.1), poor), QpStatus::Success);
  EXPECT_LT((solver.solution() - x).norm(), 1e-6);
  // Malformed multipliers are refused.
  QpDuals bad = duals;
  bad.y.resize(2);
  EXPECT_EQ(solver.hotstart(p, x, bad), QpStatus::InvalidInput);
  bad = duals;
  bad.z_lower[0] = -1.0;
  EXPECT_EQ(solver.hotstart(p, x, bad), QpStatus::InvalidInput);
  bad = duals;
  bad.z_upper[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.hotstart(p, x, bad), QpStatus::InvalidInput);
  EXPECT_EQ(solver.iterations(), 0);
}

TEST_P(IpoptQpSolverTest, SequenceOfChangingSizesMatchesFreshSolvers) {
  // One solver reused (ReOptimizeTNLP in production) over problems whose sizes and structure change
  // gives what a fresh solver gives for each.
  IpoptQpSolver reused(settings());
  for (int round = 0; round < 2; ++round) {
    for (int n = 2; n <= 5; ++n) {
      const int size = round == 0 ? n : 7 - n;
      MatX H = MatX::Identity(size, size) * 2.0;
      for (int i = 0; i + 1 < size; ++i) H(i, i + 1) = H(i + 1, i) = 0.5;
      VecX g(size);
      for (int i = 0; i < size; ++i) g[i] = std::sin(1.0 + i + size);
      QpProblem p = boxProblem(H, g);
      p.lb.setConstant(-0.2);
      p.A = MatX::Ones(1, size);
      p.lbA = VecX::Constant(1, -kInf);
      p.ubA = VecX::Constant(1, 0.1 * size);
      IpoptQpSolver fresh(settings());
      ASSERT_EQ(fresh.init(p), QpStatus::Success);
      const QpStatus s = (round + n) % 2 == 0 ? reused.init(p) : reused.hotstart(p, VecX::Zero(size));
      ASSERT_EQ(s, QpStatus::Success) << size;
      EXPECT_LT((reused.solution() - fresh.solution()).norm(), 1e-6) << size;
    }
  }
}

TEST_P(IpoptQpSolverTest, MaxIterationsIsReported) {
  IpoptQpSettings s = settings();
  s.max_iter = 1;
  IpoptQpSolver solver(s);
  QpProblem p = boxProblem(spdMatrix(), VecX::Ones(3));
  p.lb.setConstant(0.1);
  p.ub.setConstant(kInf);
  EXPECT_EQ(solver.init(p), QpStatus::MaxIterations);
}

TEST_P(IpoptQpSolverTest, ZeroVariables) {
  IpoptQpSolver solver(settings());
  const QpProblem p = boxProblem(MatX(0, 0), VecX(0));
  EXPECT_EQ(solver.init(p), QpStatus::Success);
  EXPECT_EQ(solver.solution().size(), 0);
  EXPECT_DOUBLE_EQ(solver.objective(), 0.0);
}

TEST(IpoptQpSolverOptionFile, StrayOptionFileIsIgnored) {
  // An ipopt.opt in the working directory that would break every solve must not be read.
  char dir_template[] = "/tmp/ipopt_opt_test_XXXXXX";
  ASSERT_NE(mkdtemp(dir_template), nullptr);
  char* old_cwd = getcwd(nullptr, 0);
  ASSERT_NE(old_cwd, nullptr);
  const std::string dir(dir_template);
  {
    std::ofstream opt(dir + "/ipopt.opt");
    opt << "max_iter 0\n";
  }
  ASSERT_EQ(chdir(dir.c_str()), 0);
  IpoptQpSolver solver(IpoptQpSettings::ipoptDefaults());
  QpProblem p = boxProblem(MatX::Identity(2, 2), VecX::Ones(2));
  p.lb.setConstant(-0.5);
  const QpStatus s = solver.init(p);
  EXPECT_EQ(chdir(old_cwd), 0);
  free(old_cwd);
  std::remove((dir + "/ipopt.opt").c_str());
  rmdir(dir.c_str());
  EXPECT_EQ(s, QpStatus::Success);
  EXPECT_NEAR(solver.solution()[0], -0.5, 1e-6);
}

// The two linear solvers factorise the same KKT systems: same optima on random dense QPs with bounds
// and two-sided rows (the MPC's shape), cold and warm.
TEST(IpoptQpSolverLinearSolvers, KktLdltMatchesMumps) {
  IpoptQpSettings mumps = productionSettings();
  mumps.linear_solver = "mumps";
  IpoptQpSettings ldlt = mumps;
  ldlt.linear_solver = "kkt_ldlt";
  IpoptQpSolver a(mumps), b(ldlt);
  std::srand(5);
  int compared = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 6 + trial % 20, m = 2 + trial % 7;
    const MatX M = MatX::Random(n, n);
    QpProblem p = boxProblem(M * M.transpose() + 1e-3 * MatX::Identity(n, n), VecX::Random(n) * 10.0);
    p.lb = VecX::Zero(n);
    p.ub = VecX::Constant(n, 5.0);
    p.A = MatX::Random(m, n).cwiseAbs();
    p.lbA = VecX::Constant(m, 0.5);
    p.ubA = VecX::Constant(m, 3.0);
    const QpStatus sa = trial % 3 ? a.hotstart(p, VecX::Constant(n, 0.1)) : a.init(p);
    const QpStatus sb = trial % 3 ? b.hotstart(p, VecX::Constant(n, 0.1)) : b.init(p);
    ASSERT_EQ(sa, sb) << trial;
    if (sa != QpStatus::Success) continue;
    ++compared;
    EXPECT_LT((a.solution() - b.solution()).cwiseAbs().maxCoeff(), 1e-5) << trial;
    EXPECT_NEAR(a.objective(), b.objective(), 1e-6 * std::max(1.0, std::abs(a.objective()))) << trial;
  }
  EXPECT_GE(compared, 25);
}

// Ipopt's timing calls land in IpoptClock.cpp, not in getrusage (IpoptClock.h): a solve reads that
// clock for every timed task of every iteration, and it is the monotonic clock.
TEST(IpoptClockTest, IpoptTimesWithTheOverride) {
  IpoptQpSolver solver(productionSettings());
  const std::uint64_t before = ipoptClockReads();
  ASSERT_EQ(solver.init(boxAndRowProblem()), QpStatus::Success);
  EXPECT_GT(ipoptClockReads(), before + 20 * static_cast<std::uint64_t>(std::max(1, solver.iterations())));

  const double t0 = Ipopt::CpuTime();
  timespec pause{0, 20000000};
  nanosleep(&pause, nullptr);  // a sleep uses no CPU: only an elapsed-time clock moves
  const double t1 = Ipopt::CpuTime();
  EXPECT_GE(t1 - t0, 0.019);
  EXPECT_LT(t1 - t0, 5.0);
  EXPECT_EQ(Ipopt::SysTime(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(ProductionAndDefaults, IpoptQpSolverTest,
                         ::testing::Values("Production", "ProductionMumps", "ProductionKktLdlt", "IpoptDefaults"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });
