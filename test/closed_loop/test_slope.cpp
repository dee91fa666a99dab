// The paper's slope experiment (Sec. VI-B, Fig. 7): an unknown slope, and an unknown box pushed up it at
// 0.3 m/s. The controller is told neither the angle nor any friction: its body pitch follows the plane
// fitted through its feet, the MPC's friction pyramid is about that plane's normal, and theta learns the
// box's slope term. Checked on the shipped scenario and on variations of angle, box mass and where the
// slope starts; walking without a box up and down the slope.
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "ClosedLoop.h"
#include "adaptive_locomanip/common/YamlLoad.h"

using namespace adaptive_locomanip;
using adaptive_locomanip::test::loadScenario;
using adaptive_locomanip::test::runScenario;

namespace {

constexpr double kDeg = M_PI / 180.0;
// s: the trot has settled after the start-up stand and the first command (t = 1 s).
constexpr double kTrotFrom = 2.0;

// Mean ground-truth trunk pitch (log.csv) over the rows with trunk x in [x_min, x_max] and t >= t_min.
double meanPitch(const std::string& out_dir, double x_min, double x_max, double t_min) {
  std::ifstream in(out_dir + "/log.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string n; std::getline(header, n, ',');) names.push_back(n);
  const auto column = [&](const std::string& n) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == n) return i;
    }
    ADD_FAILURE() << "log.csv has no column " << n;
    return std::size_t{0};
  };
  const std::size_t ct = column("t"), cx = column("x"), cp = column("pitch");
  double sum = 0.0;
  int n = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream row(line);
    for (std::string f; std::getline(row, f, ',');) v.push_back(std::atof(f.c_str()));
    if (v.size() < names.size() - 1) continue;
    if (v[ct] >= t_min && v[cx] >= x_min && v[cx] <= x_max) {
      sum += v[cp];
      ++n;
    }
  }
  EXPECT_GT(n, 100) << "too few log rows in x [" << x_min << ", " << x_max << "]";
  return n > 0 ? sum / n : std::nan("");
}

Metrics runLogged(const Scenario& s, const std::string& controller, const std::string& out_dir) {
  RunOptions options;
  options.controller = controller;
  options.quiet = true;
  options.out_dir = out_dir;
  const Metrics m = ScenarioRunner::run(s, options);
  std::printf("[metrics] %s/%s: fell=%d vx_rmse=%.4f vx_mean=%.4f pos_err_rmse=%.4f est_vx_rmse=%.4f "
              "contact=%.3f m_hat=%.2f theta=(%.2f, %.2f) mpc_failures=%d\n",
              s.name.c_str(), controller.c_str(), m.fell, m.vx_rmse, m.vx_mean, m.pos_err_rmse, m.est_vx_rmse,
              m.object_contact_fraction, m.mass_hat_final, m.theta_hat_final.empty() ? 0.0 : m.theta_hat_final[0],
              m.theta_hat_final.size() > 1 ? m.theta_hat_final[1] : 0.0, m.mpc_failures);
  return m;
}

// The trunk's pitch on the slope against its pitch on flat ground before it (the trot holds a few
// degrees of nose-down pitch on flat ground too: measured 0.05-0.07 rad), nose-up negative.
void expectPitchFollowsSlope(const std::string& out_dir, double start_x, double angle, double slope_from_x) {
  const double flat = meanPitch(out_dir, -1.0, start_x - 0.4, kTrotFrom);
  const double slope = meanPitch(out_dir, slope_from_x, 1e9, 0.0);
  std::printf("[pitch] flat %.3f, on the slope %.3f: relative %.3f rad against -%.3f\n", flat, slope,
              slope - flat, angle);
  // Measured (relative pitch against -angle): pushing 5 deg -0.082/-0.087, 10 deg -0.201/-0.175 and
  // -0.193/-0.175, 12 deg -0.239/-0.209; walking 15 deg -0.291/-0.262. The fixed part of the difference
  // is the body's own pitch under the push's moment and the gait, not the slope estimate. After the merge
  // with the re-anchored MPC reference (control.max_position_error 0.1): 12 deg -0.251/-0.209 (0.041 off).
  // With the traction ceiling following the load (f290f08, be0d476): 15 deg 3 kg -0.311/-0.262 (0.049 off, the
  // closest to the bound), 15 deg 5 kg -0.302/-0.262, 12 deg 6 kg -0.254/-0.209.
  // With the traction reference learning the accelerometer's bias (d60e5a9; test_slope, seed 1): 15 deg 3 kg
  // -0.313/-0.262 (0.051 off, the largest), 15 deg 5 kg -0.307, 12 deg 5 kg -0.254/-0.209, 10 deg 5 kg
  // -0.221/-0.175, 5 deg -0.102/-0.087, walking 15 deg -0.296. On the steep slopes the trunk's absolute pitch
  // is the slope's within 0.01 rad (15 deg 3 kg: -0.254 against -0.262): the difference is the flat ground's
  // nose-down pitch (0.05-0.06), which the trunk does not keep up a steep slope. Bound 0.06: a flat-ground
  // terrain estimate (relative 0) or one twice as steep still fails it.
  EXPECT_NEAR(slope - flat, -angle, 0.06);
}

