// MetricsRecorder against hand-computed cases: the share of the window the head touches the object.
#include <gtest/gtest.h>

#include "adaptive_locomanip/scenario/MetricsRecorder.h"

using namespace adaptive_locomanip;

namespace {

constexpr double kDt = 0.001;

// A robot standing at the trunk height, the command vx, with or without contact.
MetricsSample sample(double t, double vx_cmd, double vx, bool contact) {
  MetricsSample s;
  s.t = t;
  s.truth.pos = Vec3(0.0, 0.0, 0.3);
  s.truth.vel = Vec3(vx, 0.0, 0.0);
  s.truth.has_object = true;
  s.truth.object_pos = Vec3(0.5, 0.0, 0.2);
  s.truth.object_contact = contact;
  s.estimate.vel = s.truth.vel;
  s.desired_pos = s.truth.pos;
  s.command.vx = vx_cmd;
  return s;
}

}  // namespace

TEST(MetricsRecorder, ObjectContactFractionIsTheShareOfTheWindowInContact) {
  // Window [1, 3] s: contact from 0 to 1.5 s only (outside the window it does not count) -> 0.5 / 2.
  MetricsRecorder r(TerrainSpec{}, 1.0, 3.0, kDt);
  for (long k = 1; k <= 3000; ++k) {
    const double t = k * kDt;
    r.record(sample(t, 0.0, 0.0, t <= 1.5));
  }
  Metrics m;
  m.has_object = true;
  r.finish(&m);
  EXPECT_NEAR(m.object_contact_fraction, 0.5 / 2.0, 2.0 * kDt / 2.0);
  EXPECT_NE(m.toJson().find("\"object_contact_fraction\": "), std::string::npos);
  Metrics no_object;
  EXPECT_EQ(no_object.toJson().find("object_contact_fraction"), std::string::npos) << "only with an object";
}
