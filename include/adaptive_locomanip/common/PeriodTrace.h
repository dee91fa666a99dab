#pragma once
// Where a real-time loop's worst period went: the wall time of each named step of one period, the thread's own
// CPU time over it and its context switches (voluntary: it blocked, e.g. on a lock or I/O; involuntary: it was
// preempted or not scheduled), kept for the worst period seen. Told apart, a loop that blocked on something
// slower and a machine that did not run it need different fixes. ROS-free; used by one thread.
#include <array>
#include <chrono>
#include <string>

namespace adaptive_locomanip {

class PeriodTrace {
 public:
  static constexpr int kMaxSteps = 10;
  using Clock = std::chrono::steady_clock;

  // At the top of a period: ends the previous trace (keeps it if it is the worst so far), starts a new one.
  void begin();
  // After the named step (a string literal: kept by pointer).
  void mark(const char* step);
  // Right after the sleep to `deadline`: the step "sleep" and how late the wake-up was.
  void woke(Clock::time_point deadline);
  double worstMs() const { return worst_.total_ms; }
  // "period 101.3 ms (woken 0.0 ms late; callbacks 0.01, gate 0.00, ..., sleep 100.2); thread CPU 0.25 ms,
  // 1 voluntary / 0 involuntary context switches"; empty before any period ended.
  std::string describeWorst() const;

 private:
  void end();
  struct Trace {
    double total_ms = 0.0, wake_late_ms = 0.0, cpu_ms = 0.0;
    long voluntary = 0, involuntary = 0;
    int steps = 0;
    std::array<const char*, kMaxSteps> name{};
    std::array<double, kMaxSteps> ms{};
  };
  static double threadCpuMs();
  static void switches(long* voluntary, long* involuntary);
  Trace cur_, worst_;
  Clock::time_point start_, last_;
  double cpu_start_ = 0.0;
  long vol_start_ = 0, invol_start_ = 0;
  bool open_ = false;
};

}  // namespace adaptive_locomanip
