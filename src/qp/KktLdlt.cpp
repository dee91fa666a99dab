#include "adaptive_locomanip/qp/KktLdlt.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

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

Result minimumDegreeOrder(int n, int nz, const int* rows, const int* cols, int base, int* perm, int* dense_from) {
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
  std::vector<int> degree_at_elimination(n);
  for (int step = 0; step < n; ++step) {
    int p = -1;
    for (int i = 0; i < n; ++i) {
      if (alive[i] && (p < 0 || degree[i] < degree[p])) p = i;
    }
    perm[step] = p;
    degree_at_elimination[step] = degree[p];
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
  // The trailing clique: pivots adjacent to every pivot after them.
  int k = n;
  while (k > 0 && degree_at_elimination[k - 1] == n - k) --k;
  *dense_from = k;
  return Result::Ok;
}

void invertPermutation(int n, const int* perm, int* inverse) {
  for (int k = 0; k < n; ++k) inverse[perm[k]] = k;
}

Result factor(int n, int nz, const int* rows, const int* cols, int base, const double* values,
              const int* inverse, int dense_from, double* factor, double* work, int* negative_pivots, int* rank) {
  double* L = factor;
  double* D = factor + static_cast<std::size_t>(n) * n;
  auto column = [&](int k) { return L + static_cast<std::size_t>(k) * n; };
  for (int j = 0; j < n; ++j) std::fill(column(j) + j, column(j) + n, 0.0);  // the lower triangle is all that is used
  // work[i]: the sum of magnitudes that formed diagonal i (for the cancellation test).
  double* magnitude = work;
  std::fill(magnitude, magnitude + n, 0.0);
  for (int k = 0; k < nz; ++k) {
    const int pr = inverse[rows[k] - base], pc = inverse[cols[k] - base];
    const int i = std::max(pr, pc), j = std::min(pr, pc);
    column(j)[i] += values[k];
    if (i == j) magnitude[i] += std::abs(values[k]);
  }
  int negative = 0;
  // Right-looking 1x1 LDL' of pivots [first, last), updating the whole trailing matrix; false at a
  // zero pivot.
  auto ldlt = [&](int first, int last) {
    for (int k = first; k < last; ++k) {
      double* colk = column(k);
      const double d = colk[k];
      if (!std::isfinite(d) || !(std::abs(d) > kCancellationTol * magnitude[k])) {
        *rank = k;
        return false;
      }
      D[k] = d;
      if (d < 0.0) ++negative;
      const double inv = 1.0 / d;
      for (int j = k + 1; j < n; ++j) {
        const double cj = colk[j];
        if (cj == 0.0) continue;
        const double f = cj * inv;
        axpyMinus(column(j) + j, colk + j, f, n - j);
        magnitude[j] += std::abs(cj * f);
      }
      for (int i = k + 1; i < n; ++i) colk[i] *= inv;
    }
    return true;
  };
  auto finish = [&](bool ok) {
    *negative_pivots = negative;
    if (!ok) return Result::Singular;
    *rank = n;
    return Result::Ok;
  };

  // The sparse pivots, then the dense block.
  if (!ldlt(0, dense_from)) return finish(false);

  // The dense block: blocked Cholesky if it is positive definite, else (restored) 1x1 LDL'.
  const int m = n - dense_from;
  if (m == 0) return finish(true);
  double* backup = work + n;
  for (int j = 0; j < m; ++j) {
    const double* src = column(dense_from + j) + dense_from;
    std::copy(src + j, src + m, backup + static_cast<std::size_t>(j) * m + j);
  }
  Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>> block(column(dense_from) + dense_from, m, m,
                                                             Eigen::OuterStride<>(n));
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(block);
  bool positive = llt.info() == Eigen::Success;
  for (int j = 0; positive && j < m; ++j) {
    const double l = block(j, j);
    positive = std::isfinite(l) && l * l > kCancellationTol * magnitude[dense_from + j];
  }
  if (positive) {
    for (int j = 0; j < m; ++j) {
      const double l = block(j, j);
      D[dense_from + j] = l * l;
      const double inv = 1.0 / l;
      double* colj = column(dense_from + j) + dense_from;
      colj[j] = 1.0;
      for (int i = j + 1; i < m; ++i) colj[i] *= inv;
    }
    return finish(true);
  }
  for (int j = 0; j < m; ++j) {
    double* dst = column(dense_from + j) + dense_from;
    const double* src = backup + static_cast<std::size_t>(j) * m;
    std::copy(src + j, src + m, dst + j);
  }
  return finish(ldlt(dense_from, n));
}

void sparseColumns(int n, int dense_from, const double* factor, int* colptr, int* rowidx) {
  int count = 0;
  colptr[0] = 0;
  for (int k = 0; k < dense_from; ++k) {
    const double* colk = factor + static_cast<std::size_t>(k) * n;
    for (int i = k + 1; i < n; ++i) {
      if (colk[i] != 0.0) rowidx[count++] = i;
    }
    colptr[k + 1] = count;
  }
}

void solve(int n, const int* perm, int dense_from, const int* colptr, const int* rowidx, const double* factor,
           double* rhs, double* work) {
  const double* L = factor;
  const double* D = factor + static_cast<std::size_t>(n) * n;
  auto column = [&](int k) { return L + static_cast<std::size_t>(k) * n; };
  double* z = work;
  for (int k = 0; k < n; ++k) z[k] = rhs[perm[k]];
  for (int k = 0; k < dense_from; ++k) {
    const double zk = z[k];
    if (zk == 0.0) continue;
    const double* colk = column(k);
    for (int p = colptr[k]; p < colptr[k + 1]; ++p) z[rowidx[p]] -= colk[rowidx[p]] * zk;
  }
  for (int k = dense_from; k < n; ++k) {
    const double zk = z[k];
    if (zk != 0.0) axpyMinus(z + k + 1, column(k) + k + 1, zk, n - k - 1);
  }
  for (int k = 0; k < n; ++k) z[k] /= D[k];
  for (int k = n - 1; k >= dense_from; --k) z[k] -= dot(column(k) + k + 1, z + k + 1, n - k - 1);
  for (int k = dense_from - 1; k >= 0; --k) {
    const double* colk = column(k);
    double s = 0.0;
    for (int p = colptr[k]; p < colptr[k + 1]; ++p) s += colk[rowidx[p]] * z[rowidx[p]];
    z[k] -= s;
  }
  for (int k = 0; k < n; ++k) rhs[perm[k]] = z[k];
}

// ---------------------------------------------------------------------------------------------------
Result KktLdltFactorization::analyse(int n, const std::vector<int>& rows, const std::vector<int>& cols) {
  n_ = 0;
  if (rows.size() != cols.size()) return Result::BadInput;
  perm_.assign(std::max(n, 0), 0);
  const Result r =
      minimumDegreeOrder(n, static_cast<int>(rows.size()), rows.data(), cols.data(), 0, perm_.data(), &dense_from_);
  if (r != Result::Ok) return r;
  n_ = n;
  rows_ = rows;
  cols_ = cols;
  inverse_.assign(n, 0);
  invertPermutation(n, perm_.data(), inverse_.data());
  // NaN, not 0: factor() must never read the strict upper triangle (in Ipopt's workspace it is garbage).
  factor_.assign(static_cast<std::size_t>(factorSize(n)), std::numeric_limits<double>::quiet_NaN());
  work_.assign(static_cast<std::size_t>(workSize(n, dense_from_)), 0.0);
  colptr_.assign(dense_from_ + 1, 0);
  rowidx_.assign(static_cast<std::size_t>(columnListSize(n, dense_from_)), 0);
  return Result::Ok;
}

Result KktLdltFactorization::factorize(const std::vector<double>& values) {
  if (n_ == 0 || values.size() != rows_.size()) return Result::BadInput;
  const Result r = factor(n_, static_cast<int>(values.size()), rows_.data(), cols_.data(), 0, values.data(),
                          inverse_.data(), dense_from_, factor_.data(), work_.data(), &negative_pivots_, &rank_);
  if (r == Result::Ok) sparseColumns(n_, dense_from_, factor_.data(), colptr_.data(), rowidx_.data());
  return r;
}

void KktLdltFactorization::solve(double* rhs) {
  kkt_ldlt::solve(n_, perm_.data(), dense_from_, colptr_.data(), rowidx_.data(), factor_.data(), rhs, work_.data());
}

}  // namespace kkt_ldlt
}  // namespace adaptive_locomanip
