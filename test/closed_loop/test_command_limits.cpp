// The cmd_vel limits of config/controller.yaml `safety:` are ones the controller can follow: a step to
// each limit, trotting with the sim's noise and latency on, is tracked without a fall, with the
// bridge's safety layer (BridgeCore, config/hardware.yaml) in the loop in Walk and never tripping.
// DISABLED_Sweep is the measurement the limits came from (run it with --gtest_also_run_disabled_tests).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "ClosedLoop.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/hardware/BridgeCore.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

using namespace adaptive_locomanip;

namespace {

constexpr double kStepTime = 1.0;  // s, the command steps here from standing
constexpr double kHoldTime = 4.0;  // s at the command after the acceleration ramp (window)

struct LoopStats {
  double max_power = 0.0;          // W, sum |tau dq| of the command at the measured state
  double min_joint_margin = 1e9;   // rad, closest any measured joint came to its range's end
  double max_torque = 0.0;         // N m, predicted, after the bridge's limits
  long torque_clamps = 0;
  std::string bridge_fault;        // the BridgeCore's reason if it left Walk
};

ControllerSettings controllerSettings() {
  return ControllerSettings::load(yaml::loadFile(test::sourcePath("config/controller.yaml")), "trot");
}

// Trot from standing, step to `cmd` at kStepTime, hold it for kHoldTime after the ramp.
Scenario stepScenario(const VelocityCommand& cmd, const ControllerSettings& cs) {
  Scenario s = test::loadScenario("trot");
  const double ramp = std::max(std::max(std::abs(cmd.vx), std::abs(cmd.vy)) / cs.trajectory.max_accel,
                               std::abs(cmd.yaw_rate) / cs.trajectory.max_yaw_accel);
  s.command = {{0.0, {}}, {kStepTime, cmd}};
  s.window_start = kStepTime + ramp + 0.5;
  s.window_end = s.window_start + kHoldTime;
  s.duration = s.window_end;
  char name[96];
  std::snprintf(name, sizeof(name), "step_vx%.2f_vy%.2f_yaw%.2f", cmd.vx, cmd.vy, cmd.yaw_rate);
  s.name = name;
  return s;
}

// Runs the scenario with the BridgeCore between controller and sim: stand-up requested at t = 0 from
// the sim's standing start (its duration shortened to one tick: the sim starts in the stand pose),
// Walk on the next tick; from then on every controller command goes through it.
Metrics runThroughBridge(const Scenario& s, const std::string& controller, LoopStats* stats,
                         std::function<void(const MujocoSim&, const LocomotionController&)> on_tick = {}) {
  const RobotParams params = RobotParams::load(test::sourcePath("config/a1.yaml"));
  HardwareSettings hw = HardwareSettings::loadFile(test::sourcePath("config/hardware.yaml"), params);
  hw.stand_up.duration = 0.001;
  BridgeCore bridge(hw);
  bool walking = false;
  RunOptions options;
  options.controller = controller;
  options.quiet = true;
  options.on_tick = std::move(on_tick);
  options.command_filter = [&](double t, const LowState& state, const LowCmd& cmd) {
    if (!walking && bridge.mode() == BridgeMode::Passive) {
      bridge.tick(t, state, &cmd, t);
      bridge.request(BridgeMode::StandUp, t);
      return cmd;  // the controller's own first tick
    }
    if (!walking && bridge.mode() == BridgeMode::StandUp) {
      bridge.tick(t, state, &cmd, t);
      walking = bridge.request(BridgeMode::Walk, t).accepted;
      return cmd;
    }
    const LowCmd out = bridge.tick(t, state, &cmd, t);
    if (bridge.mode() != BridgeMode::Walk && stats->bridge_fault.empty()) {
      stats->bridge_fault = bridge.status().last_reason;
    }
    stats->max_power = std::max(stats->max_power, bridge.status().limits.power);
    stats->torque_clamps = bridge.status().torque_clamps;
    for (int i = 0; i < kNumJoints; ++i) {
      stats->max_torque = std::max(stats->max_torque, std::abs(predictedTorque(out.motor[i], state.q[i], state.dq[i])));
      stats->min_joint_margin = std::min({stats->min_joint_margin, state.q[i] - hw.limits.joint_min[i],
                                          hw.limits.joint_max[i] - state.q[i]});
    }
    return out;
  };
  const Metrics m = ScenarioRunner::run(s, options);
  std::printf("[limits] %s/%s: fell=%d vx_des=%.3f vx_mean=%.3f vx_rmse=%.3f lateral=%.3f yaw_rmse=%.3f "
              "max_power=%.0f W max_torque=%.1f clamps=%ld joint_margin=%.3f bridge=%s\n",
              s.name.c_str(), controller.c_str(), m.fell, m.vx_des, m.vx_mean, m.vx_rmse, m.lateral_vel_rmse,
              m.yaw_rate_rmse, stats->max_power, stats->max_torque, stats->torque_clamps, stats->min_joint_margin,
              stats->bridge_fault.empty() ? "walk" : stats->bridge_fault.c_str());
  return m;
}

}  // namespace

