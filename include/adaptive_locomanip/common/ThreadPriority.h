#pragma once
// Real-time scheduling for a 1 kHz loop's thread, where the system allows it: SCHED_FIFO at `priority`
// (1..99) for the calling thread only. Needs CAP_SYS_NICE (root, or an rtprio limit); without it the
// thread keeps its normal scheduling and the reason comes back, so callers run either way. Threads
// created afterwards by this thread inherit the policy: call it once the thread has started its helpers.
#include <string>

namespace adaptive_locomanip {

// Returns true on success; else false and *why (strerror of the failure).
bool setRealtimePriority(int priority, std::string* why);

}  // namespace adaptive_locomanip
