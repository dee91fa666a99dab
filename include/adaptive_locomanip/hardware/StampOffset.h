#pragma once
// ROS stamps for a real robot (unitree_bridge_node link:=sdk): the robot's own clock (RobotIo::time, the SDK
// state's microsecond tick unwrapped) plus one offset, fixed when the robot's first state arrives: the host's
// clock (ROS time, i.e. the wall clock) when that state was read, minus its robot time. Differences between
// stamps stay exactly the robot's (plan ages, the estimator's ticks, the state watchdog), and stamps are on the
// host's clock, comparable with other drivers' stamps (a camera on the same computer) to within the offset's
// error (the first state's transport delay, a fixed bias) and the drift of the two clocks since the anchor:
// a few to tens of ppm (two quartz crystals; 1 ppm = 60 us per minute), watched by lagNs (README, "Stamps").
// The offset is not re-estimated: a stamp that jumps or runs at another rate than the robot's counter would
// change the ages the controllers measure. Integer nanoseconds throughout: a double at 1.8e9 s resolves 0.24 us.
#include <cstdint>

namespace adaptive_locomanip {

class StampOffset {
 public:
  // One state as read: its robot time `robot_s` (s), read when the host's clock showed `host_ns` (ns). The
  // first call only records the link's reading before the robot speaks (the SDK's empty state reads tick 0);
  // the offset is fixed at the first call whose robot time differs from that one: the first state the robot
  // sent (one already there at the first call is superseded by the next, 1 ms later, as good an anchor).
  // Calls after the anchor change nothing. Returns anchored().
  bool observe(double robot_s, std::int64_t host_ns);
  bool anchored() const { return anchored_; }
  // host_ns - robot ns at the anchor; 0 until anchored.
  std::int64_t offsetNs() const { return offset_ns_; }
  // The stamp of a state at robot time `robot_s`: its robot time (to the nearest ns) plus the offset, in ns of
  // the host's clock. Throws std::logic_error before the anchor.
  std::int64_t stampNs(double robot_s) const;
  // host_ns - stampNs(robot_s) for a state read at host_ns: how far the host's clock has moved away from the
  // stamps since the anchor (the drift of the robot's counter against the host's clock, plus the change in
  // transport delay; positive when the robot's counter runs slow). Throws std::logic_error before the anchor.
  std::int64_t lagNs(double robot_s, std::int64_t host_ns) const { return host_ns - stampNs(robot_s); }

  // Seconds to the nearest nanosecond (exact for the SDK's microsecond ticks below 2^53 ns, 104 days).
  static std::int64_t toNs(double s);

 private:
  bool have_first_ = false;
  bool anchored_ = false;
  double first_robot_s_ = 0.0;
  std::int64_t offset_ns_ = 0;
};

}  // namespace adaptive_locomanip
