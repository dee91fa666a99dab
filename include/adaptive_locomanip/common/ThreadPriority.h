#pragma once
// Real-time scheduling for a 1 kHz loop's thread, where the system allows it: SCHED_FIFO at `priority`
// (1..99) for the calling thread only. Needs CAP_SYS_NICE (root, or an rtprio limit); without it the
// thread keeps its normal scheduling and the reason comes back, so callers run either way. Threads
// created afterwards by this thread inherit the policy: call it once the thread has started its helpers.
// Also the loop's two other real-time needs: its memory locked (no page fault in a tick) and a wake-up at
// an absolute deadline.
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace adaptive_locomanip {

// Returns true on success; else false and *why (strerror of the failure).
bool setRealtimePriority(int priority, std::string* why);

// One thread of this process as the scheduler sees it.
struct ThreadScheduling {
  pid_t tid = 0;
  int policy = 0;    // SCHED_OTHER, SCHED_FIFO, ... (SCHED_RESET_ON_FORK masked off)
  int priority = 0;  // its sched_priority: 1..99 under SCHED_FIFO / SCHED_RR, 0 under the normal policies
};

// SCHED_FIFO, SCHED_RR and SCHED_DEADLINE; not SCHED_OTHER, SCHED_BATCH, SCHED_IDLE.
bool isRealtimePolicy(int policy);

// Every thread of the process from `task_dir` (/proc/self/task: one directory per thread id), each with its
// policy and priority; a thread that exits while the list is made is left out. Linux only.
std::vector<ThreadScheduling> listThreads(const std::string& task_dir = "/proc/self/task");

// A thread's name (/proc/self/task/<tid>/comm), "?" once it has exited.
std::string threadName(pid_t tid);

// What raiseNormalThreads did.
struct ThreadRaise {
  int raised = 0;     // threads moved to SCHED_FIFO `priority`
  int realtime = 0;   // threads left alone: already real time (their owner chose their priority)
  int refused = 0;    // threads the system did not let be raised (they keep their normal scheduling)
  std::string names;  // the raised threads, "name(tid) ...", for a log line
  std::string why;    // strerror of the first refusal
};

// Every thread of this process that is not real time (roscpp's internal threads, spinners, worker pools) to
// SCHED_FIFO `priority` (1..99), so that one holding a lock or queue a real-time loop needs cannot be kept
// off the CPU by normal processes; threads already real time keep their policy and priority. Threads
// created later are not covered (call it again): they inherit their creator's scheduling.
ThreadRaise raiseNormalThreads(int priority);

// mlockall(MCL_CURRENT | MCL_FUTURE) for the whole process: the pages it has and every one it maps later
// stay in RAM. Needs CAP_IPC_LOCK or an RLIMIT_MEMLOCK above the process' size; false and *why otherwise
// (the process runs on, pageable).
bool lockProcessMemory(std::string* why);

// Sleeps until `deadline` on CLOCK_MONOTONIC (steady_clock's clock here) with an absolute deadline
// (clock_nanosleep TIMER_ABSTIME): no drift from the time between reading the clock and going to sleep,
// resumed after a signal. std::this_thread::sleep_until sleeps for a relative duration instead.
void sleepUntil(std::chrono::steady_clock::time_point deadline);

}  // namespace adaptive_locomanip