// The same without the bridge (the controller alone against the sim).
Metrics runAlone(const Scenario& s, const std::string& controller) {
  RunOptions options;
  options.controller = controller;
  options.quiet = true;
  const Metrics m = ScenarioRunner::run(s, options);
  std::printf("[alone]  %s/%s: fell=%d vx_des=%.3f vx_mean=%.3f vx_rmse=%.3f lateral=%.3f yaw_rmse=%.3f\n",
              s.name.c_str(), controller.c_str(), m.fell, m.vx_des, m.vx_mean, m.vx_rmse, m.lateral_vel_rmse,
              m.yaw_rate_rmse);
  return m;
}

// Lets the sweep go past the shipped limits.
Scenario unlimited(Scenario s) {
  s.controller["safety"]["max_abs_vx"] = 5.0;
  s.controller["safety"]["max_abs_vy"] = 5.0;
  s.controller["safety"]["max_abs_yaw_rate"] = 5.0;
  return s;
}

TEST(CommandLimits, DISABLED_SweepBeyond) {
  const ControllerSettings cs = controllerSettings();
  std::vector<VelocityCommand> cmds = {{1.1, 0.0, 0.0}, {1.2, 0.0, 0.0}, {1.4, 0.0, 0.0}, {0.0, 1.1, 0.0},
                                       {0.0, 0.0, 3.0}, {0.8, 0.4, 1.0}, {0.7, 0.4, 1.0}, {0.6, 0.5, 1.0},
                                       {0.6, 0.4, 1.5}, {0.6, 0.4, 1.0}};
  for (const VelocityCommand& c : cmds) {
    const Scenario s = unlimited(stepScenario(c, cs));
    LoopStats stats;
    runThroughBridge(s, "adaptive", &stats);
  }
}

TEST(CommandLimits, DISABLED_Sweep) {
  const ControllerSettings cs = controllerSettings();
  std::vector<VelocityCommand> cmds;
  for (double v : {0.6, 0.8, 1.0, 1.2, 1.4}) cmds.push_back({v, 0.0, 0.0});
  for (double v : {-0.4, -0.6, -0.8, -1.0}) cmds.push_back({v, 0.0, 0.0});
  for (double v : {0.3, 0.5, 0.7, 0.9}) cmds.push_back({0.0, v, 0.0});
  for (double w : {1.0, 1.5, 2.0}) cmds.push_back({0.0, 0.0, w});
  for (const VelocityCommand& c : cmds) {
    LoopStats stats;
    runThroughBridge(unlimited(stepScenario(c, cs)), "adaptive", &stats);
  }
}

