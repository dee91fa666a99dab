#pragma once
// A qpOASES-style dense QP interface:
//   min 1/2 x' H x + g' x   s.t.  lb <= x <= ub,  lbA <= A x <= ubA
// init() solves cold; hotstart() solves a new problem of the same dimensions from a warm start.
// A failed solve returns a non-Success status and never a garbage solution as if it were one.
#include <string>

#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

struct QpProblem {
  MatX H;    // n x n, symmetric positive semi-definite
  VecX g;    // n
  MatX A;    // m x n (m may be 0)
  VecX lb, ub;    // n, use +-1e20 for none
  VecX lbA, ubA;  // m
};

// Lagrange multipliers of a QP in the solver's own sign convention (what duals() returns is what a
// primal-dual hotstart() takes): z_lower, z_upper >= 0 for the bounds (n each, 0 where no bound), y for
// the rows of A (m).
struct QpDuals {
  VecX z_lower, z_upper;
  VecX y;
};

enum class QpStatus { Success, MaxIterations, Infeasible, NumericalError, InvalidInput };

const char* qpStatusName(QpStatus s);

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  virtual QpStatus init(const QpProblem& problem) = 0;
  virtual QpStatus hotstart(const QpProblem& problem, const VecX& warm_start) = 0;
  // Primal-dual warm start (e.g. the shifted previous solution and its multipliers). A solver that
  // cannot use multipliers ignores them.
  virtual QpStatus hotstart(const QpProblem& problem, const VecX& warm_start, const QpDuals& duals) {
    (void)duals;
    return hotstart(problem, warm_start);
  }
  virtual const VecX& solution() const = 0;   // valid only after Success
  virtual int iterations() const = 0;         // of the last solve
  virtual double objective() const = 0;       // 1/2 x'Hx + g'x of the last solution
  // Multipliers of the last successful solve; all empty when the solver provides none.
  virtual const QpDuals& duals() const {
    static const QpDuals kNone;
    return kNone;
  }
};

}  // namespace adaptive_locomanip
