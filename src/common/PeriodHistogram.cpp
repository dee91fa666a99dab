#include "adaptive_locomanip/common/PeriodHistogram.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace adaptive_locomanip {

PeriodHistogram::PeriodHistogram(double bin_ms, double max_ms) : bin_ms_(bin_ms) {
  if (!(bin_ms > 0.0) || !(max_ms > bin_ms)) throw std::invalid_argument("PeriodHistogram: need 0 < bin_ms < max_ms");
  bins_.assign(static_cast<std::size_t>(std::ceil(max_ms / bin_ms)) + 1, 0);
}

void PeriodHistogram::record(double ms) {
  const double v = std::max(0.0, ms);
  const std::size_t overflow = bins_.size() - 1;
  const std::size_t i = v >= overflow * bin_ms_ ? overflow : static_cast<std::size_t>(v / bin_ms_);
  ++bins_[i];
  ++count_;
  max_ = std::max(max_, v);
}

double PeriodHistogram::quantile(double q) const {
  if (count_ == 0) return 0.0;
  // The smallest bin whose cumulative count reaches ceil(q * count) (at least the first sample).
  const std::int64_t target = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(q * count_)));
  std::int64_t cumulative = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    cumulative += bins_[i];
    if (cumulative >= target) return std::min((i + 1) * bin_ms_, (bins_.size() - 1) * bin_ms_);
  }
  return (bins_.size() - 1) * bin_ms_;
}

void PeriodHistogram::clear() {
  std::fill(bins_.begin(), bins_.end(), 0);
  count_ = 0;
  max_ = 0.0;
}

}  // namespace adaptive_locomanip
