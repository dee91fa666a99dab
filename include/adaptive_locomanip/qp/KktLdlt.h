#pragma once
// LDL' factorisation of the small symmetric indefinite KKT systems Ipopt solves in every
// interior-point iteration of an MPC QP, with the inertia Ipopt's regularisation needs.
//
//   P K P' = L D L'   (L unit lower triangular, D diagonal: 1x1 pivots only)
//
// * Ordering: minimum degree on the sparsity pattern, computed once per structure (analyse()). On
//   Ipopt's KKT matrix of a condensed QP with inequality rows this eliminates every slack (degree 1),
//   then every row multiplier, then the dense Hessian block: the row multipliers' pivots
//   -delta_d - 1/(Sigma_s + delta_s) are < 0 and the Hessian block's pivots are those of the
//   positive definite reduced Hessian W + Sigma_x + J' S J, so static 1x1 pivots never break down
//   there. In general they are safe for quasi-definite matrices, which is what Ipopt's
//   regularisation (delta_x, delta_c > 0) produces after a reported singularity.
// * Storage: dense, in pivot order, lower triangle only; the update of each pivot runs over the rows
//   of its pattern only, so the sparse leading part costs O(n * degree) and only the trailing dense
//   block costs O(m^3 / 3).
// * A pivot that is zero, or whose value is lost to cancellation (|d| <= kCancellationTol times
//   the sum of magnitudes that formed it), stops the factorisation as "singular": Ipopt then
//   perturbs the system and factorises again, exactly as it does with MA27 or MUMPS.
//
// Everything lives in caller-provided arrays (KktLdltLayout) so that the MA27-interface adapter
// (Ma27Interface.h) can keep the factors in the workspaces Ipopt owns; KktLdltFactorization is the
// self-contained form, for tests and direct use.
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
// perm[k] = the original index of the k-th pivot (n entries). BadInput for an index out of range,
// n < 1 or n > kMaxOrder.
Result minimumDegreeOrder(int n, int nz, const int* rows, const int* cols, int base, int* perm);

// Number of doubles factor() needs in `factor` (n*n + n).
inline std::int64_t factorSize(int n) { return static_cast<std::int64_t>(n) * n + n; }

// inverse[perm[k]] = k.
void invertPermutation(int n, const int* perm, int* inverse);

// Factorises the matrix with entries values[k] at (rows[k], cols[k]) (duplicates are summed, either
// triangle; indices already checked by minimumDegreeOrder) in the order perm (inverse: its inverse).
// `factor` holds factorSize(n) doubles (L in its first n*n, column-major in pivot order, then D);
// `work` n doubles. On Ok, *negative_pivots is the number of negative eigenvalues; on Singular,
// *rank is the number of pivots accepted before the failing one.
Result factor(int n, int nz, const int* rows, const int* cols, int base, const double* values,
              const int* inverse, double* factor, double* work, int* negative_pivots, int* rank);

// Solves K x = b in place (rhs: n doubles) with a factor from factor(); `work`: n doubles.
void solve(int n, const int* perm, const double* factor, double* rhs, double* work);

// Owning form: analyse once per pattern, factorise and solve as often as needed.
class KktLdltFactorization {
 public:
  Result analyse(int n, const std::vector<int>& rows, const std::vector<int>& cols);  // 0-based
  Result factorize(const std::vector<double>& values);
  void solve(double* rhs);  // n doubles, in place; only after factorize() returned Ok
  int negativePivots() const { return negative_pivots_; }
  int rank() const { return rank_; }
  const std::vector<int>& order() const { return perm_; }

 private:
  int n_ = 0;
  std::vector<int> rows_, cols_, perm_, inverse_;
  std::vector<double> factor_, work_;
  int negative_pivots_ = 0;
  int rank_ = 0;
};

}  // namespace kkt_ldlt
}  // namespace adaptive_locomanip
