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

enum class QpStatus { Success, MaxIterations, Infeasible, NumericalError, InvalidInput };

const char* qpStatusName(QpStatus s);

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  virtual QpStatus init(const QpProblem& problem) = 0;
  virtual QpStatus hotstart(const QpProblem& problem, const VecX& warm_start) = 0;
  virtual const VecX& solution() const = 0;   // valid only after Success
  virtual int iterations() const = 0;         // of the last solve
  virtual double objective() const = 0;       // 1/2 x'Hx + g'x of the last solution
};

}  // namespace adaptive_locomanip
