// PeriodHistogram: quantiles of hand-made samples, overflow, clear.
#include <gtest/gtest.h>

#include <stdexcept>

#include "adaptive_locomanip/common/PeriodHistogram.h"

namespace adaptive_locomanip {
namespace {

TEST(PeriodHistogramTest, QuantilesAreUpperBinEdges) {
  PeriodHistogram h(1.0, 200.0);
  EXPECT_EQ(h.quantile(0.99), 0.0);
  for (int i = 0; i < 100; ++i) h.record(i + 0.5);  // one sample in each bin 0..99
  EXPECT_EQ(h.count(), 100);
  EXPECT_DOUBLE_EQ(h.quantile(0.99), 99.0);  // the 99th sample, 98.5, in bin [98, 99)
  EXPECT_DOUBLE_EQ(h.quantile(0.5), 50.0);   // the 50th, 49.5
  EXPECT_DOUBLE_EQ(h.quantile(0.0), 1.0);    // the first sample's bin
  EXPECT_DOUBLE_EQ(h.quantile(1.0), 100.0);
  EXPECT_DOUBLE_EQ(h.max(), 99.5);
}

TEST(PeriodHistogramTest, OverflowAndClear) {
  PeriodHistogram h(0.5, 10.0);
  h.record(1.2);
  h.record(-3.0);  // counts as 0
  h.record(500.0);
  EXPECT_DOUBLE_EQ(h.quantile(1.0), 10.0);  // the overflow bin reads as max_ms
  EXPECT_DOUBLE_EQ(h.quantile(0.34), 1.5);  // ceil(0.34 * 3) = the 2nd sample, 1.2, in bin [1.0, 1.5)
  EXPECT_DOUBLE_EQ(h.max(), 500.0);
  h.clear();
  EXPECT_EQ(h.count(), 0);
  EXPECT_EQ(h.quantile(0.5), 0.0);
  EXPECT_THROW(PeriodHistogram(0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace adaptive_locomanip
