// The paper's experiments beyond the plain push (Figs. 4-6) and harder loads, through the runner, with the
// adaptive controller: friction transition, load/unload, time-varying load, a 10 kg box and a fast push
// (the slippery floor under a grippy box is test_friction.cpp's). Each shipped scenario runs as shipped and in variations (other masses,
// patch positions, event times, speeds), so that the controller is not fitted to the files.
// Thresholds: no fall; vx_rmse <= 0.06 m/s (0.07 at >= 10 kg); the head touches the box >= 90 % of the
// window (the time a `remove` event has taken the box away does not count: MetricsRecorder).
#include <cmath>
#include <vector>

#include "ClosedLoop.h"

using namespace adaptive_locomanip;
using adaptive_locomanip::test::loadScenario;
using adaptive_locomanip::test::runScenario;

namespace {

constexpr double kVxRmseMax = 0.06;       // m/s
constexpr double kVxRmseMaxHeavy = 0.07;  // m/s, boxes of at least kHeavyMass
constexpr double kHeavyMass = 10.0;       // kg
constexpr double kContactMin = 0.9;
// Measured (runner, noise on, seed 1): vx_rmse / object_contact_fraction
//   load_unload 0.025 / 0.982, load_unload_early_short 0.031 / 0.943 (efaab58 + the box's away time left
//   out of the contact share; of the whole window they were 0.655 and 0.649),
//   time_varying_load 0.0086 / 1.0, time_varying_load_3_to_6kg 0.0075 / 1.0, heavy_10kg 0.0013 / 1.0,
//   heavy_11kg_mu0.25 0.0012 / 1.0, push_fast 0.013 / 1.0 (0.035 / 1.0 with the traction estimate: one
//   false slip at 11.5 s, mu_hat 0.454 for about 1 s, F_b clipped to 55 N), push_fast_0.45_4kg 0.0040 /
//   1.0, push_fast_0.55_4kg 0.016 / 1.0 (before the cmd_vel limit); recovery
//   after each object event 0-1.2 s (remove 0.83-0.87 s, place_ahead 0.99-1.17 s, add_mass 0 s:
//   the 0.5 s moving mean never leaves the 0.03 m/s band, dips to 0.27-0.29 m/s).
//   Friction patches (at 5c45875; vx_rmse / vx_mean; the front face's dip = vx_min and recovery
//   of friction_under_object_front; the trunk's friction_under_robot): patch_at_hardwood_mu 0.0052 / 0.304
//   (no event: the friction does not change); 0.8_to_0.3 0.018 / 0.302 (0.264 m/s, 1.61 s; trunk 0.283,
//   0 s); 2kg 0.038 / 0.290 (0.262, 0.95 s; trunk 0.187, 3.74 s); 2kg_patch_at_2m 0.0589 / 0.282 (0.262,
//   0.77 s; trunk 0.107, 4.02 s: 2 % below the bound); 2kg_patch_at_3_5m 0.041 / 0.288 (0.170, 3.37 s;
//   trunk 0.28, 0 s); 2kg_patch_ends_at_4m 0.042 / 0.294 (onto the grass 0.262, 0.95 s; back onto the
//   hardwood 0.307, 1.32 s); contact 1.0 in all. At 57ccd5e: 3kg 0.0187 / 0.295 (0.233, 1.25 s; trunk
//   0.275, 0 s); 3kg_patch_at_2m 0.0308 / 0.294 (0.217, 6.75 s; trunk 0.228, 3.49 s).

struct Case {
  const char* name;
  const char* scenario;
  void (*vary)(Scenario*);  // nullptr: as shipped
  bool track = true;        // false: no fall is all that is asked
};

void setCommandSpeed(Scenario* s, double v) {
  for (auto& seg : s->command) {
    if (seg.cmd.vx != 0.0) seg.cmd.vx = v;
  }
}

double maxMass(const Scenario& s) {
  double m = s.object.mass, peak = m;
  for (const auto& e : s.object.events) {
    if (e.type == ObjectEvent::Type::AddMass) peak = std::max(peak, m += e.value);
  }
  return peak;
}

// The case's scenario: the shipped file, named after the case, with its variation applied.
Scenario scenarioOf(const Case& c) {
  Scenario s = loadScenario(c.scenario);
  s.name = c.name;
  if (c.vary) c.vary(&s);
  return s;
}

}  // namespace