// The shipped limits, all three axes at once: the box's corners (the hardest commands it admits) are
// followed without a fall and without the bridge stepping in. Measured (adaptive, noise on, seed 1):
//   ( 0.5,  0.3,  0.8): speed 0.592 of 0.583, lateral 0.027, yaw 0.025, 0 clamps, 274 W, knee 0.34 clear
//   (-0.5, -0.3, -0.8): speed 0.591,          lateral 0.009, yaw 0.054, 0 clamps, 247 W, knee 0.35
//   ( 0.5, -0.3,  0.8): speed 0.606,          lateral 0.006, yaw 0.027, 2 clamps, 382 W, knee 0.41
// The fast corner sits near its bounds (main b7d4747, DISABLED_CornerTrace, which runs it as this test does:
// square 0.607 / lateral 0.073, octagon 0.619 / 0.104 > 0.1). Why (docs/ARCHITECTURE.md "Keeping the box"):
// the step's ramp leaves the MPC behind, the adaptive law learns that lag as a constant force (Y_f theta_hat_x
// 21 / 27 N, no object; the dead zone keeps it after the ramp), which engages the heading steer
// (adaptive.steer_min_push_force 20 N) from 1.35 s to 2.1 / 2.5 s, and the steer runs the robot sideways at
// heading_steer_gain x the turn's yaw lag (-0.03 to -0.1 rad). With the steer off (CORNER_STEER_GAIN=0):
// 0.597 / 0.008 and 0.597 / 0.009.
TEST(CommandLimits, CornersOfTheLimitsAreFollowedWithoutAFallThroughTheBridge) {
  const ControllerSettings cs = controllerSettings();
  const SafetySettings& lim = cs.safety;
  const RobotParams params = RobotParams::load(test::sourcePath("config/a1.yaml"));
  const HardwareSettings hw = HardwareSettings::loadFile(test::sourcePath("config/hardware.yaml"), params);
  for (const VelocityCommand& c : {VelocityCommand{lim.max_abs_vx, lim.max_abs_vy, lim.max_abs_yaw_rate},
                                   VelocityCommand{-lim.max_abs_vx, -lim.max_abs_vy, -lim.max_abs_yaw_rate},
                                   VelocityCommand{lim.max_abs_vx, -lim.max_abs_vy, lim.max_abs_yaw_rate}}) {
    LoopStats stats;
    const Metrics m = runThroughBridge(stepScenario(c, cs), "adaptive", &stats);
    EXPECT_TRUE(m.completed) << m.error;
    EXPECT_FALSE(m.fell);
    EXPECT_NEAR(m.vx_mean, m.vx_des, 0.05 * m.vx_des);  // along the commanded direction
    EXPECT_LE(m.lateral_vel_rmse, 0.1);                 // 0.7 corner: 0.31 (not followed)
    EXPECT_LE(m.yaw_rate_rmse, 0.1);
    EXPECT_EQ(stats.bridge_fault, "");
    EXPECT_LT(stats.max_power, hw.limits.power_limit);
    EXPECT_GT(stats.min_joint_margin, 0.15);            // the knee clear of its stop
  }
}

// Diagnostic of the fast corner (0.5, -0.3, 0.8) through the bridge, as the test above runs it, with the
// pyramid $CORNER_PYRAMID (square | inscribed | octagon; default the config's) and adaptive.heading_steer_gain
// $CORNER_STEER_GAIN (default the config's): every 10th tick to $CORNER_LOG (csv) the true velocity along and
// across the commanded direction (the metrics' d, at the desired yaw), the true, estimated and desired
// velocity in the desired heading frame, the yaw error, the adaptive law's state, the MPC's mu and mean
// iterations, and per foot the commanded force (world), its ratio in the pyramid's own measure (pyramidRatio
// over mu: 1 = on the pyramid; flat ground, so the terrain frame is the world's) and the sim's contact force
// and slip speed. Run with --gtest_also_run_disabled_tests.
TEST(CommandLimits, DISABLED_CornerTrace) {
  const ControllerSettings cs = controllerSettings();
  const VelocityCommand cmd{cs.safety.max_abs_vx, -cs.safety.max_abs_vy, cs.safety.max_abs_yaw_rate};
  Scenario s = stepScenario(cmd, cs);
  const char* pyramid = std::getenv("CORNER_PYRAMID");
  if (pyramid) s.controller["mpc"]["friction_pyramid"] = std::string(pyramid);
  const char* gain = std::getenv("CORNER_STEER_GAIN");
  if (gain) s.controller["adaptive"]["heading_steer_gain"] = std::stod(gain);
  const char* path = std::getenv("CORNER_LOG");
  FILE* log = path ? std::fopen(path, "w") : nullptr;
  if (log) {
    std::fprintf(log,
                 "t,v_fwd,v_lat,vh_x,vh_y,est_vh_x,est_vh_y,des_vh_x,des_vh_y,yaw_err,yaw_rate,theta_x,theta_y,"
                 "Fb_x,Fb_y,s_x,s_y,e_x,e_y,mu,iters");
    for (const char* leg : {"FR", "FL", "RR", "RL"}) {
      std::fprintf(log, ",c_%s,fx_%s,fy_%s,fz_%s,ratio_%s,tfz_%s,tft_%s,slip_%s", leg, leg, leg, leg, leg, leg, leg,
                   leg);
    }
    std::fprintf(log, "\n");
  }
  const ControllerSettings run_cs = ScenarioRunner::controllerSettings(s, RunOptions{});
  long tick = 0, last_iters = 0, last_solves = 0;
  LoopStats stats;
  const Metrics m = runThroughBridge(s, "adaptive", &stats, [&](const MujocoSim& sim, const LocomotionController& c) {
    if (!log || tick++ % 10 != 0) return;
    const GroundTruth truth = sim.groundTruth();
    const DesiredSample d = c.desired().sample();
    const Vec3 dir = Eigen::AngleAxisd(d.yaw, Vec3::UnitZ()) * Vec3(cmd.vx, cmd.vy, 0.0).normalized();
    const Vec3 across = Vec3::UnitZ().cross(dir);
    const Mat3 R = truth.quat.toRotationMatrix();
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    const AdaptiveState& a = c.adaptiveState();
    const MpcStats& ms = c.mpcStats();
    const double iters =
        ms.solves > last_solves ? double(ms.iterations_total - last_iters) / (ms.solves - last_solves) : 0.0;
    last_iters = ms.iterations_total;
    last_solves = ms.solves;
    const Mat3 Rt = Eigen::AngleAxisd(d.yaw, Vec3::UnitZ()).toRotationMatrix().transpose();
    const Vec3 vh = Rt * truth.vel, est_vh = Rt * c.estimate().vel, des_vh = Rt * d.velocity;
    std::fprintf(log,
                 "%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%.2f,%.2f,%.4f,%.4f,%.4f,%.4f,"
                 "%.3f,%.2f",
                 sim.time(), truth.vel.dot(dir), truth.vel.dot(across), vh.x(), vh.y(), est_vh.x(), est_vh.y(),
                 des_vh.x(), des_vh.y(), std::remainder(yaw - d.yaw, 2.0 * M_PI), (R * truth.omega_body).z(),
                 a.theta_hat.x(), a.theta_hat.y(), a.F_b.x(), a.F_b.y(), a.s.x(), a.s.y(), a.e.x(), a.e.y(),
                 c.mpc().lastInput().mu, iters);
    const double mu = c.mpc().lastInput().mu > 0.0 ? c.mpc().lastInput().mu : run_cs.mpc.mu;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 f = c.groundForces()[leg];
      const Vec3 ft = sim.footContactForces()[leg];
      const Vec3 sv = sim.footSlipVelocity(leg);
      std::fprintf(log, ",%d,%.2f,%.2f,%.2f,%.3f,%.2f,%.2f,%.4f", c.contact()[leg] ? 1 : 0, f.x(), f.y(), f.z(),
                   pyramidRatio(run_cs.mpc.pyramid, f) / mu, ft.z(), std::hypot(ft.x(), ft.y()),
                   std::hypot(sv.x(), sv.y()));
    }
    std::fprintf(log, "\n");
  });
  if (log) std::fclose(log);
  EXPECT_TRUE(m.completed) << m.error;
}

