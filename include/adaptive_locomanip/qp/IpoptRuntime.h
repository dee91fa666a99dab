#pragma once
// The process-wide parts of Ipopt this library replaces, checked in one place at start-up: KktLdlt in
// Ipopt's MA27 slot (Ma27Interface.h) and Ipopt's clock (IpoptClock.h). Both are link- or load-time
// facts of the executable, so a controller that would silently fall back to another factorisation or
// timer refuses to start instead.
#include <string>

#include "adaptive_locomanip/qp/IpoptQpSolver.h"

namespace adaptive_locomanip {

// Registers KktLdlt (when settings.linear_solver is kkt_ldlt), then solves a small QP of known solution
// with these settings and checks that it succeeded with that solution, that KktLdlt did the
// factorisation, and that Ipopt's clock calls reached IpoptClock. Returns "" when all hold, else one
// line saying what failed. The first call per linear solver does the work; later ones return its result.
std::string checkIpoptRuntime(const IpoptQpSettings& settings);

// checkIpoptRuntime(), throwing std::runtime_error with its line when it fails.
void requireIpoptRuntime(const IpoptQpSettings& settings);

}  // namespace adaptive_locomanip
