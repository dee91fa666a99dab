// PeriodTrace: the worst period is kept with its steps in order; a blocking step shows as a voluntary
// context switch with little thread CPU, a busy one as thread CPU. No timing thresholds: only orders
// (the slept period is the worst, its sleep step the longest) and counts.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "adaptive_locomanip/common/PeriodTrace.h"

namespace adaptive_locomanip {
namespace {

TEST(PeriodTrace, NothingBeforeTheFirstPeriodEnds) {
  PeriodTrace t;
  EXPECT_EQ(t.describeWorst(), "");
  t.begin();
  t.mark("work");
  EXPECT_EQ(t.describeWorst(), "");  // the period is still open
}

TEST(PeriodTrace, KeepsTheWorstPeriodWithItsStepsAndItsBlocking) {
  PeriodTrace t;
  t.begin();  // a short period
  t.mark("work");
  t.woke(PeriodTrace::Clock::now());
  t.begin();  // a period that blocks in "wait" (a sleep: a voluntary context switch, no CPU)
  t.mark("work");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  t.mark("wait");
  t.woke(PeriodTrace::Clock::now());
  t.begin();  // ends it
  t.mark("work");
  t.woke(PeriodTrace::Clock::now());
  t.begin();
  const std::string d = t.describeWorst();
  EXPECT_GE(t.worstMs(), 20.0) << d;
  EXPECT_NE(d.find("work"), std::string::npos) << d;
  EXPECT_LT(d.find("work"), d.find("wait")) << d;
  EXPECT_LT(d.find("wait"), d.find("sleep")) << d;
  EXPECT_EQ(d.find("ms, 0 voluntary"), std::string::npos) << d;  // at least one voluntary switch (the sleep)
}

}  // namespace
}  // namespace adaptive_locomanip
