// MetricsRecorder and EventMetrics against hand-computed cases: the share of the window the head touches
// the object, the velocity dip and recovery time after an event.
#include <gtest/gtest.h>

#include <cmath>

#include <yaml-cpp/yaml.h>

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

TEST(MetricsRecorder, ObjectContactFractionLeavesOutTheTimeTheBoxIsTakenAway) {
  // Window [0, 4] s; the box is removed at 1 s and placed ahead again at 3 s (in play 2 s of the 4).
  // Contact from 0 to 1 s and from 3.5 s on: 1.0 + 0.5 s of contact in 2 s in play -> 0.75 (of the whole
  // window it would be 0.375). A contact reported while the box is away does not count either.
  ObjectSpec object;
  object.enabled = true;
  ObjectEvent remove, back;
  remove.type = ObjectEvent::Type::Remove;
  remove.t = 1.0;
  back.type = ObjectEvent::Type::PlaceAhead;
  back.t = 3.0;
  back.value = 0.05;
  object.events = {remove, back};
  MetricsRecorder r(TerrainSpec{}, 0.0, 4.0, kDt, object);
  for (long k = 0; k <= 4000; ++k) {
    const double t = k * kDt;
    r.record(sample(t, 0.0, 0.0, t < 1.0 || (t > 1.5 && t < 2.0) || t >= 3.5));
  }
  Metrics m;
  m.has_object = true;
  r.finish(&m);
  EXPECT_NEAR(m.object_contact_fraction, 1.5 / 2.0, 3.0 * kDt / 2.0);

  // Removed and never put back: only the time before the removal is in play.
  object.events = {remove};
  MetricsRecorder gone(TerrainSpec{}, 0.0, 4.0, kDt, object);
  for (long k = 0; k <= 4000; ++k) {
    const double t = k * kDt;
    gone.record(sample(t, 0.0, 0.0, t < 0.5));
  }
  Metrics g;
  g.has_object = true;
  gone.finish(&g);
  EXPECT_NEAR(g.object_contact_fraction, 0.5 / 1.0, 3.0 * kDt / 1.0);
}

namespace {
// A dip of the moving-mean velocity: v_cmd until t0, down linearly to v_low at t0 + 0.5, back up to v_cmd
// at t0 + 1, then v_cmd.
double dip(double t, double t0, double v_cmd, double v_low) {
  if (t <= t0 || t >= t0 + 1.0) return v_cmd;
  const double u = t < t0 + 0.5 ? (t - t0) / 0.5 : (t0 + 1.0 - t) / 0.5;
  return v_cmd + u * (v_low - v_cmd);
}
}  // namespace

TEST(EventMetrics, DipAndRecoveryOfAnObjectEvent) {
  ObjectEvent add{2.0, ObjectEvent::Type::AddMass, 1.0};
  EventMetrics em(TerrainSpec{}, {add}, false);
  for (long k = 1; k <= 6000; ++k) {
    const double t = k * kDt;
    em.record(t, dip(t, 2.0, 0.3, 0.2), 0.3, Vec3(0.3 * t, 0, 0.3), true, Vec3(0.3 * t + 0.5, 0, 0.2));
  }
  const auto ev = em.finish();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, "add_mass");
  EXPECT_DOUBLE_EQ(ev[0].t, 2.0);
  EXPECT_NEAR(ev[0].vx_min, 0.2, 1e-3);
  EXPECT_NEAR(ev[0].vx_max, 0.3, 1e-12);
  // Outside the 0.03 m/s band while v < 0.27: from 2.15 s to 2.85 s; recovered at 2.85 s (held until 3.85 s).
  EXPECT_NEAR(ev[0].recovery_time_s, 0.85, 2 * kDt);
}

