// LogHistogram: percentiles within the stated relative precision of the sorted-samples answer, fixed
// memory (no allocation in add), and its edge cases by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "adaptive_locomanip/common/LogHistogram.h"

#include "MallocCounter.h"

using namespace adaptive_locomanip;

TEST(LogHistogram, EmptyIsZero) {
  LogHistogram h(1e-3, 1e3, 0.01);
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.percentile(0.5), 0.0);
  EXPECT_EQ(h.max(), 0.0);
  EXPECT_EQ(h.mean(), 0.0);
}

TEST(LogHistogram, ASingleValueIsItsOwnEveryPercentileWithinHalfABin) {
  LogHistogram h(1e-3, 1e3, 0.01);
  h.add(2.0);
  for (double q : {0.0, 0.5, 0.99, 1.0}) EXPECT_NEAR(h.percentile(q), 2.0, 2.0 * 0.005) << q;
  EXPECT_EQ(h.max(), 2.0);  // exact, not binned
  EXPECT_EQ(h.mean(), 2.0);
}

TEST(LogHistogram, PercentilesMatchSortedSamplesToTheResolution) {
  std::mt19937 rng(7);
  std::lognormal_distribution<double> dist(0.0, 0.6);  // solve times: ~1 ms with a long tail
  std::vector<double> v;
  LogHistogram h(1e-3, 1e4, 0.01);
  for (int i = 0; i < 20000; ++i) {
    v.push_back(dist(rng));
    h.add(v.back());
  }
  std::sort(v.begin(), v.end());
  for (double q : {0.1, 0.5, 0.9, 0.99}) {
    const double exact = v[static_cast<std::size_t>(std::floor(q * (v.size() - 1)))];
    EXPECT_NEAR(h.percentile(q), exact, exact * 0.0051) << q;
  }
  EXPECT_EQ(h.max(), v.back());
  EXPECT_EQ(h.count(), v.size());
}

TEST(LogHistogram, OutOfRangeValuesLandInTheEndBins) {
  LogHistogram h(1.0, 10.0, 0.1);
  h.add(0.01);   // below min: first bin
  h.add(500.0);  // above max: last bin, the exact max kept
  EXPECT_NEAR(h.percentile(0.0), std::exp(0.5 * std::log1p(0.1)), 1e-12);  // centre of bin 0 above min = 1
  EXPECT_EQ(h.percentile(1.0), 500.0);
  h.add(std::nan(""));  // ignored, not counted
  EXPECT_EQ(h.count(), 2u);
  h.clear();
  EXPECT_EQ(h.count(), 0u);
}

TEST(LogHistogram, AddNeverAllocates) {
  LogHistogram h(1e-3, 1e4, 0.01);
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 100000; ++i) h.add(0.5 + 1e-4 * i);
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
  EXPECT_EQ(h.count(), 100000u);
}

TEST(LogHistogram, RefusesABadRange) {
  EXPECT_THROW(LogHistogram(0.0, 1.0, 0.01), std::invalid_argument);
  EXPECT_THROW(LogHistogram(1.0, 1.0, 0.01), std::invalid_argument);
  EXPECT_THROW(LogHistogram(1.0, 2.0, 0.0), std::invalid_argument);
}
