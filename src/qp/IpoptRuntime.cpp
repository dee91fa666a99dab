#include "adaptive_locomanip/qp/IpoptRuntime.h"

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include "adaptive_locomanip/qp/IpoptClock.h"
#include "adaptive_locomanip/qp/Ma27Interface.h"

namespace adaptive_locomanip {

namespace {

// min 1/2 (x0^2 + x1^2) - x0 - x1  s.t.  x0 + x1 <= 1,  0 <= x <= 10: the unconstrained optimum (1, 1)
// violates the row, so the solution is (1/2, 1/2) with the row active.
QpProblem probeProblem() {
  QpProblem p;
  p.H = MatX::Identity(2, 2);
  p.g = VecX::Constant(2, -1.0);
  p.lb = VecX::Zero(2);
  p.ub = VecX::Constant(2, 10.0);
  p.A = MatX::Ones(1, 2);
  p.lbA = VecX::Constant(1, -1e20);
  p.ubA = VecX::Constant(1, 1.0);
  return p;
}
constexpr double kProbeSolution = 0.5;
constexpr double kProbeTolerance = 1e-5;

std::string runCheck(const IpoptQpSettings& settings) {
  const bool kkt_ldlt = settings.linear_solver == "kkt_ldlt";
  if (kkt_ldlt) {
    const std::string why = registerKktLdltAsMa27();
    if (!why.empty()) return "Ipopt runtime: " + why;
  }
  const auto factorizations = kktLdltFactorizations();
  const auto clock_reads = ipoptClockReads();
  IpoptQpSolver solver(settings);
  const QpStatus status = solver.init(probeProblem());
  if (status != QpStatus::Success) {
    return "Ipopt runtime: a probe QP failed (Ipopt status " + std::to_string(solver.ipoptStatus()) + ")";
  }
  const VecX& x = solver.solution();
  if (std::abs(x[0] - kProbeSolution) > kProbeTolerance || std::abs(x[1] - kProbeSolution) > kProbeTolerance) {
    return "Ipopt runtime: a probe QP returned a wrong solution";
  }
  if (kkt_ldlt && kktLdltFactorizations() == factorizations) {
    return "Ipopt runtime: linear_solver kkt_ldlt is configured but Ipopt factorised with another MA27";
  }
  if (ipoptClockReads() == clock_reads) {
    return "Ipopt runtime: Ipopt's CpuTime() does not reach IpoptClock (link order): it would time with system calls";
  }
  return "";
}

}  // namespace

std::string checkIpoptRuntime(const IpoptQpSettings& settings) {
  // The facts checked belong to the process (one HSL slot, one symbol lookup order), so the result does
  // too: computed once per linear solver under this lock, then only read.
  static std::mutex mutex;
  static std::map<std::string, std::string> results;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = results.find(settings.linear_solver);
  if (it == results.end()) it = results.emplace(settings.linear_solver, runCheck(settings)).first;
  return it->second;
}

void requireIpoptRuntime(const IpoptQpSettings& settings) {
  const std::string why = checkIpoptRuntime(settings);
  if (!why.empty()) throw std::runtime_error(why);
}

}  // namespace adaptive_locomanip
