// StampOffset: the SDK link's stamps on the host's clock (ROS time) = the robot's tick + an offset fixed at
// the robot's first state. Every expected value below is worked out by hand from the inputs (integer ns).
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>

#include "adaptive_locomanip/hardware/StampOffset.h"
#include "adaptive_locomanip/hardware/UnitreeLayout.h"

using namespace adaptive_locomanip;

namespace {
// A host clock reading of 2025-12-22 (1'766'400'000 s since the epoch) and 123'456'789 ns.
constexpr std::int64_t kHostAtFirstState = 1766400000123456789LL;
}  // namespace

TEST(StampOffset, FixedAtTheRobotsFirstStateThenStampsAreTickPlusOffset) {
  StampOffset s;
  EXPECT_FALSE(s.anchored());
  EXPECT_THROW(s.stampNs(0.0), std::logic_error);
  // The link's first reading, before the robot has sent anything: the SDK's empty state, tick 0.
  EXPECT_FALSE(s.observe(0.0, kHostAtFirstState - 2000000));
  EXPECT_FALSE(s.observe(0.0, kHostAtFirstState - 1000000));  // still silent
  // The robot's first state: tick 1234.567891 s, read at kHostAtFirstState.
  EXPECT_TRUE(s.observe(1234.567891, kHostAtFirstState));
  // offset = 1766400000123456789 - 1234567891000 ns
  EXPECT_EQ(s.offsetNs(), 1766398765555565789LL);
  EXPECT_EQ(s.stampNs(1234.567891), kHostAtFirstState);
  // One period (1000 us of the robot's counter) later: exactly 1 ms later on the stamps.
  EXPECT_EQ(s.stampNs(1234.568891), kHostAtFirstState + 1000000);
  // Fixed: a later state read 5 ms late (transport) does not move it.
  EXPECT_TRUE(s.observe(1234.569891, kHostAtFirstState + 2000000 + 5000000));
  EXPECT_EQ(s.offsetNs(), 1766398765555565789LL);
  EXPECT_EQ(s.stampNs(1234.569891), kHostAtFirstState + 2000000);
}

TEST(StampOffset, ARobotAlreadyTalkingAnchorsAtItsNextState) {
  StampOffset s;
  EXPECT_FALSE(s.observe(50.000000, 7000000000LL));  // the first reading is already a state: only recorded
  EXPECT_TRUE(s.observe(50.001000, 7001000000LL));
  EXPECT_EQ(s.offsetNs(), 7001000000LL - 50001000000LL);  // -43'000'000'000: the robot's uptime is longer
  EXPECT_EQ(s.stampNs(50.000000), 7000000000LL);  // that earlier state: 1 ms before the anchor
}

TEST(StampOffset, LagIsTheHostsClockAgainstTheStampsDrift) {
  StampOffset s;
  s.observe(0.0, 0);
  ASSERT_TRUE(s.observe(10.0, kHostAtFirstState));
  // 60 s of host clock later, a robot counter 20 ppm slow has counted 60 * (1 - 20e-6) = 59.9988 s: the stamps
  // are 1.2 ms behind the host's clock.
  EXPECT_EQ(s.lagNs(69.9988, kHostAtFirstState + 60000000000LL), 1200000);
  // 10 ppm fast: 60.0006 s counted, 0.6 ms ahead.
  EXPECT_EQ(s.lagNs(70.0006, kHostAtFirstState + 60000000000LL), -600000);
}

TEST(StampOffset, DifferencesStayExactAcrossTheTickWrap) {
  // LowState.tick wraps at 2^32 us (71.6 min); TickClock unwraps it, the stamps keep 1 ms steps exactly.
  unitree::TickClock clock;
  StampOffset s;
  s.observe(clock.seconds(0u), kHostAtFirstState - 1);  // the empty state
  ASSERT_TRUE(s.observe(clock.seconds(4294967000u), kHostAtFirstState));  // 296 us before the wrap
  const std::int64_t before = s.stampNs(clock.seconds(4294967000u));
  const std::int64_t after = s.stampNs(clock.seconds(704u));  // 2^32 + 704 - 4294967000 = 1000 us later
  EXPECT_EQ(after - before, 1000000);
  EXPECT_EQ(before, kHostAtFirstState);
}

TEST(StampOffset, NanosecondsOfMicrosecondTicksAreExact) {
  // As TickClock computes seconds (count * 1e-6): to the ns for every count checked, up to one day.
  for (std::uint64_t us : {1ULL, 999999ULL, 4294967296ULL, 86399999999ULL, 86400000000ULL}) {
    EXPECT_EQ(StampOffset::toNs(static_cast<double>(us) * unitree::kTickPeriod), static_cast<std::int64_t>(us) * 1000)
        << us << " us";
  }
}
