#include "adaptive_locomanip/common/LogHistogram.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace adaptive_locomanip {

LogHistogram::LogHistogram(double min, double max, double resolution)
    : log_min_(std::log(min)), log_step_(std::log1p(resolution)) {
  if (!(min > 0.0) || !(max > min) || !(resolution > 0.0)) {
    throw std::invalid_argument("LogHistogram: needs 0 < min < max and resolution > 0");
  }
  bins_.assign(static_cast<std::size_t>(std::ceil((std::log(max) - log_min_) / log_step_)) + 1, 0);
}

void LogHistogram::add(double value) {
  if (!std::isfinite(value)) return;
  const double x = (value > 0.0) ? (std::log(value) - log_min_) / log_step_ : 0.0;
  const auto last = static_cast<double>(bins_.size() - 1);
  ++bins_[static_cast<std::size_t>(std::clamp(x, 0.0, last))];
  max_ = count_ ? std::max(max_, value) : value;
  ++count_;
  sum_ += value;
}

void LogHistogram::clear() {
  std::fill(bins_.begin(), bins_.end(), 0);
  count_ = 0;
  sum_ = 0.0;
  max_ = 0.0;
}

double LogHistogram::percentile(double q) const {
  if (count_ == 0) return 0.0;
  // The same rank convention as sorting the samples and taking element floor(q (n - 1)).
  const auto rank = static_cast<std::uint64_t>(std::floor(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_ - 1)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen > rank) {
      if (i + 1 == bins_.size()) return max_;  // the overflow bin: only the maximum is known
      return std::min(max_, std::exp(log_min_ + (static_cast<double>(i) + 0.5) * log_step_));
    }
  }
  return max_;
}

}  // namespace adaptive_locomanip
