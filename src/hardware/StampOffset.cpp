#include "adaptive_locomanip/hardware/StampOffset.h"

#include <cmath>
#include <stdexcept>

namespace adaptive_locomanip {

bool StampOffset::observe(double robot_s, std::int64_t host_ns) {
  if (anchored_) return true;
  if (!have_first_) {
    have_first_ = true;
    first_robot_s_ = robot_s;
    return false;
  }
  if (robot_s == first_robot_s_) return false;
  offset_ns_ = host_ns - toNs(robot_s);
  anchored_ = true;
  return true;
}

std::int64_t StampOffset::stampNs(double robot_s) const {
  if (!anchored_) throw std::logic_error("StampOffset::stampNs: no state from the robot yet (not anchored)");
  return toNs(robot_s) + offset_ns_;
}

std::int64_t StampOffset::toNs(double s) { return std::llround(s * 1e9); }

}  // namespace adaptive_locomanip
