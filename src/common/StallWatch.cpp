#include "adaptive_locomanip/common/StallWatch.h"

#include <fcntl.h>
#include <sched.h>
#include <sys/syscall.h>
#include <sys/uio.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "adaptive_locomanip/common/ThreadPriority.h"

namespace adaptive_locomanip {

namespace {

using Clock = std::chrono::steady_clock;

// glibc's pthread_mutex_t begins {int __lock; unsigned __count; int __owner; ...}: the owner's thread id
// sits 8 bytes after the futex word a mutex waiter sleeps on.
constexpr long kMutexOwnerOffset = 8;

// Reads a /proc file into buf (NUL-terminated, newlines as spaces); 0 when it cannot be read.
int readProc(const char* path, char* buf, int size) {
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  const ssize_t n = ::read(fd, buf, static_cast<std::size_t>(size - 1));
  ::close(fd);
  if (n <= 0) {
    buf[0] = '\0';
    return 0;
  }
  buf[n] = '\0';
  for (ssize_t i = 0; i < n; ++i) {
    if (buf[i] == '\n') buf[i] = ' ';
  }
  return static_cast<int>(n);
}

// From /proc/self/task/<tid>/stat: the state letter, the name and the scheduling policy.
struct TaskStat {
  char state = '?';
  char name[32] = "?";
  int policy = -1;
};

TaskStat taskStat(pid_t tid) {
  TaskStat t;
  char path[64], buf[1024];
  std::snprintf(path, sizeof path, "/proc/self/task/%d/stat", static_cast<int>(tid));
  if (readProc(path, buf, sizeof buf) == 0) return t;
  const char* open = std::strchr(buf, '(');
  const char* close = std::strrchr(buf, ')');
  if (open == nullptr || close == nullptr || close < open) return t;
  std::snprintf(t.name, sizeof t.name, "%.*s", static_cast<int>(close - open - 1), open + 1);
  const char* p = close + 1;
  // Field 3 (state) is the first after the name; field 41 (policy) the 39th.
  for (int field = 3; *p != '\0'; ++field) {
    while (*p == ' ') ++p;
    if (field == 3) t.state = *p;
    if (field == 41) {
      t.policy = std::atoi(p);
      break;
    }
    while (*p != '\0' && *p != ' ') ++p;
  }
  return t;
}

const char* policyName(int policy) {
  switch (policy) {
    case SCHED_OTHER: return "normal";
    case SCHED_FIFO: return "FIFO";
    case SCHED_RR: return "RR";
    case SCHED_BATCH: return "batch";
    case SCHED_IDLE: return "idle";
    default: return "?";
  }
}

// The int at `addr` in this process, without faulting on an address that is not mapped.
bool readSelf(unsigned long addr, int* value) {
  iovec local{value, sizeof *value};
  iovec remote{reinterpret_cast<void*>(addr), sizeof *value};
  return ::process_vm_readv(::getpid(), &local, 1, &remote, 1, 0) == static_cast<ssize_t>(sizeof *value);
}

}  // namespace

StallWatch::StallWatch(double threshold_s, double poll_s, int priority, Report report)
    : threshold_ms_(threshold_s * 1e3),
      poll_s_(poll_s),
      priority_(priority),
      report_(std::move(report)),
      tid_(static_cast<pid_t>(::syscall(SYS_gettid))) {
  if (!(threshold_s > 0.0)) throw std::invalid_argument("StallWatch: threshold must be positive");
  if (!(poll_s > 0.0 && poll_s < threshold_s)) throw std::invalid_argument("StallWatch: poll period must be in (0, threshold)");
  if (priority < 0 || priority > 99) throw std::invalid_argument("StallWatch: priority must be in [0, 99]");
  if (!report_) throw std::invalid_argument("StallWatch: report callback missing");
  thread_ = std::thread([this] { run(); });
}

StallWatch::~StallWatch() {
  stop_ = true;
  thread_.join();
}

void StallWatch::run() {
  if (priority_ > 0) {
    std::string why;
    if (!setRealtimePriority(priority_, &why)) priority_refused_ = true;
  }
  const auto poll = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(poll_s_));
  long last = progress_.load(std::memory_order_relaxed);
  Clock::time_point since = Clock::now();
  Clock::time_point polled = since;
  bool stalled = false;
  while (!stop_) {
    std::this_thread::sleep_for(poll);
    const long p = progress_.load(std::memory_order_relaxed);
    const Clock::time_point now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - since).count();
    // This thread itself not run for a threshold: a stall of the watched thread meanwhile would go unseen
    // (it may have made its progress before this thread ran again), so that is reported on its own.
    const double gap_ms = std::chrono::duration<double, std::milli>(now - polled).count();
    polled = now;
    if (gap_ms >= threshold_ms_ && !stalled) {
      std::ostringstream os;
      os.setf(std::ios::fixed);
      os.precision(1);
      os << "the watcher itself was not run for " << gap_ms << " ms (its thread"
         << (priority_ > 0 && !priority_refused_ ? " at SCHED_FIFO " + std::to_string(priority_) : std::string())
         << " not scheduled: the machine, or its CPU); thread " << tid_
         << (p != last ? " made progress meanwhile" : " made none meanwhile");
      report_(os.str());
    }
    if (p != last) {
      has_pending_ = false;  // the last sample may have caught the wake-up
      if (stalled) {
        if (ms > worst_ms_.load()) worst_ms_.store(ms);
        report_(describe(ms));
        stalls_.fetch_add(1);  // after the report: who sees the count sees the report
        stalled = false;
      }
      last = p;
      since = now;
      continue;
    }
    if (ms < threshold_ms_) continue;
    if (!stalled) {
      stalled = true;
      n_segments_ = segments_dropped_ = 0;
      n_samples_ = 0;
      any_idle_ = any_busy_ = false;
      has_pending_ = false;
    }
    commitPending();
    sample(ms);
  }
}