// The paper's push through the bridge: the safety layer lets the whole run through (no fault, power
// and knee well inside their limits) and the push is as good as without it (test_pushing's bounds).
// Measured: vx_rmse 0.006, max power 397 W, knee 0.44 rad clear; 412 motor-ticks torque-clamped (the
// stance legs ask for more than 33.5 N m while pushing; without the bridge the sim's motors saturate).
TEST(CommandLimits, PushFiveKilogramsThroughTheBridge) {
  const RobotParams params = RobotParams::load(test::sourcePath("config/a1.yaml"));
  const HardwareSettings hw = HardwareSettings::loadFile(test::sourcePath("config/hardware.yaml"), params);
  LoopStats stats;
  const Metrics m = runThroughBridge(test::loadScenario("push_5kg"), "adaptive", &stats);
  EXPECT_TRUE(m.completed) << m.error;
  EXPECT_FALSE(m.fell);
  EXPECT_LE(m.vx_rmse, 0.05);
  EXPECT_LE(m.pos_err_rmse, 0.10);
  EXPECT_GT(m.object_displacement_m, 0.8 * 0.3 * (m.sim_time_s - 2.0));
  EXPECT_EQ(stats.bridge_fault, "");
  EXPECT_LT(stats.max_power, 0.5 * hw.limits.power_limit);
  EXPECT_GT(stats.min_joint_margin, 0.15);
}

TEST(CommandLimits, TheCommandThatUsedToFallIsRefused) {
  // Issue 11: vx = 1.4 m/s was inside the old limit (1.5) and fell.
  const ControllerSettings cs = controllerSettings();
  const RobotParams params = RobotParams::load(test::sourcePath("config/a1.yaml"));
  LocomotionController c(params, cs);
  try {
    c.setCommand({1.4, 0.0, 0.0});
    ADD_FAILURE() << "vx 1.4 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "command.vx");
  }
  // Accepted up to the limits (their sign both ways).
  c.setCommand({-cs.safety.max_abs_vx, cs.safety.max_abs_vy, -cs.safety.max_abs_yaw_rate});
}