class Scenarios : public ::testing::TestWithParam<Case> {};

TEST_P(Scenarios, AdaptiveHolds) {
  const Case& c = GetParam();
  const Scenario s = scenarioOf(c);
  const Metrics m = runScenario(s, "adaptive");
  for (const EventMetric& e : m.events) {
    std::printf("[event] %s t=%.3f %s vx_min=%.3f vx_max=%.3f recovery_time_s=%.3f\n", c.name, e.t, e.kind.c_str(),
                e.vx_min, e.vx_max, e.recovery_time_s);
  }
  std::printf("[metrics] %s: object_contact_fraction=%.3f\n", c.name, m.object_contact_fraction);
  ASSERT_TRUE(m.completed) << m.error;
  EXPECT_FALSE(m.fell) << "fell at " << m.fell_time << " s";
  EXPECT_EQ(m.mpc_failures, 0);
  EXPECT_GE(m.mass_hat_final, 0.0);
  EXPECT_LE(m.mass_hat_final, 50.0);
  if (!c.track) return;
  EXPECT_LE(m.vx_rmse, maxMass(s) >= kHeavyMass ? kVxRmseMaxHeavy : kVxRmseMax);
  EXPECT_GE(m.object_contact_fraction, kContactMin);
  // Every scheduled object event is reported, and the robot gets back to the command after each event,
  // the terrain's (a patch under the box's front face, its centre, the trunk) included.
  std::size_t object_events = 0;
  for (const EventMetric& e : m.events) {
    if (e.kind == "add_mass" || e.kind == "remove" || e.kind == "place_ahead") ++object_events;
    EXPECT_TRUE(std::isfinite(e.recovery_time_s)) << e.kind << " at " << e.t << " s: never recovered";
  }
  EXPECT_EQ(object_events, s.object.events.size());
}

