// HandOffPublisher with a recording publisher in place of a ros::Publisher (no master needed). Blocking
// the publisher thread inside its first publish fills the ring for certain, so the spill path is taken
// without any timing assumption: order and completeness are asserted, never a duration.
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <vector>

#include "adaptive_locomanip/ros/HandOffPublisher.h"

namespace adaptive_locomanip {
namespace ros_nodes {
namespace {

constexpr double kPollPeriod = 1e-3;  // s, as the bridge's (its 1 kHz period)

// Records what it is asked to publish; with `hold` set its publish waits until release().
class RecordingPublisher {
 public:
  explicit RecordingPublisher(bool hold) : held_(hold) {}
  void publish(const int& m) const {
    std::unique_lock<std::mutex> lock(mutex_);
    entered_ = true;
    entered_cv_.notify_all();
    cv_.wait(lock, [this] { return !held_; });
    got_.push_back(m);
  }
  void waitUntilEntered() const {
    std::unique_lock<std::mutex> lock(mutex_);
    entered_cv_.wait(lock, [this] { return entered_; });
  }
  void release() {
    std::lock_guard<std::mutex> lock(mutex_);
    held_ = false;
    cv_.notify_all();
  }
  std::vector<int> got() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return got_;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_, entered_cv_;
  mutable bool entered_ = false;
  bool held_;
  mutable std::vector<int> got_;
};

std::vector<int> upTo(int n) {
  std::vector<int> v(n);
  for (int i = 0; i < n; ++i) v[i] = i;
  return v;
}

// The publisher thread blocked in its first publish (as in a roscpp lock): a ring of 8 takes 8 more and the
// other 991 of 1000 spill, the loop never waits; once it is released, flush() returns with all 1000
// published in the order pushed.
TEST(HandOffPublisher, SpillsPastAFullRingAndFlushKeepsOrderAndLosesNothing) {
  RecordingPublisher pub(true);
  HandOffPublisher handoff(8, kPollPeriod, 0);
  handoff.push(pub, 0);
  pub.waitUntilEntered();
  for (int i = 1; i < 1000; ++i) handoff.push(pub, i);
  EXPECT_EQ(handoff.spilled(), 1000 - 1 - 8);
  pub.release();
  handoff.flush();
  EXPECT_EQ(pub.got(), upTo(1000));
}

// flush() with nothing pushed returns at once; without a spill the destructor publishes what is in the ring.
TEST(HandOffPublisher, DestructorPublishesTheRing) {
  RecordingPublisher pub(false);
  {
    HandOffPublisher handoff(16, kPollPeriod, 0);
    handoff.flush();
    for (int i = 0; i < 10; ++i) handoff.push(pub, i);
    EXPECT_EQ(handoff.spilled(), 0);
  }
  EXPECT_EQ(pub.got(), upTo(10));
}

}  // namespace
}  // namespace ros_nodes
}  // namespace adaptive_locomanip
