#pragma once
// LDL' factorisation of the small symmetric indefinite KKT systems Ipopt solves in every
// interior-point iteration of an MPC QP, with the inertia Ipopt's regularisation needs.
//
//   P K P' = L D L'   (L unit lower triangular, D diagonal: 1x1 pivots only)
//
// * Ordering: minimum degree on the sparsity pattern, once per structure (minimumDegreeOrder). On
//   Ipopt's KKT matrix of a condensed QP with inequality rows this eliminates every slack (degree 1),
//   then every row multiplier, then the dense Hessian block: the row multipliers' pivots
//   -delta_d - 1/(Sigma_s + delta_s) are < 0 and the Hessian block's pivots are those of the
//   positive definite reduced Hessian W + Sigma_x + J' S J, so static 1x1 pivots never break down
//   there. In general they are safe for quasi-definite matrices, which is what Ipopt's
//   regularisation (delta_x, delta_c > 0) produces after a reported singularity.
// * The ordering ends in a clique (every remaining node adjacent to every other): from `dense_from`
//   on, the trailing block is dense. Pivots before it are sparse right-looking updates over their
//   structural rows (symbolicAnalysis), O(degree^2) each; the dense block is factorised in panels of
//   4 pivots (one pass over the trailing block per panel, AVX2/FMA kernels where the CPU has them).
// * A pivot that is zero, or whose value is lost to cancellation (|d| <= kCancellationTol times
//   the sum of magnitudes that formed it), stops the factorisation as "singular": Ipopt then
//   perturbs the system and factorises again, exactly as it does with MA27 or MUMPS.
//
// Everything lives in caller-provided arrays so that the MA27-interface adapter (Ma27Interface.h)
// can keep the factors in the workspaces Ipopt owns; KktLdltFactorization is the self-contained
// form, for tests and direct use.
#include <cstdint>
#include <vector>

namespace adaptive_locomanip {
namespace kkt_ldlt {

// Relative size below which a pivot counts as lost to cancellation.
constexpr double kCancellationTol = 1e-14;
// Largest order handled (dense storage: n^2 doubles).
constexpr int kMaxOrder = 4000;

enum class Result { Ok, Singular, BadInput };

// Minimum-degree pivot order of the symmetric pattern given by nz (row, col) pairs, 0-based when
// base = 0 and 1-based (Fortran) when base = 1; either triangle, duplicates allowed. Writes
// perm[k] = the original index of the k-th pivot (n entries) and *dense_from = the first pivot of
// the trailing clique. BadInput for an index out of range, n < 1 or n > kMaxOrder.
Result minimumDegreeOrder(int n, int nz, const int* rows, const int* cols, int base, int* perm, int* dense_from);

// inverse[perm[k]] = k.
void invertPermutation(int n, const int* perm, int* inverse);

// Doubles factor() needs in `factor` (L: n*n, then D: n) and in `work`.
inline std::int64_t factorSize(int n) { return static_cast<std::int64_t>(n) * n + n; }
inline std::int64_t workSize(int n) { return n; }
// Integers the structural column lists (symbolicAnalysis) need at most.
inline std::int64_t columnListSize(int n, int dense_from) {
  return dense_from + 1 + static_cast<std::int64_t>(dense_from) * n;
}

// Once per structure, after the ordering: offsets[k] = where entry k (rows[k], cols[k]; either triangle)
// lands in L (nz entries; a diagonal entry's offset o stored as -o - 1), and the structural rows (pivot order, ascending, fill included) of L's
// columns before dense_from as column pointers (dense_from + 1) and row indices (columnListSize).
void symbolicAnalysis(int n, int nz, const int* rows, const int* cols, int base, const int* inverse, int dense_from,
                      int* offsets, int* colptr, int* rowidx);

// Factorises the matrix with entries values[k] at offsets[k] (duplicates are summed). L is stored
// column-major in pivot order, lower triangle only. On Ok, *negative_pivots is the number of negative
// eigenvalues; on Singular, *rank is the number of pivots accepted before the failing one.
Result factor(int n, int nz, const int* offsets, const double* values, int dense_from, const int* colptr,
              const int* rowidx, double* factor, double* work, int* negative_pivots, int* rank);

// Solves K x = b in place (rhs: n doubles); `work`: n doubles.
void solve(int n, const int* perm, int dense_from, const int* colptr, const int* rowidx, const double* factor,
           double* rhs, double* work);

// Owning form: analyse once per pattern, factorise and solve as often as needed.
class KktLdltFactorization {
 public:
  Result analyse(int n, const std::vector<int>& rows, const std::vector<int>& cols);  // 0-based
  Result factorize(const std::vector<double>& values);
  void solve(double* rhs);  // n doubles, in place; only after factorize() returned Ok
  int negativePivots() const { return negative_pivots_; }
  int rank() const { return rank_; }
  int denseFrom() const { return dense_from_; }
  const std::vector<int>& order() const { return perm_; }

 private:
  int n_ = 0, dense_from_ = 0;
  std::vector<int> perm_, offsets_, colptr_, rowidx_;
  std::vector<double> factor_, work_;
  int negative_pivots_ = 0;
  int rank_ = 0;
};

}  // namespace kkt_ldlt
}  // namespace adaptive_locomanip