// One sample of the watched thread, appended unless it says what the previous one said (then the previous
// one's time range grows). Fixed buffers only.
void StallWatch::sample(double stalled_ms) {
  const TaskStat self = taskStat(tid_);
  char path[64], sc[256], wchan[64], what[sizeof(Segment::what)];
  std::snprintf(path, sizeof path, "/proc/self/task/%d/syscall", static_cast<int>(tid_));
  readProc(path, sc, sizeof sc);
  std::snprintf(path, sizeof path, "/proc/self/task/%d/wchan", static_cast<int>(tid_));
  readProc(path, wchan, sizeof wchan);
  long nr = -1;
  unsigned long addr = 0;
  const bool in_syscall = std::sscanf(sc, "%ld %lx", &nr, &addr) >= 1 && nr >= 0;
  const bool idle = in_syscall && nr == SYS_futex && addr >= queue_begin_.load() && addr < queue_end_.load();
  int len = std::snprintf(what, sizeof what, "%s %c", idle ? "waiting for work" : "in its work", self.state);
  if (in_syscall) {
    if (idle) {
      // asleep on its own queue: nothing more to say
    } else if (nr == SYS_futex) {
      len += std::snprintf(what + len, sizeof what - len, " futex 0x%lx", addr);
      int owner = 0;
      if (readSelf(addr + kMutexOwnerOffset, &owner) && owner > 0 && owner != tid_) {
        char owner_path[64];
        std::snprintf(owner_path, sizeof owner_path, "/proc/self/task/%d", owner);
        if (::access(owner_path, F_OK) == 0) {
          const TaskStat o = taskStat(owner);
          len += std::snprintf(what + len, sizeof what - len, " held by thread %d (%s, %c, %s)", owner, o.name,
                               o.state, policyName(o.policy));
        }
      }
    } else {
      len += std::snprintf(what + len, sizeof what - len, " syscall %ld", nr);
    }
  }
  if (wchan[0] != '\0' && std::strcmp(wchan, "0") != 0 && len < static_cast<int>(sizeof what)) {
    std::snprintf(what + len, sizeof what - len, " in %s", wchan);
  }
  pending_.from_ms = pending_.to_ms = static_cast<int>(stalled_ms);
  std::snprintf(pending_.what, sizeof pending_.what, "%s", what);
  pending_idle_ = idle;
  has_pending_ = true;
}

void StallWatch::commitPending() {
  if (!has_pending_) return;
  has_pending_ = false;
  ++n_samples_;
  (pending_idle_ ? any_idle_ : any_busy_) = true;
  // Same as the last entry: only its end time moves; else a new entry while there is room.
  if (n_segments_ > 0 && std::strcmp(segments_[n_segments_ - 1].what, pending_.what) == 0) {
    segments_[n_segments_ - 1].to_ms = pending_.to_ms;
    return;
  }
  if (n_segments_ == static_cast<int>(segments_.size())) {
    ++segments_dropped_;
    return;
  }
  segments_[n_segments_++] = pending_;
}

std::string StallWatch::describe(double stalled_ms) const {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << "thread " << tid_ << " made no progress for " << stalled_ms << " ms ("
     << (n_samples_ == 0 ? "ended before a second look: not sampled"
         : any_busy_ ? (any_idle_ ? "partly in its work, partly waiting for work" : "in its work")
                     : "waiting for work: no input came")
     << "); " << n_samples_ << " samples:";
  for (int i = 0; i < n_segments_; ++i) {
    const Segment& seg = segments_[i];
    os << " [" << seg.from_ms;
    if (seg.to_ms != seg.from_ms) os << "-" << seg.to_ms;
    os << " ms: " << seg.what << "]";
  }
  if (segments_dropped_ > 0) os << " (+" << segments_dropped_ << " more)";
  return os.str();
}

}  // namespace adaptive_locomanip