struct SlopeCase {
  const char* name;
  double angle_deg, mass, start_x;
  double box_mu;       // the box's friction (on the ramp and on the head)
  double contact_min;  // object_contact_fraction asserted (0.9, the issue's, where it holds)
};

Scenario slopePush(const SlopeCase& c) {
  Scenario s = loadScenario("push_slope");
  s.name = c.name;
  s.terrain.slope.angle = c.angle_deg * kDeg;
  s.terrain.slope.start_x = c.start_x;
  s.object.mass = c.mass;
  s.object.friction = c.box_mu;
  return s;
}

}  // namespace

class SlopePush : public ::testing::TestWithParam<SlopeCase> {};

TEST_P(SlopePush, AdaptiveClimbsAndKeepsTheBox) {
  const SlopeCase& c = GetParam();
  const Scenario s = slopePush(c);
  const std::string out = "/tmp/adaptive_locomanip_test_slope/" + std::string(c.name);
  const Metrics a = runLogged(s, "adaptive", out);
  EXPECT_TRUE(a.completed) << a.error;
  EXPECT_FALSE(a.fell);
  // Along the slope (CONTRACT.md). Measured: see the instantiation below.
  EXPECT_LE(a.vx_rmse, 0.06);
  EXPECT_LE(a.pos_err_rmse, 0.10);
  EXPECT_EQ(a.mpc_failures, 0);
  // theta is the box's friction-equivalent mass, m_b (mu cos a + sin a) in kg plus what the joints'
  // losses add: bounded, positive, not wound up against theta_hat_max = 15. Its lower bound: with s inside
  // the dead zone (|s| <= boundary_layer) F_b = Y_f theta_hat - K_D s, so the learnt part is at least the
  // box's load less K_D boundary_layer (14 N), which the PD share can carry without adapting (a light box's
  // push: 10 deg 3 kg from 2 m learns 0.549 kg of its 1.11, 0.562 before the steer's gate read F_b; the
  // earlier bound, half the load, 0.556, sat inside that band).
  ASSERT_FALSE(a.theta_hat_final.empty());
  const AdaptiveSettings& law = ControllerSettings::load(
      yaml::loadFile(adaptive_locomanip::test::sourcePath("config/controller.yaml")), "trot").adaptive;
  const double load = c.mass * (c.box_mu * std::cos(c.angle_deg * kDeg) + std::sin(c.angle_deg * kDeg));
  EXPECT_GT(a.theta_hat_final[0], 0.0);
  EXPECT_GE(a.theta_hat_final[0], load - law.K_D * law.boundary_layer / law.Y_f);
  EXPECT_LT(a.theta_hat_final[0], 10.0);
  EXPECT_GE(a.object_contact_fraction, c.contact_min);
  expectPitchFollowsSlope(out, c.start_x, c.angle_deg * kDeg, c.start_x + 0.6);
}

