#include "adaptive_locomanip/qp/KktLdlt.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace adaptive_locomanip {
namespace kkt_ldlt {

namespace {

// The kernels below carry all of the dense block's cost. On x86-64 GCC builds them twice, for
// AVX2 + FMA and for the baseline, and picks one when the library loads (same machine, same
// results: deterministic as long as the run stays on one machine).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define KKT_LDLT_KERNEL __attribute__((target_clones("arch=haswell", "default"), noinline))
#else
#define KKT_LDLT_KERNEL
#endif

// Width of the dense block's panels: the trailing update applies this many pivots in one pass.
constexpr int kPanel = 4;

// a[i] -= b[i] * f for i in [0, len).
KKT_LDLT_KERNEL void axpyMinus(double* __restrict a, const double* __restrict b, double f, int len) {
  for (int i = 0; i < len; ++i) a[i] -= b[i] * f;
}

// a[i] -= sum_p b[p][i] * f[p] for i in [0, len), p < kPanel.
KKT_LDLT_KERNEL void panelUpdate(double* __restrict a, const double* __restrict b0, const double* __restrict b1,
                                 const double* __restrict b2, const double* __restrict b3, const double* f,
                                 int len) {
  const double f0 = f[0], f1 = f[1], f2 = f[2], f3 = f[3];
  for (int i = 0; i < len; ++i) a[i] -= b0[i] * f0 + b1[i] * f1 + b2[i] * f2 + b3[i] * f3;
}

KKT_LDLT_KERNEL double dot(const double* __restrict a, const double* __restrict b, int len) {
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

void symbolicAnalysis(int n, int nz, const int* rows, const int* cols, int base, const int* inverse, int dense_from,
                      int* offsets, int* colptr, int* rowidx) {
  // offsets: where each entry lands in L's lower triangle (pivot order).
  std::vector<char> nonzero(static_cast<std::size_t>(n) * dense_from, 0);  // column k < dense_from, row i
  for (int k = 0; k < nz; ++k) {
    const int pr = inverse[rows[k] - base], pc = inverse[cols[k] - base];
    const int i = std::max(pr, pc), j = std::min(pr, pc);
    offsets[k] = i == j ? -(i + j * n) - 1 : i + j * n;  // a diagonal entry as -(offset + 1)
    if (j < dense_from && i > j) nonzero[static_cast<std::size_t>(j) * n + i] = 1;
  }
  // Structural fill of the sparse columns: eliminating k couples every pair of rows below it.
  int count = 0;
  colptr[0] = 0;
  for (int k = 0; k < dense_from; ++k) {
    const int first = count;
    for (int i = k + 1; i < n; ++i) {
      if (nonzero[static_cast<std::size_t>(k) * n + i]) rowidx[count++] = i;
    }
    colptr[k + 1] = count;
    for (int a = first; a < count; ++a) {
      const int j = rowidx[a];
      if (j >= dense_from) break;  // rows are ascending; the dense block is dense anyway
      for (int b = a + 1; b < count; ++b) nonzero[static_cast<std::size_t>(j) * n + rowidx[b]] = 1;
    }
  }
}

Result factor(int n, int nz, const int* offsets, const double* values, int dense_from, const int* colptr,
              const int* rowidx, double* factor, double* work, int* negative_pivots, int* rank) {
  double* L = factor;
  double* D = factor + static_cast<std::size_t>(n) * n;
  auto column = [&](int k) { return L + static_cast<std::size_t>(k) * n; };
  for (int j = 0; j < n; ++j) std::fill(column(j) + j, column(j) + n, 0.0);  // the lower triangle is all that is used
  // work[i]: the sum of magnitudes that formed diagonal i (for the cancellation test).
  double* magnitude = work;
  std::fill(magnitude, magnitude + n, 0.0);
  for (int k = 0; k < nz; ++k) {
    const int o = offsets[k];
    if (o >= 0) {
      L[o] += values[k];
    } else {
      L[-o - 1] += values[k];
      magnitude[(-o - 1) / (n + 1)] += std::abs(values[k]);
    }
  }
  int negative = 0;
  auto finish = [&](bool ok) {
    *negative_pivots = negative;
    if (!ok) return Result::Singular;
    *rank = n;
    return Result::Ok;
  };

  // Takes L(c, c) as pivot c; false (rank c) when it is zero or lost to cancellation.
  double inv = 0.0;
  auto takePivot = [&](int c) {
    const double d = column(c)[c];
    if (!std::isfinite(d) || !(std::abs(d) > kCancellationTol * magnitude[c])) {
      *rank = c;
      return false;
    }
    D[c] = d;
    if (d < 0.0) ++negative;
    inv = 1.0 / d;
    return true;
  };

  // The sparse pivots: right-looking 1x1 LDL' over each column's structural rows only.
  for (int k = 0; k < dense_from; ++k) {
    if (!takePivot(k)) return finish(false);
    double* colk = column(k);
    const int begin = colptr[k], end = colptr[k + 1];
    for (int a = begin; a < end; ++a) {
      const int j = rowidx[a];
      const double f = colk[j] * inv;
      double* colj = column(j);
      for (int b = a; b < end; ++b) colj[rowidx[b]] -= colk[rowidx[b]] * f;
      magnitude[j] += std::abs(colk[j] * f);
    }
    for (int a = begin; a < end; ++a) colk[rowidx[a]] *= inv;
  }

  // The dense block, in panels of kPanel pivots: each panel is factorised column by column (updated by
  // the panel's earlier columns), then the whole trailing block is updated by the panel at once.
  for (int k = dense_from; k < n; k += kPanel) {
    const int width = std::min(kPanel, n - k);
    for (int p = 0; p < width; ++p) {
      const int c = k + p;
      double* colc = column(c);
      for (int q = 0; q < p; ++q) {
        const double l = column(k + q)[c];
        const double f = D[k + q] * l;
        axpyMinus(colc + c, column(k + q) + c, f, n - c);
        magnitude[c] += std::abs(l * f);
      }
      if (!takePivot(c)) return finish(false);
      for (int i = c + 1; i < n; ++i) colc[i] *= inv;
    }
    double f[kPanel] = {0.0, 0.0, 0.0, 0.0};
    const double* b[kPanel];
    for (int p = 0; p < kPanel; ++p) b[p] = column(k + std::min(p, width - 1));  // f = 0 pads a short panel
    for (int j = k + width; j < n; ++j) {
      double mag = 0.0;
      for (int p = 0; p < width; ++p) {
        const double l = b[p][j];
        f[p] = D[k + p] * l;
        mag += std::abs(l * f[p]);
      }
      magnitude[j] += mag;
      panelUpdate(column(j) + j, b[0] + j, b[1] + j, b[2] + j, b[3] + j, f, n - j);
    }
  }
  return finish(true);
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
  std::vector<int> inverse(n, 0);
  invertPermutation(n, perm_.data(), inverse.data());
  // NaN, not 0: factor() must never read the strict upper triangle (in Ipopt's workspace it is garbage).
  factor_.assign(static_cast<std::size_t>(factorSize(n)), std::numeric_limits<double>::quiet_NaN());
  work_.assign(static_cast<std::size_t>(workSize(n)), 0.0);
  colptr_.assign(dense_from_ + 1, 0);
  rowidx_.assign(static_cast<std::size_t>(columnListSize(n, dense_from_)), 0);
  offsets_.assign(rows.size(), 0);
  symbolicAnalysis(n, static_cast<int>(rows.size()), rows.data(), cols.data(), 0, inverse.data(), dense_from_,
                   offsets_.data(), colptr_.data(), rowidx_.data());
  return Result::Ok;
}

Result KktLdltFactorization::factorize(const std::vector<double>& values) {
  if (n_ == 0 || values.size() != offsets_.size()) return Result::BadInput;
  return factor(n_, static_cast<int>(values.size()), offsets_.data(), values.data(), dense_from_, colptr_.data(),
                rowidx_.data(), factor_.data(), work_.data(), &negative_pivots_, &rank_);
}

void KktLdltFactorization::solve(double* rhs) {
  kkt_ldlt::solve(n_, perm_.data(), dense_from_, colptr_.data(), rowidx_.data(), factor_.data(), rhs, work_.data());
}

}  // namespace kkt_ldlt
}  // namespace adaptive_locomanip