static std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  std::string n = info.param.name;
  for (char& ch : n) {
    if (ch == '.') ch = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(
    PaperAndHarder, Scenarios,
    ::testing::Values(
        Case{"load_unload", "load_unload", nullptr},
        Case{"load_unload_early_short", "load_unload",
             [](Scenario* s) {
               s->object.events[0].t = 6.5;
               s->object.events[1].t = 9.0;
               s->object.events[1].value = 0.1;
               s->duration = s->window_end = 13.0;
               s->window_start = 5.0;
             }},
        Case{"time_varying_load", "time_varying_load", nullptr},
        Case{"time_varying_load_3_to_6kg", "time_varying_load",
             [](Scenario* s) {
               s->object.mass = 3.0;
               s->object.events[1].t = 8.0;
               s->object.events[2].t = 10.0;
               s->duration = s->window_end = 13.0;
             }},
        Case{"heavy_10kg", "heavy_10kg", nullptr},
        Case{"heavy_11kg_mu0.25", "heavy_10kg",
             [](Scenario* s) {
               s->object.mass = 11.0;
               s->object.friction = 0.25;
               s->duration = s->window_end = 14.0;
             }},
        // Friction patches (see the known limits below for the shipped 5 kg friction_transition).
        Case{"friction_transition_patch_at_hardwood_mu", "friction_transition",
             [](Scenario* s) { s->terrain.patches[0].friction = s->terrain.friction; }},
        Case{"friction_transition_0.8_to_0.3", "friction_transition",
             [](Scenario* s) {
               s->terrain.friction = 0.8;
               s->terrain.patches[0].friction = 0.3;
             }},
        Case{"friction_transition_2kg", "friction_transition", [](Scenario* s) { s->object.mass = 2.0; }},
        // 3 kg (23.5 N on the grass) was a known limit (below) until the sliding-feet detector (wip/robust2):
        // with traction.foot_slide_time 0 it measures 0.053 / 0.273 (recovered 6.9 s after the front face).
        Case{"friction_transition_3kg", "friction_transition", [](Scenario* s) { s->object.mass = 3.0; }},
        Case{"friction_transition_3kg_patch_at_2m", "friction_transition",
             [](Scenario* s) {
               s->object.mass = 3.0;
               s->terrain.patches[0].x_min = 2.0;
             }},
        Case{"friction_transition_2kg_patch_at_2m", "friction_transition",
             [](Scenario* s) {
               s->object.mass = 2.0;
               s->terrain.patches[0].x_min = 2.0;
             }},
        Case{"friction_transition_2kg_patch_at_3_5m", "friction_transition",
             [](Scenario* s) {
               s->object.mass = 2.0;
               s->terrain.patches[0].x_min = 3.5;
             }},
        Case{"friction_transition_2kg_patch_ends_at_4m", "friction_transition",
             [](Scenario* s) {
               s->object.mass = 2.0;
               s->terrain.patches[0].x_max = 4.0;
             }},
        Case{"push_fast", "push_fast", nullptr},
        // 0.55 m/s (measured 0.016 / 1.0 before) is beyond safety.max_abs_vx = 0.5 since the cmd_vel limits
        // were measured in closed loop (config/controller.yaml): the variation is in mass and speed below it.
        Case{"push_fast_0.45_4kg", "push_fast",
             [](Scenario* s) {
               setCommandSpeed(s, 0.45);
               s->object.mass = 4.0;
               s->duration = s->window_end = 12.0;
             }}),
    caseName);

// A light box up a slope on perturbed A1s (scripts/perturb_models.py draws, test/models/random/; the files
// name their parameters), from the outside checker's sweep /tmp/probe4 (runner, noise on). The box's push
// (10-12 N: box friction 0.2 plus the slope) sat inside the law's dead zone, carried by -K_D s, and the
// learnt Y_f theta_hat_x (11-16 N and 5-10 N) never reached the heading steer's 20 N gate: the box slid off
// to the side of the payload's offset at ~0.5 cm/s and rotated off the head. Measured at 3b4f4a1 (gate on
// theta_hat): 5 deg 3.7 kg on probe4_m0 seed 12 vx_rmse 0.0075, contact 0.804; 11.3 deg 3.2 kg on probe4_m1
// seed 3 0.0141 / 0.862. With the gate on the low-passed F_b along the command (c7458cb): 0.0046 / 1.000
// and 0.0114 / 1.000.
static void lightBoxOnSlope(Scenario* s, const char* model, double angle_deg, double mass, int seed) {
  s->robot_model = adaptive_locomanip::test::sourcePath(model);
  s->terrain.slope.angle = angle_deg * M_PI / 180.0;
  s->object.mass = mass;
  s->sim = YAML::Node(YAML::NodeType::Map);
  s->sim["seed"] = seed;
}

INSTANTIATE_TEST_SUITE_P(
    LightBoxOnPerturbedA1, Scenarios,
    ::testing::Values(Case{"slope_5deg_3_7kg_probe4_m0_seed12", "push_slope",
                           [](Scenario* s) { lightBoxOnSlope(s, "test/models/random/probe4_m0.xml", 5.0, 3.7, 12); }},
                      Case{"slope_11_3deg_3_2kg_probe4_m1_seed3", "push_slope",
                           [](Scenario* s) {
                             lightBoxOnSlope(s, "test/models/random/probe4_m1.xml", 11.3, 3.2, 3);
                           }}),
    caseName);

// Known limits, measured (runner, noise on, seed 1) and kept runnable with --gtest_also_run_disabled_tests:
// - friction_transition as shipped and its 5 kg variations are beyond the robot's traction on the hardwood
//   at the command (what does hold for them, no fall, the box kept, the dip reported, the creep past the
//   edge, is asserted in make test by the BeyondTraction suite and FrictionTransition test below)
//   (patches are friction regions of a flat ground since the sim's 0.5 mm patch step was removed: the box no
//   longer catches on the edge, friction_transition_patch_at_hardwood_mu tracks). The box fully on the grass
//   needs 0.8 * 5 * 9.81 = 39.2 N, while the 12.45 kg robot standing on mu 0.3 can push with at most
//   0.3 * 12.45 * 9.81 = 36.6 N in all (its feet reach the grass 0.3 m after the box's rear face does); with
//   the joints' losses in the commanded forces (docs/ARCHITECTURE.md "Slippery ground") it pushes less, and
//   already slows once the box's front face is on the grass. Measured (vx_rmse / vx_mean, dip = lowest
//   0.5 s moving mean after the front face reaches the patch, friction_under_object_front's vx_min; main
//   a3e24bd): as shipped 0.254 / 0.056 (dip 0.009 m/s at 6.69 s, never recovered; no fall, contact 1.0);
//   patch at 2.0 m 0.264 / 0.036 (dip 0.014); patch at 3.5 m 0.220 / 0.118 (dip 0.016); 6 kg 0.270 / 0.040
//   (dip 0.007); hardwood 0.4 to grass 0.9 (44 N, within the 49 N of 0.4 m g but not with the losses)
//   0.150 / 0.176 (dip 0.037); none recovered, none fell; a patch ending at 4.0 m runs as
//   shipped (the 5 kg box never gets there). The 2 kg box (15.7 N on the grass, about what 5 kg takes on
//   the hardwood) and the 3 kg box track: above. Between them and 5 kg (main efaab58): 3 kg with the patch at
//   3.5 m 0.067 / 0.277 (dip 0.094, recovered 8.5 s after the front face, 5.0 s after the trunk); 3.5 kg
//   (27.5 N) 0.072 / 0.267 (dip 0.140, recovered 3.6 s after the front face).
// - push_fast_0.45_6kg: 35 N of box friction plus the joint drag at 0.45 m/s is more than the MPC's
//   friction pyramid lets it command (as push_7kg in test_pushing): vx_rmse 0.108, vx_mean 0.34, no fall.
// mixed_friction (ground 0.3, box 0.6) no longer falls with the traction estimate: test_friction.cpp.
// The shipped friction transition and its 5-6 kg variations: beyond the traction at the command (above),
// what holds for them is the BeyondTraction suite below.
static std::vector<Case> beyondTractionCases() {
  return {Case{"friction_transition", "friction_transition", nullptr},
          Case{"friction_transition_patch_at_2m", "friction_transition",
               [](Scenario* s) { s->terrain.patches[0].x_min = 2.0; }},
          Case{"friction_transition_patch_at_3_5m", "friction_transition",
               [](Scenario* s) { s->terrain.patches[0].x_min = 3.5; }},
          Case{"friction_transition_6kg", "friction_transition", [](Scenario* s) { s->object.mass = 6.0; }},
          Case{"friction_transition_0.4_to_0.9", "friction_transition", [](Scenario* s) {
                 s->terrain.friction = 0.4;
                 s->terrain.patches[0].friction = 0.9;
               }}};
}

static std::vector<Case> knownLimitCases() {
  std::vector<Case> cases = beyondTractionCases();
  cases.push_back(Case{"friction_transition_3kg_patch_at_3_5m", "friction_transition", [](Scenario* s) {
                         s->object.mass = 3.0;
                         s->terrain.patches[0].x_min = 3.5;
                       }});
  cases.push_back(Case{"friction_transition_3_5kg", "friction_transition", [](Scenario* s) { s->object.mass = 3.5; }});
  cases.push_back(Case{"push_fast_0.45_6kg", "push_fast", [](Scenario* s) {
                         setCommandSpeed(s, 0.45);
                         s->object.mass = 6.0;
                         s->duration = s->window_end = 12.0;
                       }});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(DISABLED_KnownLimits, Scenarios, ::testing::ValuesIn(knownLimitCases()), caseName);

// The shipped friction transition (Fig. 4, 5 kg) and its 5-6 kg variations are beyond the traction at the
// command (the known limits above: no vx_rmse is asserted for them). What does hold, and is asserted: no
// fall, the head keeps the box (object_contact_fraction >= kContactMin), the friction change under the
// box's front face is reported as an event with its dip, the robot does not stall in place (the box moves
// at least kCreepMin past the patch's edge in the run) and the shipped push tracks the command until the
// box reaches the grass (ShippedTracksBeforeTheTransition). The idea is wip/friction2's (24fa3b2), the
// numbers are main's. Measured (scripts/run_scenario --out DIR, noise on, seed 1, a3e24bd; vx_rmse /
// vx_mean over [6, 20] s, dip = friction_under_object_front vx_min, creep = object_displacement_m minus
// the distance from the box's front face to the patch edge): shipped 0.254 / 0.056, dip 0.009 m/s at
// 6.69 s, creep 0.65 m; patch at 2 m 0.264 / 0.036, 0.014, 0.75 m; at 3.5 m 0.220 / 0.118, 0.016, 0.49 m;
// 6 kg 0.270 / 0.040, 0.007, 0.43 m; hardwood 0.4 to grass 0.9 0.150 / 0.176, 0.037, 2.38 m (the trunk
// on the grass at 14.0 s, not back at the command by 20 s); none recovered, none fell, contact 1.000,
// no MPC failure. Before the grass (window [3, 6.5] s, the front face reaches it at 6.69 s): vx_rmse
// 0.0032, vx_mean 0.300, contact 1.000, no event. The assertions can fail: a 10 kg box measured creep
// 0.12 m (front face on the grass only at 13.6 s, then 0.00 m/s), below kCreepMin; a fall or a box lost off
// the head fails the fall and contact checks as in the Scenarios suite.
constexpr double kCreepMin = 0.3;  // m past the patch's edge in the run (measured 0.43-2.38, 10 kg 0.12)
// m/s over the shipped push before the box reaches the grass (the tracked cases' bound)
constexpr double kBeforeVxRmseMax = kVxRmseMax;

class BeyondTraction : public ::testing::TestWithParam<Case> {};

TEST_P(BeyondTraction, AdaptiveCreepsAcrossWithoutFalling) {
  const Case& c = GetParam();
  const Scenario s = scenarioOf(c);
  const Metrics m = runScenario(s, "adaptive");
  const EventMetric* front = nullptr;
  for (const EventMetric& e : m.events) {
    std::printf("[event] %s t=%.3f %s vx_min=%.3f vx_max=%.3f recovery_time_s=%.3f\n", c.name, e.t, e.kind.c_str(),
                e.vx_min, e.vx_max, e.recovery_time_s);
    if (!front && e.kind == "friction_under_object_front") front = &e;
  }
  const double edge = s.terrain.patches[0].x_min - (s.object.x + 0.5 * s.object.size.x());
  const double creep = m.object_displacement_m - edge;
  std::printf("[metrics] %s: vx_rmse=%.4f vx_mean=%.3f object_contact_fraction=%.3f creep=%.3f m\n", c.name,
              m.vx_rmse, m.vx_mean, m.object_contact_fraction, creep);
  ASSERT_TRUE(m.completed) << m.error;
  EXPECT_FALSE(m.fell) << "fell at " << m.fell_time << " s";
  EXPECT_EQ(m.mpc_failures, 0);
  EXPECT_GE(m.mass_hat_final, 0.0);
  EXPECT_LE(m.mass_hat_final, 50.0);
  EXPECT_GE(m.object_contact_fraction, kContactMin);
  ASSERT_NE(front, nullptr) << "the box's front face never reached the patch";
  EXPECT_TRUE(std::isfinite(front->vx_min)) << "the dip at " << front->t << " s is not reported";
  EXPECT_GE(creep, kCreepMin) << "stalled in place";
}

INSTANTIATE_TEST_SUITE_P(FrictionTransition, BeyondTraction, ::testing::ValuesIn(beyondTractionCases()), caseName);

// The shipped push up to just before the box's front face reaches the grass: the command is tracked.
TEST(FrictionTransition, ShippedTracksBeforeTheTransition) {
  Scenario s = loadScenario("friction_transition");
  s.window_start = 3.0;
  s.duration = s.window_end = 6.5;
  const Metrics m = runScenario(s, "adaptive");
  std::printf("[metrics] friction_transition before the grass: vx_rmse=%.4f vx_mean=%.3f contact=%.3f\n", m.vx_rmse,
              m.vx_mean, m.object_contact_fraction);
  ASSERT_TRUE(m.completed) << m.error;
  EXPECT_FALSE(m.fell) << "fell at " << m.fell_time << " s";
  EXPECT_TRUE(m.events.empty()) << "a friction change before " << s.duration << " s";
  EXPECT_LE(m.vx_rmse, kBeforeVxRmseMax);
  EXPECT_GE(m.object_contact_fraction, kContactMin);
}
