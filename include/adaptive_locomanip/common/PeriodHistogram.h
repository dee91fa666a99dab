#pragma once
// Wall-clock periods of a real-time loop in a fixed-size histogram: recording never allocates, so it may
// run inside the loop for hours. Bins of `bin_ms` from 0 to `max_ms`; longer periods count in an overflow
// bin (their quantile reads as max_ms) and in max().
#include <cstdint>
#include <vector>

namespace adaptive_locomanip {

class PeriodHistogram {
 public:
  PeriodHistogram(double bin_ms, double max_ms);
  void record(double ms);
  // The upper edge of the bin holding the q-quantile (q in [0, 1]); 0 with nothing recorded.
  double quantile(double q) const;
  std::int64_t count() const { return count_; }
  double max() const { return max_; }
  void clear();

 private:
  double bin_ms_;
  std::vector<std::int64_t> bins_;  // the last one: overflow
  std::int64_t count_ = 0;
  double max_ = 0.0;
};

}  // namespace adaptive_locomanip
