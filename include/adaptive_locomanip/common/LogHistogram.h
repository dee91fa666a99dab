#pragma once
// Fixed-memory histogram of positive durations with log-spaced bins: percentiles to a known relative
// precision without keeping every sample, so statistics recorded inside a control loop never grow or
// allocate however long the robot runs. Values below `min` count in the first bin, above `max` in the last
// (the exact maximum is kept separately).
#include <cstdint>
#include <vector>

namespace adaptive_locomanip {

class LogHistogram {
 public:
  // Bins of relative width `resolution` (0.01 = 1 %) covering [min, max]; all memory is allocated here.
  LogHistogram(double min, double max, double resolution);

  void add(double value);  // no allocation
  void clear();

  std::uint64_t count() const { return count_; }
  double mean() const { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }
  double max() const { return count_ ? max_ : 0.0; }
  // The q-quantile (0..1) as the geometric centre of its bin: within resolution / 2 of a sample's value
  // (clamped to the exact maximum); 0 when empty.
  double percentile(double q) const;

 private:
  double log_min_;
  double log_step_;
  std::vector<std::uint64_t> bins_;
  std::uint64_t count_ = 0;
  double sum_ = 0.0;
  double max_ = 0.0;
};

}  // namespace adaptive_locomanip
