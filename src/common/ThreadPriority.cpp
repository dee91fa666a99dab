#include "adaptive_locomanip/common/ThreadPriority.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace adaptive_locomanip {

bool setRealtimePriority(int priority, std::string* why) {
  sched_param param{};
  param.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (err == 0) return true;
  if (why) *why = std::strerror(err);
  return false;
}

bool lockProcessMemory(std::string* why) {
  // With a finite limit MCL_FUTURE would make later allocations fail once the process outgrows it: only
  // with no limit (or as root, which the limit does not bind).
  rlimit limit{};
  if (geteuid() != 0 && (getrlimit(RLIMIT_MEMLOCK, &limit) != 0 || limit.rlim_cur != RLIM_INFINITY)) {
    if (why) *why = "RLIMIT_MEMLOCK is " + std::to_string(limit.rlim_cur / 1024) + " kB, not unlimited (ulimit -l)";
    return false;
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return true;
  if (why) *why = std::strerror(errno);
  return false;
}

void sleepUntil(std::chrono::steady_clock::time_point deadline) {
  static_assert(std::chrono::steady_clock::is_steady, "steady_clock is CLOCK_MONOTONIC");
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline.time_since_epoch()).count();
  timespec ts;
  ts.tv_sec = static_cast<time_t>(ns / 1000000000);
  ts.tv_nsec = static_cast<long>(ns % 1000000000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace adaptive_locomanip