TEST(EventMetrics, TerrainChangesUnderRobotAndObjectAreEventsAndNoRecoveryIsNaN) {
  TerrainSpec t;
  t.friction = 0.3;
  t.patches.push_back(FrictionPatch{2.0, 10.0, -1.0, 1.0, 0.8});
  // The object slides with the ground's friction: crossing x = 2 is an event for it, 0.5 m before the trunk.
  EventMetrics em(t, {}, true);
  for (long k = 1; k <= 8000; ++k) {
    const double tk = k * kDt;
    const double v = tk < 5.0 ? 0.3 : 0.1;  // slows down for good at 5 s
    em.record(tk, v, 0.3, Vec3(0.5 * tk, 0, 0.3), true, Vec3(0.5 * tk + 0.5, 0, 0.2));
  }
  const auto ev = em.finish();
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].kind, "friction_under_object");
  EXPECT_NEAR(ev[0].t, 3.0, 2 * kDt);
  EXPECT_EQ(ev[1].kind, "friction_under_robot");
  EXPECT_NEAR(ev[1].t, 4.0, 2 * kDt);
  EXPECT_TRUE(std::isnan(ev[1].recovery_time_s)) << "it never returns to the command";
  EXPECT_NEAR(ev[1].vx_min, 0.1, 1e-12);
  // An object with its own friction: the ground under it is no event.
  EventMetrics own(t, {}, false);
  for (long k = 1; k <= 8000; ++k) {
    const double x = 0.5 * k * kDt;
    own.record(k * kDt, 0.3, 0.3, Vec3(x, 0, 0.3), true, Vec3(x + 0.5, 0, 0.2));
  }
  const auto own_ev = own.finish();
  ASSERT_EQ(own_ev.size(), 1u);
  EXPECT_EQ(own_ev[0].kind, "friction_under_robot");
  EXPECT_EQ(own_ev[0].recovery_time_s, 0.0) << "never left the band";
}

// The box's front face reaching a patch is its own event (friction_under_object_front), before its centre
// does: box 0.6 m deep pushed at 0.5 m/s, centre at 0.5 t + 0.5, patch from x = 2 -> front at 2.4 s, centre
// at 3 s; the moving mean dips to 0.2 from 2.4 s and is back at 3.4 s.
TEST(EventMetrics, FrontFaceOntoAPatchIsAnEventWithItsDipAndRecovery) {
  TerrainSpec t;
  t.friction = 0.3;
  t.patches.push_back(FrictionPatch{2.0, 10.0, -1.0, 1.0, 0.8});
  EventMetrics em(t, {}, true);
  for (long k = 1; k <= 6000; ++k) {
    const double tk = k * kDt;
    const Vec3 centre(0.5 * tk + 0.5, 0, 0.2);
    const Vec3 front = centre + Vec3(0.3, 0, 0);
    em.record(tk, dip(tk, 2.4, 0.5, 0.2), 0.5, Vec3(0.5 * tk - 0.5, 0, 0.3), true, centre, &front);
  }
  const auto ev = em.finish();
  ASSERT_GE(ev.size(), 2u);
  EXPECT_EQ(ev[0].kind, "friction_under_object_front");
  EXPECT_NEAR(ev[0].t, 2.4, 2 * kDt);
  EXPECT_NEAR(ev[0].vx_min, 0.2, 1e-3);
  // Outside the 0.03 m/s band while v < 0.47: from 2.45 s to 3.35 s.
  EXPECT_NEAR(ev[0].recovery_time_s, 0.95, 2 * kDt);
  EXPECT_EQ(ev[1].kind, "friction_under_object");
  EXPECT_NEAR(ev[1].t, 3.0, 2 * kDt);
}

