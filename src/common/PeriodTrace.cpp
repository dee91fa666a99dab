#include "adaptive_locomanip/common/PeriodTrace.h"

#include <sys/resource.h>
#include <time.h>

#include <cstdio>

namespace adaptive_locomanip {

double PeriodTrace::threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

void PeriodTrace::switches(long* voluntary, long* involuntary) {
  rusage ru{};
  getrusage(RUSAGE_THREAD, &ru);
  *voluntary = ru.ru_nvcsw;
  *involuntary = ru.ru_nivcsw;
}

void PeriodTrace::begin() {
  if (open_) end();
  const Clock::time_point now = Clock::now();
  cur_ = Trace{};
  start_ = last_ = now;
  cpu_start_ = threadCpuMs();
  switches(&vol_start_, &invol_start_);
  open_ = true;
}

void PeriodTrace::mark(const char* step) {
  if (!open_ || cur_.steps >= kMaxSteps) return;
  const Clock::time_point now = Clock::now();
  cur_.name[cur_.steps] = step;
  cur_.ms[cur_.steps] = std::chrono::duration<double, std::milli>(now - last_).count();
  ++cur_.steps;
  last_ = now;
}

void PeriodTrace::woke(Clock::time_point deadline) {
  mark("sleep");
  cur_.wake_late_ms = std::chrono::duration<double, std::milli>(last_ - deadline).count();
}

void PeriodTrace::end() {
  if (!open_) return;
  open_ = false;
  cur_.total_ms = std::chrono::duration<double, std::milli>(last_ - start_).count();
  cur_.cpu_ms = threadCpuMs() - cpu_start_;
  long v = 0, i = 0;
  switches(&v, &i);
  cur_.voluntary = v - vol_start_;
  cur_.involuntary = i - invol_start_;
  if (cur_.total_ms > worst_.total_ms) worst_ = cur_;
}

std::string PeriodTrace::describeWorst() const {
  if (worst_.steps == 0) return "";
  char buf[96];
  std::snprintf(buf, sizeof(buf), "period %.3f ms (woken %.3f ms late;", worst_.total_ms, worst_.wake_late_ms);
  std::string s = buf;
  for (int k = 0; k < worst_.steps; ++k) {
    std::snprintf(buf, sizeof(buf), "%s %s %.3f", k == 0 ? "" : ",", worst_.name[k], worst_.ms[k]);
    s += buf;
  }
  std::snprintf(buf, sizeof(buf), "); thread CPU %.3f ms, %ld voluntary / %ld involuntary context switches",
                worst_.cpu_ms, worst_.voluntary, worst_.involuntary);
  return s + buf;
}

}  // namespace adaptive_locomanip