// Measured (vx_rmse / object_contact_fraction, noise on, seed 1; this test, traction.bias_time 4 s and
// cap_slip_speed 0.06, docs/ARCHITECTURE.md "Slopes"): 10 deg 5 kg 0.0033 / 1.000, 5 deg 5 kg 0.0016 / 1.000,
// 10 deg 3 kg from 2 m 0.0053 / 1.000, 5 deg 6 kg from 1 m 0.0012 / 1.000, 12 deg 5 kg 0.0063 / 1.000, 12 deg
// box 0.3 0.0047 / 1.000, 12 deg 6 kg 0.0047 / 1.000, 15 deg 5 kg 0.0081 / 1.000, 15 deg 3 kg 0.0079 / 1.000;
// pos_err_rmse 0.034-0.055.
// History: after wip/slope met wip/robust, wip/arc and wip/patches the 12 and 15 deg cases regressed (main
// a46ad0e: 12 deg 5 kg 0.107, 15 deg 5 kg 0.496, the robot pushed back down the slope). The cause: false
// slips. The traction estimate's slip reference integrates the accelerometer, whose error (0.080 m/s^2 along
// the trunk's z in the sim while walking, noise off) tilts into the horizontal on a slope (0.028 m/s^2 along
// x at 15 deg); the slip measure then read 0.053 m/s with the feet holding, the random-walking sensor bias
// took it past slip_speed 0.06, and each false slip lowered mu_hat, down to mu_min 0.2, below the slope's
// tan 15 deg = 0.27. The merged trust window (0.35) shortened the time the reference is pulled back, which
// raised that reading; the weight estimate and steer changed the margin too (with all three toggled back
// 15 deg 5 kg read 0.062). The slip reference now learns the bias in the trunk's frame (traction.bias_time).
// The earlier known limit (15 deg 5 kg losing the box sideways, contact 0.782 on wip/slope) is gone with it:
// contact 1.000.
INSTANTIATE_TEST_SUITE_P(
    AngleMassStart, SlopePush,
    ::testing::Values(SlopeCase{"push_slope_10deg_5kg", 10.0, 5.0, 1.5, 0.2, 0.9},
                      SlopeCase{"slope_5deg_5kg", 5.0, 5.0, 1.5, 0.2, 0.9},
                      SlopeCase{"slope_10deg_3kg_start2", 10.0, 3.0, 2.0, 0.2, 0.9},
                      SlopeCase{"slope_5deg_6kg_start1", 5.0, 6.0, 1.0, 0.2, 0.9},
                      SlopeCase{"slope_12deg_5kg", 12.0, 5.0, 1.5, 0.2, 0.9},
                      SlopeCase{"slope_12deg_5kg_box0_3", 12.0, 5.0, 1.5, 0.3, 0.9},
                      SlopeCase{"slope_15deg_5kg", 15.0, 5.0, 1.5, 0.2, 0.9},
                      SlopeCase{"slope_12deg_6kg", 12.0, 6.0, 1.5, 0.2, 0.9},
                      SlopeCase{"slope_15deg_3kg", 15.0, 3.0, 1.5, 0.2, 0.9}),
    [](const ::testing::TestParamInfo<SlopeCase>& info) { return std::string(info.param.name); });

namespace {
// The slope scenario without its box: walk up for `up_s` seconds, then back down (walking backwards).
Scenario slopeWalk(double angle_deg, double up_s, double down_s) {
  Scenario s = loadScenario("push_slope");
  s.name = "walk_slope_" + std::to_string(static_cast<int>(angle_deg)) + "deg";
  s.object.enabled = false;
  s.terrain.slope.angle = angle_deg * kDeg;
  s.terrain.slope.start_x = 1.5;
  s.command.resize(2);
  if (down_s > 0.0) {
    CommandSegment back = s.command.back();
    back.t = 1.0 + up_s;
    back.cmd.vx = -0.3;
    s.command.push_back(back);
  }
  s.duration = 1.0 + up_s + down_s;
  s.window_start = down_s > 0.0 ? 1.0 + up_s + 2.0 : 5.0;
  s.window_end = s.duration;
  return s;
}
}  // namespace

// 15 deg, the steepest of the range, up and then down backwards (over the kink back onto flat
// ground). Measured: up vx_rmse 0.0125, down vx_rmse 0.0165 (vx_mean -0.312; f290f08, be0d476). After the
// merges, with the traction reference learning the accelerometer's bias: up 0.0107, down 0.0319 (vx_mean
// -0.300; with traction.bias_time 0 and cap_slip_speed 0.09 down reads 0.0376: the merge's, not the bias's).
TEST(SlopeWalk, UpAndDown15Deg) {
  const double angle = 15.0 * kDeg;
  const Scenario up = slopeWalk(15.0, 9.0, 0.0);
  const std::string out_up = "/tmp/adaptive_locomanip_test_slope/walk_up";
  const Metrics mu = runLogged(up, "adaptive", out_up);
  EXPECT_FALSE(mu.fell);
  EXPECT_LE(mu.vx_rmse, 0.06);
  expectPitchFollowsSlope(out_up, up.terrain.slope.start_x, angle, up.terrain.slope.start_x + 0.6);

  const Scenario both = slopeWalk(15.0, 9.0, 7.0);
  const Metrics md = runLogged(both, "adaptive", "/tmp/adaptive_locomanip_test_slope/walk_down");
  EXPECT_FALSE(md.fell);
  EXPECT_LT(md.vx_mean, 0.0);  // walking down, backwards
  EXPECT_LE(md.vx_rmse, 0.06);
}
