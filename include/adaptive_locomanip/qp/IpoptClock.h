#pragma once
// Ipopt 3.11 times every sub-task of every iteration (TimedTask::Start/End) through Ipopt::CpuTime()
// and Ipopt::SysTime(), each one getrusage(RUSAGE_SELF) system call: about 660 calls per MPC QP of 7
// iterations, ~1 ms of a ~2 ms solve on a paravirtualised VM (docs/PERFORMANCE.md). Ipopt >= 3.13
// collects these statistics only on request (timing_statistics); 3.11 has no such option.
//
// src/qp/IpoptClock.cpp therefore defines Ipopt::CpuTime() and Ipopt::SysTime() in this library. Ipopt
// calls both through its PLT, and this library comes before libipopt in the dynamic linker's lookup
// order of every binary that uses it (it is what links libipopt), so Ipopt's calls land here:
//  * CpuTime() reads CLOCK_MONOTONIC (vDSO, no system call): Ipopt's "CPU time" statistics and its
//    max_cpu_time limit become elapsed time, as Ipopt's own CpuTime() (clock()) is on Windows;
//  * SysTime() returns 0, as Ipopt's own does on Windows.
// Ipopt's results do not depend on either; only its timing printout and max_cpu_time do.
#include <cstdint>

namespace adaptive_locomanip {

// How often Ipopt (or anyone) has called the CpuTime()/SysTime() defined here, process-wide. A test
// checks that a solve raises it, i.e. that Ipopt's calls reach these definitions.
std::uint64_t ipoptClockReads();

}  // namespace adaptive_locomanip
