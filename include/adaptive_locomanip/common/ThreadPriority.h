#pragma once
// Real-time scheduling for a 1 kHz loop's thread, where the system allows it: SCHED_FIFO at `priority`
// (1..99) for the calling thread only. Needs CAP_SYS_NICE (root, or an rtprio limit); without it the
// thread keeps its normal scheduling and the reason comes back, so callers run either way. Threads
// created afterwards by this thread inherit the policy: call it once the thread has started its helpers.
// Also the loop's two other real-time needs: its memory locked (no page fault in a tick) and a wake-up at
// an absolute deadline.
#include <chrono>
#include <string>

namespace adaptive_locomanip {

// Returns true on success; else false and *why (strerror of the failure).
bool setRealtimePriority(int priority, std::string* why);

// mlockall(MCL_CURRENT | MCL_FUTURE) for the whole process: the pages it has and every one it maps later
// stay in RAM. Needs CAP_IPC_LOCK or an RLIMIT_MEMLOCK above the process' size; false and *why otherwise
// (the process runs on, pageable).
bool lockProcessMemory(std::string* why);

// Sleeps until `deadline` on CLOCK_MONOTONIC (steady_clock's clock here) with an absolute deadline
// (clock_nanosleep TIMER_ABSTIME): no drift from the time between reading the clock and going to sleep,
// resumed after a signal. std::this_thread::sleep_until sleeps for a relative duration instead.
void sleepUntil(std::chrono::steady_clock::time_point deadline);

}  // namespace adaptive_locomanip
