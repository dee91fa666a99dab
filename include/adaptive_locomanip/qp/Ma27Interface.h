#pragma once
// KktLdlt (KktLdlt.h) behind the Fortran entry points of HSL's MA27, handed to Ipopt through its
// linear-solver loader (HSLLoader.h: LSL_setMA27). Ipopt 3.11 installs no headers for plugging in a
// linear solver, but it loads MA27 at run time; registering these functions fills that slot
// in-process, so Ipopt's option linear_solver = "ma27" then factorises with KktLdlt.
//
// The protocol kept (Ipopt's Ma27TSolverInterface): MA27AD analyses the pattern (pivot order into
// IKEEP) and returns the workspace it needs in INFO(5) (reals) and INFO(6) (integers); MA27BD
// factorises the values Ipopt put in A(1..NZ) into the rest of A and IW and returns the number of
// negative eigenvalues in INFO(15), IFLAG = 3 for a singular matrix, -3 / -4 for a too small IW / A;
// MA27CD solves with A and IW. The factors live in those arrays, so Ipopt instances share nothing
// but a per-thread cache of the last ordering (a pattern seen again skips the minimum-degree pass).
#include <cstdint>
#include <string>

#include <HSLLoader.h>

namespace adaptive_locomanip {

// The entry points themselves (HSLLoader.h's ma27*_t signatures), exposed for tests of the protocol.
namespace kkt_ldlt_ma27 {
void ma27id(ipfint* ICNTL, double* CNTL);
void ma27ad(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN, ipfint* IW, ipfint* LIW, ipfint* IKEEP,
            ipfint* IW1, ipfint* NSTEPS, ipfint* IFLAG, ipfint* ICNTL, double* CNTL, ipfint* INFO, double* OPS);
void ma27bd(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN, double* A, ipfint* LA, ipfint* IW,
            ipfint* LIW, ipfint* IKEEP, ipfint* NSTEPS, ipfint* MAXFRT, ipfint* IW1, ipfint* ICNTL, double* CNTL,
            ipfint* INFO);
void ma27cd(ipfint* N, double* A, ipfint* LA, ipfint* IW, ipfint* LIW, double* W, ipfint* MAXFRT, double* RHS,
            ipfint* IW1, ipfint* NSTEPS, ipfint* ICNTL, double* CNTL);
}  // namespace kkt_ldlt_ma27

// Registers the entry points with Ipopt (once per process; later calls return the first result).
// Returns "" when Ipopt's MA27 slot holds KktLdlt, else one line saying why not (another MA27 was there
// first, or Ipopt does not see it). qp/IpoptRuntime.h checks the result at start-up.
std::string registerKktLdltAsMa27();

// How many factorisations (MA27BD calls) KktLdlt has done in this process: proof that Ipopt's MA27
// calls reach it.
std::uint64_t kktLdltFactorizations();

}  // namespace adaptive_locomanip
