#include "adaptive_locomanip/scenario/EventMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace adaptive_locomanip {

namespace {
const char* objectEventKind(ObjectEvent::Type type) {
  switch (type) {
    case ObjectEvent::Type::AddMass: return "add_mass";
    case ObjectEvent::Type::Remove: return "remove";
    case ObjectEvent::Type::PlaceAhead: return "place_ahead";
  }
  return "unknown";
}
}  // namespace

EventMetrics::EventMetrics(const TerrainSpec& terrain, const std::vector<ObjectEvent>& object_events,
                           bool object_follows_ground)
    : terrain_(terrain), object_follows_ground_(object_follows_ground) {
  for (const ObjectEvent& e : object_events) {
    EventMetric m;
    m.t = e.t;
    m.kind = objectEventKind(e.type);
    events_.push_back(m);
  }
}

void EventMetrics::record(double t, double v_mean, double v_cmd, const Vec3& trunk, bool has_object,
                          const Vec3& object, const Vec3* object_front) {
  samples_.push_back({t, v_mean, v_cmd});
  const double robot_mu = terrain_.frictionAt(trunk.x(), trunk.y());
  const double robot_slope = terrain_.slopeAngleAt(trunk.x(), trunk.y());
  const double object_mu = has_object ? terrain_.frictionAt(object.x(), object.y()) : 0.0;
  const bool front = has_object && object_front != nullptr;
  const double front_mu = front ? terrain_.frictionAt(object_front->x(), object_front->y()) : 0.0;
  auto add = [&](const char* kind) {
    EventMetric m;
    m.t = t;
    m.kind = kind;
    events_.push_back(m);
  };
  if (object_follows_ground_ && front && have_front_ && front_mu != front_mu_) add("friction_under_object_front");
  have_front_ = front;
  front_mu_ = front_mu;
  if (have_prev_) {
    if (robot_mu != robot_mu_) add("friction_under_robot");
    if (robot_slope != robot_slope_) add("slope_under_robot");
    // A removed object jumps far away: only a change while it is being pushed along counts.
    if (object_follows_ground_ && has_object && object_mu != object_mu_) add("friction_under_object");
  }
  have_prev_ = true;
  robot_mu_ = robot_mu;
  robot_slope_ = robot_slope;
  object_mu_ = object_mu;
}

std::vector<EventMetric> EventMetrics::finish() const {
  std::vector<EventMetric> out;
  for (EventMetric e : events_) {
    const auto first = std::lower_bound(samples_.begin(), samples_.end(), e.t - 1e-9,
                                        [](const Sample& s, double t) { return s.t < t; });
    if (first == samples_.end()) continue;  // after the run's end
    // Recovery starts after the latest sample outside the tolerance band.
    auto within = [](const Sample& s) { return std::abs(s.v_mean - s.v_cmd) <= kRecoveryTolerance; };
    auto start = first;
    auto end = samples_.end();
    e.recovery_time_s = std::numeric_limits<double>::quiet_NaN();
    for (auto it = first; it != samples_.end(); ++it) {
      if (!within(*it)) {
        start = it + 1;
        continue;
      }
      if (it->t - start->t >= kRecoveryHold - 1e-9) {
        e.recovery_time_s = start->t - first->t;
        end = it + 1;
        break;
      }
    }
    e.vx_min = std::numeric_limits<double>::infinity();
    e.vx_max = -std::numeric_limits<double>::infinity();
    for (auto it = first; it != end; ++it) {
      e.vx_min = std::min(e.vx_min, it->v_mean);
      e.vx_max = std::max(e.vx_max, it->v_mean);
    }
    out.push_back(e);
  }
  std::stable_sort(out.begin(), out.end(), [](const EventMetric& a, const EventMetric& b) { return a.t < b.t; });
  return out;
}

}  // namespace adaptive_locomanip
