#include "adaptive_locomanip/qp/IpoptClock.h"

#include <atomic>
#include <ctime>

#include <IpUtils.hpp>

namespace adaptive_locomanip {
namespace {
std::atomic<std::uint64_t> clock_reads{0};
}

std::uint64_t ipoptClockReads() { return clock_reads.load(std::memory_order_relaxed); }

}  // namespace adaptive_locomanip

// These replace libipopt's own definitions of the same functions (IpoptClock.h says why and how).
namespace Ipopt {

Number CpuTime() {
  adaptive_locomanip::clock_reads.fetch_add(1, std::memory_order_relaxed);
  timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<Number>(now.tv_sec) + 1e-9 * static_cast<Number>(now.tv_nsec);
}

Number SysTime() {
  adaptive_locomanip::clock_reads.fetch_add(1, std::memory_order_relaxed);
  return 0.0;
}

}  // namespace Ipopt
