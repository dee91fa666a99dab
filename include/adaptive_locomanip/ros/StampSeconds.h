#pragma once
// Stamps (ROS time) as the seconds the core computes with, exact in differences however large the stamps are:
// seconds since an epoch fixed at the whole second of the first stamp converted. The real robot's stamps are
// wall time (~1.8e9 s, unitree_bridge_node link:=sdk), where a double resolves only 0.24 us: a plan age taken
// as stamp.toSec() - t0.toSec() was off by up to ~0.4 us, against PlanBuffer's 1 ns tolerance at
// control.max_plan_age. Stamps from 0 (the sim's time: lockstep, link:=sim) get epoch 0 and the same value
// toSec() gives. Conversions of one node share one epoch, so their differences are the stamps' own; a time
// handed back (seconds -> stamp) is the stamp it came from, to the ns. Any thread (the epoch is set once).
#include <atomic>
#include <cstdint>
#include <limits>

#include <ros/time.h>

namespace adaptive_locomanip {
namespace ros_nodes {

class StampSeconds {
 public:
  double seconds(const ros::Time& stamp) {
    std::int64_t epoch = epoch_sec_.load(std::memory_order_acquire);
    if (epoch == kUnset) {
      const std::int64_t first = stamp.sec;
      epoch = epoch_sec_.compare_exchange_strong(epoch, first, std::memory_order_acq_rel) ? first : epoch;
    }
    return (stamp - ros::Time(static_cast<std::uint32_t>(epoch), 0)).toSec();
  }
  // The stamp of `seconds` (as seconds() returned it, or a time computed from such): after a seconds() call.
  ros::Time stamp(double seconds) const {
    const std::int64_t epoch = epoch_sec_.load(std::memory_order_acquire);
    return ros::Time(static_cast<std::uint32_t>(epoch == kUnset ? 0 : epoch), 0) + ros::Duration(seconds);
  }

 private:
  static constexpr std::int64_t kUnset = std::numeric_limits<std::int64_t>::min();
  std::atomic<std::int64_t> epoch_sec_{kUnset};
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
