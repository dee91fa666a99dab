#include "adaptive_locomanip/common/ThreadPriority.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <dirent.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace adaptive_locomanip {

bool setRealtimePriority(int priority, std::string* why) {
  sched_param param{};
  param.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (err == 0) return true;
  if (why) *why = std::strerror(err);
  return false;
}

bool isRealtimePolicy(int policy) {
#ifdef SCHED_DEADLINE
  if (policy == SCHED_DEADLINE) return true;
#endif
  return policy == SCHED_FIFO || policy == SCHED_RR;
}

std::vector<ThreadScheduling> listThreads(const std::string& task_dir) {
  std::vector<ThreadScheduling> threads;
  DIR* dir = opendir(task_dir.c_str());
  if (dir == nullptr) return threads;
  while (const dirent* entry = readdir(dir)) {
    char* end = nullptr;
    const long tid = std::strtol(entry->d_name, &end, 10);
    if (end == entry->d_name || *end != '\0' || tid <= 0) continue;  // ".", ".."
    ThreadScheduling t;
    t.tid = static_cast<pid_t>(tid);
    // Linux: a thread id names the thread itself here (not its process).
    const int policy = sched_getscheduler(t.tid);
    sched_param param{};
    if (policy < 0 || sched_getparam(t.tid, &param) != 0) continue;  // exited meanwhile
#ifdef SCHED_RESET_ON_FORK
    t.policy = policy & ~SCHED_RESET_ON_FORK;
#else
    t.policy = policy;
#endif
    t.priority = param.sched_priority;
    threads.push_back(t);
  }
  closedir(dir);
  return threads;
}

std::string threadName(pid_t tid) {
  std::ifstream comm("/proc/self/task/" + std::to_string(tid) + "/comm");
  std::string name;
  if (!std::getline(comm, name) || name.empty()) return "?";
  return name;
}

ThreadRaise raiseNormalThreads(int priority) {
  ThreadRaise r;
  sched_param param{};
  param.sched_priority = priority;
  for (const ThreadScheduling& t : listThreads()) {
    if (isRealtimePolicy(t.policy)) {
      ++r.realtime;
      continue;
    }
    if (sched_setscheduler(t.tid, SCHED_FIFO, &param) == 0) {
      ++r.raised;
      r.names += (r.names.empty() ? "" : " ") + threadName(t.tid) + "(" + std::to_string(t.tid) + ")";
    } else if (errno != ESRCH) {  // ESRCH: it exited meanwhile
      if (r.refused++ == 0) r.why = std::strerror(errno);
    }
  }
  return r;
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
