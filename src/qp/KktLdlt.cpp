#include "adaptive_locomanip/qp/KktLdlt.h"

#include <algorithm>
#include <cmath>

namespace adaptive_locomanip {
namespace kkt_ldlt {

namespace {

// a[i] -= b[i] * f for i in [0, len): the whole cost of the trailing dense block.
inline void axpyMinus(double* __restrict a, const double* __restrict b, double f, int len) {
  for (int i = 0; i < len; ++i) a[i] -= b[i] * f;
}

inline double dot(const double* __restrict a, const double* __restrict b, int len) {
  double s = 0.0;
  for (int i = 0; i < len; ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

Result minimumDegreeOrder(int n, int nz, const int* rows, const int* cols, int base, int* perm) {
  if (n < 1 || n > kMaxOrder || nz < 0) return Result::BadInput;
  const int words = (n + 63) / 64;
  std::vector<std::uint64_t> adj(static_cast<std::size_t>(n) * words, 0);
  auto row = [&](int i) { return adj.data() + static_cast<std::size_t>(i) * words; };
  for (int k = 0; k < nz; ++k) {
    const int r = rows[k] - base, c = cols[k] - base;
    if (r < 0 || r >= n || c < 0 || c >= n) return Result::BadInput;
    if (r == c) continue;
    row(r)[c / 64] |= std::uint64_t{1} << (c % 64);
    row(c)[r / 64] |= std::uint64_t{1} << (r % 64);
  }
  std::vector<int> degree(n);
  auto count = [&](int i) {
    int d = 0;
    const std::uint64_t* ri = row(i);
    for (int w = 0; w < words; ++w) d += __builtin_popcountll(ri[w]);
    return d;
  };
  for (int i = 0; i < n; ++i) degree[i] = count(i);
  std::vector<char> alive(n, 1);
  for (int step = 0; step < n; ++step) {
    int p = -1;
    for (int i = 0; i < n; ++i) {
      if (alive[i] && (p < 0 || degree[i] < degree[p])) p = i;
    }
    perm[step] = p;
    alive[p] = 0;
    // Eliminating p makes its (alive) neighbours a clique.
    const std::uint64_t* rp = row(p);
    for (int w = 0; w < words; ++w) {
      std::uint64_t bits = rp[w];
      while (bits) {
        const int u = w * 64 + __builtin_ctzll(bits);
        bits &= bits - 1;
        std::uint64_t* ru = row(u);
        for (int v = 0; v < words; ++v) ru[v] |= rp[v];
        ru[u / 64] &= ~(std::uint64_t{1} << (u % 64));
        ru[p / 64] &= ~(std::uint64_t{1} << (p % 64));
        degree[u] = count(u);
      }
    }
  }
  return Result::Ok;
}

void invertPermutation(int n, const int* perm, int* inverse) {
  for (int k = 0; k < n; ++k) inverse[perm[k]] = k;
}

Result factor(int n, int nz, const int* rows, const int* cols, int base, const double* values,
              const int* inverse, double* factor, double* work, int* negative_pivots, int* rank) {
  double* L = factor;
  double* D = factor + static_cast<std::size_t>(n) * n;
  std::fill(L, L + static_cast<std::size_t>(n) * n, 0.0);
  // work[i]: the sum of magnitudes that formed diagonal i (for the cancellation test).
  std::fill(work, work + n, 0.0);
  for (int k = 0; k < nz; ++k) {
    const int pr = inverse[rows[k] - base], pc = inverse[cols[k] - base];
    const int i = std::max(pr, pc), j = std::min(pr, pc);
    L[i + static_cast<std::size_t>(j) * n] += values[k];
    if (i == j) work[i] += std::abs(values[k]);
  }
  int negative = 0;
  for (int k = 0; k < n; ++k) {
    double* colk = L + static_cast<std::size_t>(k) * n;
    const double d = colk[k];
    if (!std::isfinite(d) || !(std::abs(d) > kCancellationTol * work[k])) {
      *rank = k;
      *negative_pivots = negative;
      return Result::Singular;
    }
    D[k] = d;
    if (d < 0.0) ++negative;
    const double inv = 1.0 / d;
    // Right-looking update of the trailing matrix by the nonzeros of column k.
    for (int j = k + 1; j < n; ++j) {
      const double cj = colk[j];
      if (cj == 0.0) continue;
      const double f = cj * inv;
      double* colj = L + static_cast<std::size_t>(j) * n;
      axpyMinus(colj + j, colk + j, f, n - j);
      work[j] += std::abs(cj * f);
    }
    for (int i = k + 1; i < n; ++i) colk[i] *= inv;
  }
  *negative_pivots = negative;
  *rank = n;
  return Result::Ok;
}

void solve(int n, const int* perm, const double* factor, double* rhs, double* work) {
  const double* L = factor;
  const double* D = factor + static_cast<std::size_t>(n) * n;
  double* z = work;
  for (int k = 0; k < n; ++k) z[k] = rhs[perm[k]];
  for (int k = 0; k < n; ++k) {
    const double zk = z[k];
    if (zk != 0.0) axpyMinus(z + k + 1, L + static_cast<std::size_t>(k) * n + k + 1, zk, n - k - 1);
  }
  for (int k = 0; k < n; ++k) z[k] /= D[k];
  for (int k = n - 1; k >= 0; --k) z[k] -= dot(L + static_cast<std::size_t>(k) * n + k + 1, z + k + 1, n - k - 1);
  for (int k = 0; k < n; ++k) rhs[perm[k]] = z[k];
}

// ---------------------------------------------------------------------------------------------------
Result KktLdltFactorization::analyse(int n, const std::vector<int>& rows, const std::vector<int>& cols) {
  n_ = 0;
  if (rows.size() != cols.size()) return Result::BadInput;
  perm_.assign(std::max(n, 0), 0);
  const Result r = minimumDegreeOrder(n, static_cast<int>(rows.size()), rows.data(), cols.data(), 0, perm_.data());
  if (r != Result::Ok) return r;
  n_ = n;
  rows_ = rows;
  cols_ = cols;
  inverse_.assign(n, 0);
  invertPermutation(n, perm_.data(), inverse_.data());
  factor_.assign(static_cast<std::size_t>(factorSize(n)), 0.0);
  work_.assign(n, 0.0);
  return Result::Ok;
}

Result KktLdltFactorization::factorize(const std::vector<double>& values) {
  if (n_ == 0 || values.size() != rows_.size()) return Result::BadInput;
  return factor(n_, static_cast<int>(values.size()), rows_.data(), cols_.data(), 0, values.data(), inverse_.data(),
                factor_.data(), work_.data(), &negative_pivots_, &rank_);
}

void KktLdltFactorization::solve(double* rhs) { kkt_ldlt::solve(n_, perm_.data(), factor_.data(), rhs, work_.data()); }

}  // namespace kkt_ldlt
}  // namespace adaptive_locomanip
