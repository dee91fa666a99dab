#pragma once
// Why a real-time thread stopped making progress. A watcher thread (SCHED_FIFO above the watched thread,
// where the system allows it) looks every poll period whether the watched thread has called tick(); once it
// has not for `threshold`, it samples the watched thread's kernel state each poll period (from
// /proc/self/task/<tid>/: stat, syscall, wchan) until it ticks again, and then reports one line: how long,
// whether the thread was waiting for work (asleep on its work queue, setWorkQueue: no input came, the stall
// is upstream) or inside its work, and what it was doing there:
//   R  running or runnable: computing, or not run (the machine, or a thread of higher or equal priority);
//   S  sleeping: with the system call, the futex word's address, and when that futex is a mutex held by a
//      thread of this process its owner (thread id, name, state, scheduling policy) — a lock shared with a
//      thread of normal scheduling that is itself not run is the priority inversion a real-time loop must
//      not have;
//   D  uninterruptible: I/O, or the kernel's memory map lock (page faults).
// When the watcher itself was not run for `threshold` (its CPU or the whole machine stopped), a stall of the
// watched thread in that time could pass unseen: that is reported on its own, with whether the watched thread
// made progress meanwhile. The watched thread only increments an atomic; the samples go into a fixed buffer, so nothing allocates
// while a stall is traced. The report callback runs on the watcher thread once the stall is over. Linux only.
#include <sys/types.h>

#include <array>
#include <cstddef>
#include <atomic>
#include <functional>
#include <string>
#include <thread>

namespace adaptive_locomanip {

class StallWatch {
 public:
  using Report = std::function<void(const std::string& line)>;
  // Watches the calling thread. threshold_s > 0, 0 < poll_s < threshold_s; priority: the watcher's
  // SCHED_FIFO priority (0: normal scheduling; refused: normal scheduling, see priorityRefused()).
  // Throws std::invalid_argument naming the bad argument.
  StallWatch(double threshold_s, double poll_s, int priority, Report report);
  ~StallWatch();  // joins the watcher
  StallWatch(const StallWatch&) = delete;
  StallWatch& operator=(const StallWatch&) = delete;

  // From the watched thread: one unit of work done.
  void tick() { progress_.fetch_add(1, std::memory_order_relaxed); }
  // A futex wait inside this object (e.g. the thread's callback queue, whose condition it waits on for work)
  // counts as waiting for work: no input came. Call before the stalls to be told apart.
  void setWorkQueue(const void* object, std::size_t size) {
    queue_begin_ = reinterpret_cast<unsigned long>(object);
    queue_end_ = queue_begin_ + size;
  }

  long stalls() const { return stalls_.load(); }
  double worstMs() const { return worst_ms_.load(); }
  bool priorityRefused() const { return priority_refused_.load(); }

 private:
  void run();
  void sample(double stalled_ms);
  void commitPending();
  std::string describe(double stalled_ms) const;

  const double threshold_ms_, poll_s_;
  const int priority_;
  const Report report_;
  const pid_t tid_;
  std::atomic<long> progress_{0};
  std::atomic<unsigned long> queue_begin_{0}, queue_end_{0};
  std::atomic<bool> stop_{false};
  std::atomic<bool> priority_refused_{false};
  std::atomic<long> stalls_{0};
  std::atomic<double> worst_ms_{0.0};
  // The current stall's samples (the watcher's own), consecutive equal ones merged into one time range.
  struct Segment {
    int from_ms = 0, to_ms = 0;
    char what[224] = {};
  };
  std::array<Segment, 12> segments_{};
  int n_segments_ = 0, segments_dropped_ = 0;
  int n_samples_ = 0;
  bool any_idle_ = false, any_busy_ = false;
  // The newest sample counts only once the next poll still sees no progress: taken as the thread woke, it
  // would show the wake-up (state R or S outside any wait), not the stall.
  Segment pending_{};
  bool pending_idle_ = false, has_pending_ = false;
  std::thread thread_;
};

}  // namespace adaptive_locomanip
