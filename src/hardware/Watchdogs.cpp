#include "adaptive_locomanip/hardware/Watchdogs.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace adaptive_locomanip {

namespace {
// Clock readings are sums of ticks in floating point: an age equal to a timeout may come out a few ulps
// above it. Ages within this of the timeout count as equal to it.
constexpr double kClockTolerance = 1e-9;  // s

std::string ms(double seconds) {
  std::ostringstream os;
  os.precision(3);
  os << seconds * 1e3 << " ms";
  return os.str();
}
}  // namespace

double trunkTilt(const Quat& orientation) {
  const double r22 = orientation.normalized().toRotationMatrix()(2, 2);
  return std::acos(std::clamp(r22, -1.0, 1.0));
}

Watchdogs::Watchdogs(const WatchdogSettings& settings) : settings_(settings) {}

void Watchdogs::observeState(double now, const LowState& state) {
  if (!have_state_ || state.time != last_state_time_) {
    last_state_time_ = state.time;
    last_advance_now_ = now;
    have_state_ = true;
  }
}

bool Watchdogs::stateFresh(double now) const {
  return have_state_ && now - last_advance_now_ <= settings_.state_timeout + kClockTolerance;
}

bool Watchdogs::commandAgeOk(double now, double stamp) const {
  return now - stamp <= settings_.command_timeout + kClockTolerance;
}

std::string Watchdogs::check(double now, const LowState& state, const LowCmd* cmd, double stamp,
                             bool check_command) const {
  if (!stateFresh(now)) {
    return "robot state stale: not advanced for " + ms(now - last_advance_now_) + " (state_timeout " +
           ms(settings_.state_timeout) + ")";
  }
  const double tilt = trunkTilt(state.imu_quat);
  if (!(tilt <= settings_.max_tilt)) {
    std::ostringstream os;
    os << "trunk tilted " << tilt << " rad (max_tilt " << settings_.max_tilt << ")";
    return os.str();
  }
  if (check_command) {
    if (cmd == nullptr) return "no controller command";
    if (!commandFresh(now, cmd, stamp)) {
      return "controller command " + ms(now - stamp) + " old (command_timeout " + ms(settings_.command_timeout) + ")";
    }
  }
  return "";
}

}  // namespace adaptive_locomanip
