// The process-wide Ipopt facts (qp/IpoptRuntime.h): the start-up check passes here and proves KktLdlt
// factorised; and two solvers in one process do not serialise on a global lock unless they use MUMPS.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "adaptive_locomanip/qp/IpoptClock.h"
#include "adaptive_locomanip/qp/IpoptQpSolver.h"
#include "adaptive_locomanip/qp/IpoptRuntime.h"
#include "adaptive_locomanip/qp/Ma27Interface.h"

using namespace adaptive_locomanip;

namespace {

QpProblem smallQp() {
  QpProblem p;
  p.H = MatX::Identity(3, 3);
  p.g = VecX::Constant(3, -1.0);
  p.lb = VecX::Zero(3);
  p.ub = VecX::Constant(3, 10.0);
  p.A = MatX::Ones(1, 3);
  p.lbA = VecX::Constant(1, -1e20);
  p.ubA = VecX::Constant(1, 1.5);
  return p;  // solution (0.5, 0.5, 0.5)
}

// Solver A stops inside its first iteration until solver B (another thread) has finished a whole solve
// or `wait` has passed. Returns whether B finished while A was inside its solve.
bool secondSolveFinishesWhileFirstIsInside(const IpoptQpSettings& settings, std::chrono::seconds wait) {
  IpoptQpSolver a(settings), b(settings);
  std::mutex m;
  std::condition_variable cv;
  bool a_inside = false, b_done = false, b_done_while_a_inside = false, a_left = false;
  a.setIterationCallback([&](int iter) {
    if (iter != 0) return;
    std::unique_lock<std::mutex> lock(m);
    a_inside = true;
    cv.notify_all();
    cv.wait_for(lock, wait, [&] { return b_done; });
    b_done_while_a_inside = b_done;
    a_left = true;
  });
  const QpProblem p = smallQp();
  QpStatus sa = QpStatus::InvalidInput, sb = QpStatus::InvalidInput;
  std::thread ta([&] { sa = a.init(p); });
  {
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return a_inside; });
  }
  std::thread tb([&] {
    sb = b.init(p);
    std::lock_guard<std::mutex> lock(m);
    b_done = true;
    cv.notify_all();
  });
  ta.join();
  tb.join();
  EXPECT_EQ(sa, QpStatus::Success);
  EXPECT_EQ(sb, QpStatus::Success);
  EXPECT_TRUE(a_left);
  EXPECT_NEAR(a.solution()[0], 0.5, 1e-6);
  EXPECT_NEAR(b.solution()[0], 0.5, 1e-6);
  return b_done_while_a_inside;
}

IpoptQpSettings kktLdlt() {
  IpoptQpSettings s = IpoptQpSettings::productionDefaults();
  s.linear_solver = "kkt_ldlt";  // config/controller.yaml's choice
  return s;
}

}  // namespace

TEST(IpoptRuntime, StartUpCheckPassesForTheProductionSettings) {
  EXPECT_EQ(checkIpoptRuntime(kktLdlt()), "");
  EXPECT_NO_THROW(requireIpoptRuntime(kktLdlt()));
  IpoptQpSettings mumps = kktLdlt();
  mumps.linear_solver = "mumps";
  EXPECT_EQ(checkIpoptRuntime(mumps), "");
}

TEST(IpoptRuntime, OurFactorisationAndClockAreTheOnesThatRan) {
  const IpoptQpSettings s = kktLdlt();
  IpoptQpSolver solver(s);
  const auto factorizations = kktLdltFactorizations();
  const auto clock_reads = ipoptClockReads();
  ASSERT_EQ(solver.init(smallQp()), QpStatus::Success);
  EXPECT_GT(kktLdltFactorizations(), factorizations);
  EXPECT_GT(ipoptClockReads(), clock_reads);

  // The counter is KktLdlt's own: a MUMPS solve does not move it.
  IpoptQpSettings mumps = s;
  mumps.linear_solver = "mumps";
  IpoptQpSolver other(mumps);
  const auto before = kktLdltFactorizations();
  ASSERT_EQ(other.init(smallQp()), QpStatus::Success);
  EXPECT_EQ(kktLdltFactorizations(), before);
}

TEST(IpoptRuntime, TwoKktLdltSolversInOneProcessSolveInParallel) {
  // With a process-wide lock, B could not finish while A waits inside its solve: A would wait 30 s and
  // this would fail.
  EXPECT_TRUE(secondSolveFinishesWhileFirstIsInside(kktLdlt(), std::chrono::seconds(30)));
}

TEST(IpoptRuntime, MumpsSolversDoSerialise) {
  // The discriminating case of the test above: MUMPS is not thread-safe, so B waits for A's lock.
  IpoptQpSettings mumps = kktLdlt();
  mumps.linear_solver = "mumps";
  EXPECT_FALSE(secondSolveFinishesWhileFirstIsInside(mumps, std::chrono::seconds(1)));
}
