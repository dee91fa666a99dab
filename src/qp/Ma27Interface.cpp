#include "adaptive_locomanip/qp/Ma27Interface.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include <HSLLoader.h>

#include "adaptive_locomanip/qp/KktLdlt.h"

namespace adaptive_locomanip {

namespace {

// IKEEP (3n) after the analysis: the pivot order, its inverse, dense_from, and (n >= 2) whether IW
// holds this analysis' symbolic data yet.
// IW: a tag (factor valid), n, nz, dense_from, a tag (symbolic data valid); the pivot order (n); the
// structural column lists (colptr, rowidx); the entries' offsets in L (nz). Ipopt keeps IW between
// the factorisations of one analysis, so the symbolic data is computed by the first MA27BD only.
constexpr ipfint kTag = 0x4B4C4454;          // "KLDT"
constexpr ipfint kSymbolicTag = 0x4B4C5359;  // "KLSY"
constexpr int kHeader = 5;
// INFO indices (0-based) of the MA27 fields Ipopt reads.
constexpr int kIflag = 0, kIerror = 1, kNrlnec = 4, kNirnec = 5, kNrladu = 8, kNiradu = 9, kNcmpbr = 11,
              kNcmpbi = 12, kNeig = 14;
constexpr int kInfoSize = 20;

// Reals: the values (NZ), the factor, the scratch of factor().
std::int64_t realsNeeded(int n, int nz) { return nz + kkt_ldlt::factorSize(n) + kkt_ldlt::workSize(n); }
std::int64_t integersNeeded(int n, int nz, int dense_from) {
  return kHeader + n + kkt_ldlt::columnListSize(n, dense_from) + nz;
}

// The last pattern analysed by this thread and its result: consecutive MPC QPs mostly share one.
struct AnalysisCache {
  std::vector<ipfint> irn, icn, perm;
  int dense_from = 0;
  bool matches(int n, int nz, const ipfint* IRN, const ipfint* ICN) const {
    return static_cast<int>(perm.size()) == n && static_cast<int>(irn.size()) == nz &&
           std::equal(irn.begin(), irn.end(), IRN) && std::equal(icn.begin(), icn.end(), ICN);
  }
};

bool fitsInt(std::int64_t v) { return v <= std::numeric_limits<ipfint>::max(); }

std::atomic<std::uint64_t> factorizations{0};

}  // namespace

std::uint64_t kktLdltFactorizations() { return factorizations.load(std::memory_order_relaxed); }

namespace kkt_ldlt_ma27 {

void ma27id(ipfint* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
}

void ma27ad(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN, ipfint* IW, ipfint* LIW, ipfint* IKEEP,
            ipfint* IW1, ipfint* NSTEPS, ipfint* IFLAG, ipfint* ICNTL, double* CNTL, ipfint* INFO, double* OPS) {
  std::fill(INFO, INFO + kInfoSize, 0);
  const int n = *N, nz = *NZ;
  *NSTEPS = 1;
  *OPS = 0.0;
  if (n < 1 || n > kkt_ldlt::kMaxOrder || nz < 0 || !fitsInt(realsNeeded(n, nz)) ||
      !fitsInt(integersNeeded(n, nz, n))) {
    INFO[kIflag] = -1;  // MA27: N out of range
    INFO[kIerror] = n;
    return;
  }
  thread_local AnalysisCache cache;
  int dense_from = 0;
  if (cache.matches(n, nz, IRN, ICN)) {
    std::copy(cache.perm.begin(), cache.perm.end(), IKEEP);
    dense_from = cache.dense_from;
  } else {
    if (kkt_ldlt::minimumDegreeOrder(n, nz, IRN, ICN, 1, IKEEP, &dense_from) != kkt_ldlt::Result::Ok) {
      INFO[kIflag] = 1;  // an index out of range (Ipopt treats it as fatal)
      return;
    }
    cache.irn.assign(IRN, IRN + nz);
    cache.icn.assign(ICN, ICN + nz);
    cache.perm.assign(IKEEP, IKEEP + n);
    cache.dense_from = dense_from;
  }
  kkt_ldlt::invertPermutation(n, IKEEP, IKEEP + n);
  IKEEP[2 * n] = dense_from;
  if (n >= 2) IKEEP[2 * n + 1] = 0;  // symbolic data not in IW yet
  INFO[kNrlnec] = static_cast<ipfint>(realsNeeded(n, nz));
  INFO[kNirnec] = static_cast<ipfint>(integersNeeded(n, nz, dense_from));
  *OPS = static_cast<double>(n) * n * n / 3.0;  // upper bound
}

void ma27bd(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN, double* A, ipfint* LA, ipfint* IW,
            ipfint* LIW, ipfint* IKEEP, ipfint* NSTEPS, ipfint* MAXFRT, ipfint* IW1, ipfint* ICNTL, double* CNTL,
            ipfint* INFO) {
  factorizations.fetch_add(1, std::memory_order_relaxed);
  std::fill(INFO, INFO + kInfoSize, 0);
  const int n = *N, nz = *NZ;
  *MAXFRT = n;  // MA27CD's W: the solve's scratch
  const int dense_from = IKEEP[2 * n];
  if (*LIW < integersNeeded(n, nz, dense_from)) {
    INFO[kIflag] = -3;
    INFO[kIerror] = static_cast<ipfint>(integersNeeded(n, nz, dense_from));
    return;
  }
  if (*LA < realsNeeded(n, nz)) {
    INFO[kIflag] = -4;
    INFO[kIerror] = static_cast<ipfint>(realsNeeded(n, nz));
    return;
  }
  ipfint* perm = IW + kHeader;
  ipfint* colptr = perm + n;
  ipfint* rowidx = colptr + dense_from + 1;
  ipfint* offsets = colptr + kkt_ldlt::columnListSize(n, dense_from);
  const bool have_symbolic = n >= 2 && IKEEP[2 * n + 1] == 1 && IW[1] == n && IW[2] == nz &&
                             IW[3] == dense_from && IW[4] == kSymbolicTag;
  IW[0] = 0;  // the factor is valid only once the factorisation succeeded
  if (!have_symbolic) {
    IW[1] = n;
    IW[2] = nz;
    IW[3] = dense_from;
    std::copy(IKEEP, IKEEP + n, perm);
    kkt_ldlt::symbolicAnalysis(n, nz, IRN, ICN, 1, IKEEP + n, dense_from, offsets, colptr, rowidx);
    IW[4] = kSymbolicTag;
    if (n >= 2) IKEEP[2 * n + 1] = 1;
  }
  double* factor = A + nz;
  double* work = factor + kkt_ldlt::factorSize(n);
  int negative = 0, rank = 0;
  const kkt_ldlt::Result r =
      kkt_ldlt::factor(n, nz, offsets, A, dense_from, colptr, rowidx, factor, work, &negative, &rank);
  if (r == kkt_ldlt::Result::Ok) IW[0] = kTag;
  INFO[kNrladu] = static_cast<ipfint>(kkt_ldlt::factorSize(n));
  INFO[kNiradu] = static_cast<ipfint>(integersNeeded(n, nz, dense_from));
  INFO[kNcmpbr] = 0;
  INFO[kNcmpbi] = 0;
  INFO[kNeig] = negative;
  if (r == kkt_ldlt::Result::Singular) {
    INFO[kIflag] = 3;  // MA27: rank deficient; IERROR = rank
    INFO[kIerror] = rank;
  } else if (r != kkt_ldlt::Result::Ok) {
    INFO[kIflag] = -1;
  }
}

void ma27cd(ipfint* N, double* A, ipfint* LA, ipfint* IW, ipfint* LIW, double* W, ipfint* MAXFRT, double* RHS,
            ipfint* IW1, ipfint* NSTEPS, ipfint* ICNTL, double* CNTL) {
  // Only called after a successful MA27BD on these arrays (Ipopt's protocol); the tag guards misuse.
  if (IW[0] != kTag || IW[1] != *N || *MAXFRT < *N) {
    std::fill(RHS, RHS + std::max<ipfint>(*N, 0), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  const int n = IW[1], nz = IW[2], dense_from = IW[3];
  const ipfint* perm = IW + kHeader;
  const ipfint* colptr = perm + n;
  kkt_ldlt::solve(n, perm, dense_from, colptr, colptr + dense_from + 1, A + nz, RHS, W);
}

}  // namespace kkt_ldlt_ma27

std::string registerKktLdltAsMa27() {
  // Ipopt's HSL slot is process-wide: filled once, here, and never by anything else of ours.
  static std::once_flag once;
  static std::string problem;
  std::call_once(once, [] {
    if (LSL_isMA27available() != 0) {
      problem = "Ipopt's MA27 slot already holds another MA27 (an HSL library?): refusing to replace it";
      return;
    }
    LSL_setMA27(&kkt_ldlt_ma27::ma27ad, &kkt_ldlt_ma27::ma27bd, &kkt_ldlt_ma27::ma27cd, &kkt_ldlt_ma27::ma27id);
    if (LSL_isMA27available() == 0) problem = "Ipopt does not report MA27 available after registering KktLdlt";
  });
  return problem;
}

}  // namespace adaptive_locomanip
