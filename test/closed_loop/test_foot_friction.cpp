// Why stance feet slide on some robot models (docs/ARCHITECTURE.md, "Known limits on the robot matrix"): per
// foot, the force the MPC commanded against the contact force the sim applied, both as a ratio of tangential
// to normal force (max(|fx|, |fy|) / fz, what the square pyramid bounds; the octagon keeps |f_t| / fz under
// mpc.mu; the sim's cone bounds
// hypot(fx, fy) / fz by the ground's mu), the foot's true sliding speed, its leg odometry's error against the
// true trunk velocity, and that error as the estimator weighs it (trust t = contact trust x the sliding-feet
// detector's factor; the filter inflates a foot's noise by 1 + (1 - t) swing_noise_scale and blends in t of
// its measurement). The same with the sim's truth as the detector (t = 0 for every foot sliding faster than
// 5 mm/s) is what a perfect sliding-feet detector could remove (open loop: the run itself is unchanged).
// Per-foot lines: mid-stance only (scheduled stance, contact trust >= 0.9, a true normal force >= 1 N), inside
// the scenario's metrics window. Diagnostic: DISABLED_, run on request with --gtest_also_run_disabled_tests;
// $FOOT_FRICTION_MODEL (a path in the package, default test/models/corners/soft.xml), $FOOT_FRICTION_SCENARIO
// (push_5kg) and $FOOT_FRICTION_LATENCY (s, default 0.001) choose the run (adaptive controller, sim noise on,
// seed 1).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ClosedLoop.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

using namespace adaptive_locomanip;

namespace {

struct FootStats {
  std::vector<double> cmd_pyramid, cmd_cone, true_cone, slip;
  double cmd_fz = 0.0, true_fz = 0.0, cmd_ft = 0.0, true_ft = 0.0, odo_err = 0.0, detector_trust = 0.0;
  double weighted_err = 0.0;  // sum over every trusted stance tick, not only mid-stance
  int n = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double percentile90(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(0.9 * v.size()))];
}

std::string env(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

}  // namespace

TEST(FootFriction, DISABLED_ComparesCommandedAndContactForces) {
  Scenario s = test::loadScenario(env("FOOT_FRICTION_SCENARIO", "push_5kg"));
  s.robot_model = test::sourcePath(env("FOOT_FRICTION_MODEL", "test/models/corners/soft.xml"));
  s.sim = YAML::Node(YAML::NodeType::Map);
  s.sim["command_latency"] = std::stod(env("FOOT_FRICTION_LATENCY", "0.001"));
  PerLeg<FootStats> feet;
  double weight_sum = 0.0, oracle_err = 0.0, oracle_weight = 0.0;
  constexpr double kOracleSlip = 0.005;  // m/s
  RunOptions options;
  options.quiet = true;
  options.on_tick = [&](const MujocoSim& sim, const LocomotionController& c) {
    if (sim.time() < s.window_start || sim.time() > s.window_end) return;
    const EstimationStage& est = c.estimationStage();
    const Vec3 v_true = sim.groundTruth().vel;
    const double scale = c.settings().estimator.swing_noise_scale;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!est.scheduledContact()[leg]) continue;
      const double trust = est.trust()[leg];
      const double odo_err = est.estimator().legVelocities()[leg].x() - v_true.x();
      const double t = trust * c.tractionStage().footTrust()[leg];
      const double w = t / (1.0 + (1.0 - t) * scale);
      feet[leg].weighted_err += w * odo_err;
      weight_sum += w;
      const Vec3 slip_velocity = sim.footSlipVelocity(leg);
      const bool slides = sim.footContactForces()[leg].z() > 0.0 &&
                          std::hypot(slip_velocity.x(), slip_velocity.y()) > kOracleSlip;
      const double t_oracle = slides ? 0.0 : trust;
      const double w_oracle = t_oracle / (1.0 + (1.0 - t_oracle) * scale);
      oracle_err += w_oracle * odo_err;
      oracle_weight += w_oracle;
      const Vec3 fc = c.groundForces()[leg];
      const Vec3 ft = sim.footContactForces()[leg];
      if (trust < 0.9 || ft.z() < 1.0 || fc.z() < 1.0) continue;
      FootStats& f = feet[leg];
      f.cmd_pyramid.push_back(std::max(std::abs(fc.x()), std::abs(fc.y())) / fc.z());
      f.cmd_cone.push_back(std::hypot(fc.x(), fc.y()) / fc.z());
      f.true_cone.push_back(std::hypot(ft.x(), ft.y()) / ft.z());
      const Vec3 sv = sim.footSlipVelocity(leg);
      f.slip.push_back(std::hypot(sv.x(), sv.y()));
      f.cmd_fz += fc.z();
      f.true_fz += ft.z();
      f.cmd_ft += std::hypot(fc.x(), fc.y());
      f.true_ft += std::hypot(ft.x(), ft.y());
      f.odo_err += odo_err;
      f.detector_trust += c.tractionStage().footTrust()[leg];
      ++f.n;
    }
  };
  const Metrics m = ScenarioRunner::run(s, options);
  EXPECT_TRUE(m.completed) << m.error;
  std::printf("%s on %s, latency %s s: pos_err_rmse %.4f est_vx_rmse %.4f\n", s.name.c_str(), s.robot_model.c_str(),
              env("FOOT_FRICTION_LATENCY", "0.001").c_str(), m.pos_err_rmse, m.est_vx_rmse);
  const char* names[] = {"FR", "FL", "RR", "RL"};
  double bias = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const FootStats& f = feet[leg];
    ASSERT_GT(f.n, 0) << names[leg] << ": no mid-stance tick";
    bias += f.weighted_err / weight_sum;
    std::printf(
        "%s: n %d | fz cmd %.1f true %.1f N | |ft| cmd %.1f true %.1f N | cmd max(|fx|,|fy|)/fz med %.2f, "
        "|ft|/fz med %.2f | true |ft|/fz med %.2f p90 %.2f | slip med %.4f p90 %.4f m/s | odometry vx err %+.4f "
        "m/s | detector trust %.2f | weighted vx err %+.4f\n",
        names[leg], f.n, f.cmd_fz / f.n, f.true_fz / f.n, f.cmd_ft / f.n, f.true_ft / f.n, median(f.cmd_pyramid),
        median(f.cmd_cone), median(f.true_cone), percentile90(f.true_cone), median(f.slip), percentile90(f.slip),
        f.odo_err / f.n, f.detector_trust / f.n, f.weighted_err / weight_sum);
  }
  std::printf("odometry vx bias as the filter weighs it: %+.4f m/s; with the truth as the detector: %+.4f m/s\n", bias,
              oracle_err / oracle_weight);
}
