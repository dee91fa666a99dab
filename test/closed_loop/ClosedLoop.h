#pragma once
// Helpers for closed-loop tests: they run scenarios through the same ScenarioRunner as
// scripts/run_scenario (sim + estimator + gait + adaptive force + MPC + leg control, in lockstep).
#include <gtest/gtest.h>

#include <string>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"

namespace adaptive_locomanip {
namespace test {

inline Scenario loadScenario(const std::string& name) {
  return Scenario::load(sourcePath("config/scenarios/" + name + ".yaml"), ScenarioRunner::defaultRobotModelPath());
}

inline Metrics runScenario(const Scenario& s, const std::string& controller) {
  RunOptions options;
  options.controller = controller;
  options.quiet = true;
  const Metrics m = ScenarioRunner::run(s, options);
  std::printf("[metrics] %s/%s: fell=%d vx_des=%.3f vx_rmse=%.4f vx_mean=%.4f pos_err_rmse=%.4f est_vx_rmse=%.4f "
              "lateral=%.4f yaw_rate_rmse=%.4f m_hat=%.3f theta0=%.2f obj=%.2f m rtf=%.1f\n",
              s.name.c_str(), controller.c_str(), m.fell, m.vx_des, m.vx_rmse, m.vx_mean, m.pos_err_rmse,
              m.est_vx_rmse, m.lateral_vel_rmse, m.yaw_rate_rmse, m.mass_hat_final,
              m.theta_hat_final.empty() ? 0.0 : m.theta_hat_final[0], m.object_displacement_m, m.realtime_factor);
  return m;
}

inline std::string splitModelPath() { return sourcePath("test/models/a1_urdf_split.xml"); }

}  // namespace test
}  // namespace adaptive_locomanip