// MetricsRecorder finds the front face along the command from the box's pose: a box yawed by 90 degrees
// shows its y extent ahead.
TEST(MetricsRecorder, ObjectFrontIsTheFaceAheadAlongTheCommand) {
  ObjectSpec box;
  box.enabled = true;
  box.size = Vec3(0.6, 0.4, 0.4);
  MetricsRecorder r(TerrainSpec{}, 0.0, 1.0, kDt, box);
  GroundTruth gt;
  gt.object_pos = Vec3(1.0, 0.0, 0.2);
  EXPECT_TRUE(r.objectFront(gt, Vec3::UnitX()).isApprox(Vec3(1.3, 0.0, 0.2)));
  EXPECT_TRUE(r.objectFront(gt, -Vec3::UnitX()).isApprox(Vec3(0.7, 0.0, 0.2)));
  gt.object_quat = Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  EXPECT_TRUE(r.objectFront(gt, Vec3::UnitX()).isApprox(Vec3(1.2, 0.0, 0.2)));
}

TEST(MetricsRecorder, PushForceIsTheWindowMeanAlongTheCommandWhenMeasured) {
  // Window [1, 3] s, command along +x: 10 N up to 2 s, 30 N after (and 5 N across, not counted): 1001
  // samples of 10 N and 1000 of 30 N in the window -> 40010 / 2001 = 19.995 N.
  MetricsRecorder r(TerrainSpec{}, 1.0, 3.0, kDt);
  MetricsRecorder unmeasured(TerrainSpec{}, 1.0, 3.0, kDt);
  for (long k = 1; k <= 3000; ++k) {
    const double t = k * kDt;
    MetricsSample s = sample(t, 0.3, 0.3, true);
    unmeasured.record(s);
    s.truth.has_push_force = true;
    s.truth.object_push_force = Vec3(t <= 2.0 ? 10.0 : 30.0, 5.0, 0.0);
    r.record(s);
  }
  Metrics m, u;
  m.has_object = u.has_object = true;
  r.finish(&m);
  unmeasured.finish(&u);
  EXPECT_TRUE(m.has_push_force);
  EXPECT_NEAR(m.object_push_force_n, 40010.0 / 2001.0, 1e-9);
  EXPECT_FALSE(u.has_push_force);  // the graph measures none
  // metrics.json keeps the keys the graph writes too.
  EXPECT_EQ(m.toJson().find("object_push_force_n"), std::string::npos);
}

TEST(MetricsJson, RobotsSectionHoldsEveryRobotsKeysUnderItsName) {
  Metrics left, right;
  left.scenario = right.scenario = "two";
  left.robot = "a1_left";
  right.robot = "a1_right";
  left.vx_rmse = 0.01;
  right.vx_rmse = 0.02;
  right.events.push_back(EventMetric{1.0, "remove", 0.1, 0.3, 0.5});
  Metrics top = left;
  const std::string alone = top.toJson();
  EXPECT_EQ(alone.find("robots"), std::string::npos);  // without robots: the one-robot file
  top.robots = {left, right};
  const std::string json = top.toJson();
  // JSON is YAML: parse it back.
  const YAML::Node n = YAML::Load(json);
  ASSERT_TRUE(n.IsMap());
  EXPECT_DOUBLE_EQ(n["vx_rmse"].as<double>(), 0.01);
  ASSERT_TRUE(n["robots"].IsMap());
  EXPECT_EQ(n["robots"].size(), 2u);
  EXPECT_DOUBLE_EQ(n["robots"]["a1_left"]["vx_rmse"].as<double>(), 0.01);
  EXPECT_DOUBLE_EQ(n["robots"]["a1_right"]["vx_rmse"].as<double>(), 0.02);
  EXPECT_EQ(n["robots"]["a1_right"]["events"][0]["kind"].as<std::string>(), "remove");
  // Every top-level key of a one-robot file is in each robot's entry.
  const YAML::Node one = YAML::Load(alone);
  for (const auto& kv : one) {
    const std::string key = kv.first.as<std::string>();
    EXPECT_TRUE(n["robots"]["a1_right"][key]) << key;
  }
  // The top level without its robots section is the one-robot file.
  EXPECT_EQ(json.substr(0, json.find(",\n  \"robots\"")) + "\n}\n", alone);
}
