// The run's metrics as streaming computations (issue 11: nothing in the control path grows while the
// robot runs): EventMetrics and MetricsRecorder's moving means give, bit for bit, what the keep-every-sample
// computations they replaced gave (copied here as the references), on a long synthetic run with every kind
// of event; and record() allocates nothing once constructed (MallocCounter).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <random>
#include <vector>

#include "adaptive_locomanip/scenario/EventMetrics.h"
#include "adaptive_locomanip/scenario/MetricsRecorder.h"

#include "../common/MallocCounter.h"

using namespace adaptive_locomanip;

namespace {

constexpr double kDt = 0.001;

// EventMetrics before issue 11's streaming rewrite (commit f824dcc): every sample kept, each event's
// recovery found by a scan in finish().
class ReferenceEventMetrics {
 public:
  ReferenceEventMetrics(const TerrainSpec& terrain, const std::vector<ObjectEvent>& object_events,
                        bool object_follows_ground)
      : terrain_(terrain), object_follows_ground_(object_follows_ground) {
    for (const ObjectEvent& e : object_events) {
      EventMetric m;
      m.t = e.t;
      m.kind = "object";
      events_.push_back(m);
    }
  }
  void record(double t, double v_mean, double v_cmd, const Vec3& trunk, bool has_object, const Vec3& object) {
    samples_.push_back({t, v_mean, v_cmd});
    const double robot_mu = terrain_.frictionAt(trunk.x(), trunk.y());
    const double robot_slope = terrain_.slopeAngleAt(trunk.x(), trunk.y());
    const double object_mu = has_object ? terrain_.frictionAt(object.x(), object.y()) : 0.0;
    if (have_prev_) {
      auto add = [&](const char* kind) {
        EventMetric m;
        m.t = t;
        m.kind = kind;
        events_.push_back(m);
      };
      if (robot_mu != robot_mu_) add("friction_under_robot");
      if (robot_slope != robot_slope_) add("slope_under_robot");
      if (object_follows_ground_ && has_object && object_mu != object_mu_) add("friction_under_object");
    }
    have_prev_ = true;
    robot_mu_ = robot_mu;
    robot_slope_ = robot_slope;
    object_mu_ = object_mu;
  }
  std::vector<EventMetric> finish() const {
    std::vector<EventMetric> out;
    for (EventMetric e : events_) {
      const auto first = std::lower_bound(samples_.begin(), samples_.end(), e.t - 1e-9,
                                          [](const Sample& s, double t) { return s.t < t; });
      if (first == samples_.end()) continue;
      auto within = [](const Sample& s) { return std::abs(s.v_mean - s.v_cmd) <= EventMetrics::kRecoveryTolerance; };
      auto start = first;
      auto end = samples_.end();
      e.recovery_time_s = std::numeric_limits<double>::quiet_NaN();
      for (auto it = first; it != samples_.end(); ++it) {
        if (!within(*it)) {
          start = it + 1;
          continue;
        }
        if (it->t - start->t >= EventMetrics::kRecoveryHold - 1e-9) {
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

 private:
  struct Sample {
    double t, v_mean, v_cmd;
  };
  TerrainSpec terrain_;
  bool object_follows_ground_;
  std::vector<EventMetric> events_;
  std::vector<Sample> samples_;
  bool have_prev_ = false;
  double robot_mu_ = 0.0, robot_slope_ = 0.0, object_mu_ = 0.0;
};

// MetricsRecorder's moving mean before the rewrite: a deque.
struct ReferenceMovingMean {
  std::deque<double> values;
  double sum = 0.0;
  double add(double v, std::size_t len) {
    values.push_back(v);
    sum += v;
    if (values.size() > len) {
      sum -= values.front();
      values.pop_front();
    }
    return sum / values.size();
  }
};

// Two friction patches the trunk and the object cross (the second one's edge back and forth), a slope, and
// three object events, one after the run's end.
constexpr double kSlopeX = 3.8;
TerrainSpec terrain() {
  TerrainSpec t;
  t.friction = 0.6;
  t.patches.push_back(FrictionPatch{1.0, 2.0, -1.0, 1.0, 0.3});
  t.patches.push_back(FrictionPatch{3.085, 3.6, -1.0, 1.0, 0.9});
  t.slope.enabled = true;
  t.slope.start_x = kSlopeX;
  t.slope.angle = 0.1;
  return t;
}

ObjectSpec object() {
  ObjectSpec o;
  o.enabled = true;
  o.friction_given = false;
  o.events = {{3.0, ObjectEvent::Type::AddMass, 2.0}, {9.0, ObjectEvent::Type::PlaceAhead, 0.0},
              {99.0, ObjectEvent::Type::Remove, 0.0}};
  return o;
}

// The synthetic run's tick k: a walk at 0.3 m/s with noise (seeded), dips after events, back and forth
// (0.12 m) from 11 to 13 s across the second patch's edge (at about x = 3.03 m + 0.06 m then), slowed to
// 0.1 m/s for good from 16 s (so the slope's event, about 15.5 s, never recovers).
struct Synthetic {
  std::mt19937 rng{11};
  std::normal_distribution<double> noise{0.0, 0.01};
  double x = 0.0;
  MetricsSample next(long k) {
    MetricsSample s;
    s.t = k * kDt;
    double v = 0.3 + noise(rng);
    for (double te : {3.0, 6.5, 9.0}) {
      if (s.t > te && s.t < te + 1.2) v -= 0.12 * std::sin(M_PI * (s.t - te) / 1.2);
    }
    if (s.t > 11.0 && s.t < 13.0) v = (std::fmod(s.t - 11.0, 0.8) < 0.4 ? 0.3 : -0.3) + noise(rng);
    if (s.t > 16.0) v = 0.1 + noise(rng);
    x += v * kDt;
    s.truth.pos = Vec3(x, 0.05 * std::sin(s.t), 0.3);
    s.truth.vel = Vec3(v, 0.02 * noise(rng), 0.0);
    s.truth.omega_body = Vec3(0.0, 0.0, noise(rng));
    s.truth.has_object = true;
    s.truth.object_pos = Vec3(x + 0.5, 0.0, 0.2);
    s.estimate.vel = s.truth.vel + Vec3(noise(rng), 0.0, 0.0);
    s.desired_pos = Vec3(0.3 * s.t, 0.0, 0.3);
    s.command.vx = 0.3;
    return s;
  }
};

void expectSameBits(double a, double b, const char* what, std::size_t i) {
  if (std::isnan(a) || std::isnan(b)) {
    EXPECT_TRUE(std::isnan(a) && std::isnan(b)) << what << " of event " << i << ": " << a << " vs " << b;
  } else {
    EXPECT_EQ(a, b) << what << " of event " << i;
  }
}

}  // namespace

TEST(EventMetricsStreaming, EqualsTheKeepEverySampleComputationBitForBit) {
  const TerrainSpec t = terrain();
  const ObjectSpec o = object();
  EventMetrics streaming(t, o.events, true);
  ReferenceEventMetrics reference(t, o.events, true);
  // The moving mean the recorder feeds it (reference deque), so the series is one a run would give.
  ReferenceMovingMean mean;
  Synthetic run;
  for (long k = 1; k <= 20000; ++k) {
    const MetricsSample s = run.next(k);
    const double v_mean = mean.add(s.truth.vel.x(), 500);
    streaming.record(s.t, v_mean, s.command.vx, s.truth.pos, true, s.truth.object_pos);
    reference.record(s.t, v_mean, s.command.vx, s.truth.pos, true, s.truth.object_pos);
  }
  const std::vector<EventMetric> a = streaming.finish();
  const std::vector<EventMetric> b = reference.finish();
  ASSERT_EQ(a.size(), b.size());
  // The series has both kinds of ending: recovered events and ones the run ended before.
  int recovered = 0, not_recovered = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t, b[i].t) << i;
    if (b[i].kind != "object") EXPECT_EQ(a[i].kind, b[i].kind) << i;
    expectSameBits(a[i].vx_min, b[i].vx_min, "vx_min", i);
    expectSameBits(a[i].vx_max, b[i].vx_max, "vx_max", i);
    expectSameBits(a[i].recovery_time_s, b[i].recovery_time_s, "recovery_time_s", i);
    (std::isnan(b[i].recovery_time_s) ? not_recovered : recovered) += 1;
    std::printf("event %s t %.3f vx [%.4f, %.4f] recovery %.3f s\n", a[i].kind.c_str(), a[i].t, a[i].vx_min,
                a[i].vx_max, a[i].recovery_time_s);
  }
  EXPECT_GE(a.size(), 10u) << "object events, patch edges (trunk and object, back and forth), the slope";
  EXPECT_GT(recovered, 0);
  EXPECT_GT(not_recovered, 0);
  EXPECT_EQ(streaming.droppedEvents(), 0);
}

TEST(EventMetricsStreaming, TerrainChangesBeyondTheCapacityAreCountedNotKept) {
  TerrainSpec t;
  t.patches.push_back(FrictionPatch{1.0, 2.0, -1.0, 1.0, 0.3});
  EventMetrics em(t, {}, false);
  const long crossings = static_cast<long>(EventMetrics::kMaxTerrainEvents) + 10;
  for (long k = 0; k < crossings; ++k) {
    const double x = k % 2 == 0 ? 1.5 : 0.5;  // on and off the patch every tick
    em.record(k * kDt, 0.3, 0.3, Vec3(x, 0.0, 0.3), false, Vec3::Zero());
  }
  EXPECT_EQ(em.finish().size(), EventMetrics::kMaxTerrainEvents);
  EXPECT_EQ(em.droppedEvents(), crossings - 1 - static_cast<long>(EventMetrics::kMaxTerrainEvents));
}

TEST(MetricsRecorderStreaming, MovingMeanEqualsTheDequeBitForBit) {
  MetricsRecorder r(terrain(), 1.0, 15.0, kDt, object());
  ReferenceMovingMean mean;
  Synthetic run;
  for (long k = 1; k <= 20000; ++k) {
    const MetricsSample s = run.next(k);
    r.record(s);
    // Along +x before the slope (forwardDirection's d = x); on the slope d tilts, so compare before it.
    const double ref = mean.add(s.truth.vel.x(), 500);
    if (s.truth.pos.x() < kSlopeX) {
      ASSERT_EQ(r.forwardVelocityMean(), ref) << "tick " << k;
    } else {
      return;
    }
  }
}

TEST(MetricsRecorderStreaming, RecordAllocatesNothingOnceConstructed) {
  MetricsRecorder r(terrain(), 1.0, 15.0, kDt, object());
  Synthetic run;
  std::vector<MetricsSample> samples;
  samples.reserve(20000);
  for (long k = 1; k <= 20000; ++k) samples.push_back(run.next(k));
  // Every event starts and ends inside the counted stretch (the first tick is the warm-up).
  r.record(samples[0]);
  g_allocations = 0;
  g_counting = true;
  for (std::size_t i = 1; i < samples.size(); ++i) r.record(samples[i]);
  g_counting = false;
  EXPECT_EQ(g_allocations, 0) << "allocations in 19999 record() calls";
  Metrics m;
  r.finish(&m);
  EXPECT_GE(m.events.size(), 10u) << "the counted stretch had its events";
}
