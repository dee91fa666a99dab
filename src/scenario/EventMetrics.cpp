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
// Time comparisons tolerate this much rounding of t = k * dt.
constexpr double kTimeEps = 1e-9;
}  // namespace

EventMetrics::EventMetrics(const TerrainSpec& terrain, const std::vector<ObjectEvent>& object_events,
                           bool object_follows_ground)
    : terrain_(terrain), object_follows_ground_(object_follows_ground) {
  capacity_ = object_events.size() + kMaxTerrainEvents;
  events_.reserve(capacity_);
  for (const ObjectEvent& e : object_events) add(e.t, objectEventKind(e.type));
}

EventMetrics::Tracker* EventMetrics::add(double t, const char* kind) {
  if (events_.size() >= capacity_) {
    ++dropped_;
    return nullptr;
  }
  Tracker e;
  e.t = t;
  e.kind = kind;
  events_.push_back(e);  // within the reserved capacity: no allocation
  return &events_.back();
}

// The recovery rule, one sample at a time: a stretch within the band starts at the first sample after the
// latest one outside it (at the event's first sample if none); recovered once a stretch lasts kRecoveryHold.
void EventMetrics::Tracker::update(double ts, double v_mean, double v_cmd) {
  if (state == State::Done) return;
  if (state == State::Pending) {
    if (ts < t - kTimeEps) return;
    state = State::Active;
    first_t = start_t = ts;
    restart = false;
    vx_min = std::numeric_limits<double>::infinity();
    vx_max = -std::numeric_limits<double>::infinity();
    recovery_time_s = std::numeric_limits<double>::quiet_NaN();
  }
  vx_min = std::min(vx_min, v_mean);
  vx_max = std::max(vx_max, v_mean);
  if (!(std::abs(v_mean - v_cmd) <= kRecoveryTolerance)) {
    restart = true;
    return;
  }
  if (restart) {
    start_t = ts;
    restart = false;
  }
  if (ts - start_t >= kRecoveryHold - kTimeEps) {
    recovery_time_s = start_t - first_t;
    state = State::Done;
  }
}

void EventMetrics::record(double t, double v_mean, double v_cmd, const Vec3& trunk, bool has_object,
                          const Vec3& object, const Vec3* object_front) {
  for (Tracker& e : events_) e.update(t, v_mean, v_cmd);
  const double robot_mu = terrain_.frictionAt(trunk.x(), trunk.y());
  const double robot_slope = terrain_.slopeAngleAt(trunk.x(), trunk.y());
  const double object_mu = has_object ? terrain_.frictionAt(object.x(), object.y()) : 0.0;
  // A change at this sample: its tracker starts with this sample.
  auto change = [&](const char* kind) {
    if (Tracker* e = add(t, kind)) e->update(t, v_mean, v_cmd);
  };
  const bool front = has_object && object_front != nullptr;
  const double front_mu = front ? terrain_.frictionAt(object_front->x(), object_front->y()) : 0.0;
  if (object_follows_ground_ && front && have_front_ && front_mu != front_mu_) change("friction_under_object_front");
  have_front_ = front;
  front_mu_ = front_mu;
  if (have_prev_) {
    if (robot_mu != robot_mu_) change("friction_under_robot");
    if (robot_slope != robot_slope_) change("slope_under_robot");
    // A removed object jumps far away: only a change while it is being pushed along counts.
    if (object_follows_ground_ && has_object && object_mu != object_mu_) change("friction_under_object");
  }
  have_prev_ = true;
  robot_mu_ = robot_mu;
  robot_slope_ = robot_slope;
  object_mu_ = object_mu;
}

std::vector<EventMetric> EventMetrics::finish() const {
  std::vector<EventMetric> out;
  for (const Tracker& e : events_) {
    if (e.state == Tracker::State::Pending) continue;  // after the run's end
    EventMetric m;
    m.t = e.t;
    m.kind = e.kind;
    m.vx_min = e.vx_min;
    m.vx_max = e.vx_max;
    m.recovery_time_s = e.recovery_time_s;
    out.push_back(m);
  }
  std::stable_sort(out.begin(), out.end(), [](const EventMetric& a, const EventMetric& b) { return a.t < b.t; });
  return out;
}

}  // namespace adaptive_locomanip
