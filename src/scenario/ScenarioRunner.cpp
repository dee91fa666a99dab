#include "adaptive_locomanip/scenario/ScenarioRunner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "adaptive_locomanip/common/PackagePaths.h"
#include "adaptive_locomanip/common/Rotation.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/scenario/RunLog.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

namespace adaptive_locomanip {

namespace fs = std::filesystem;

std::string ScenarioRunner::defaultConfigPath() {
  return packageFile("config/controller.yaml");
}
std::string ScenarioRunner::defaultRobotParamsPath() {
  return packageFile("config/a1.yaml");
}
std::string ScenarioRunner::defaultRobotModelPath() {
  return packageFile("mjcf/a1.xml");
}
std::string ScenarioRunner::defaultSimConfigPath() {
  return packageFile("config/sim.yaml");
}

ControllerSettings ScenarioRunner::controllerSettings(const Scenario& scenario, const RunOptions& options) {
  const std::string config = options.config_path.empty() ? defaultConfigPath() : options.config_path;
  ControllerSettings s = loadControllerSettings(config, scenario.controller, scenario.gait, options.controller);
  // A run shorter than one control tick never produces the tick that ends it.
  if (scenario.duration < s.dt) {
    throw ConfigError("duration", "must be at least one control tick (control.dt = " + std::to_string(s.dt) +
                                      " s), got " + std::to_string(scenario.duration));
  }
  return s;
}

SimSettings ScenarioRunner::simSettings(const Scenario& scenario, const RunOptions& options,
                                        const RobotParams& params) {
  return simSettings(scenario, options.sim_config_path, params, controllerSettings(scenario, options).dt);
}

SimSettings ScenarioRunner::simSettings(const Scenario& scenario, const std::string& sim_config_path,
                                        const RobotParams& params, double control_dt) {
  const std::string path = sim_config_path.empty() ? defaultSimConfigPath() : sim_config_path;
  const YAML::Node base = yaml::child(yaml::loadFile(path), "", "sim");
  const YAML::Node merged = mergeConfig(base, scenario.sim, "sim", "config/sim.yaml");
  SimSettings s = SimSettings::load(merged, "sim", control_dt);
  s.torque_limit = params.torque_limit;
  return s;
}

namespace {

// Every robot's controller starts its odometry where the robot stands: the estimator's horizontal origin
// is its reset position and its heading the IMU's (world) heading, so a robot's estimates and desired
// trajectory are the world's shifted by its start position. Metrics and logs are in the world frame.
Vec3 startOffset(const RobotPlacement& p) { return Vec3(p.x, p.y, 0.0); }

Vec3 toWorld(const Vec3& v, const Vec3& offset) { return offset.isZero() ? v : Vec3(v + offset); }

BodyState bodyStateFromTruth(const GroundTruth& g, const LowState& low, const LegKinematics& kin, const Vec3& offset) {
  BodyState b;
  b.pos = offset.isZero() ? g.pos : Vec3(g.pos - offset);
  b.vel = g.vel;
  b.quat = g.quat;
  b.R = g.quat.toRotationMatrix();
  b.rpy = rpyFromRotation(b.R);
  b.omega_body = g.omega_body;
  b.omega_world = b.R * g.omega_body;
  kin.footStates(low.q, low.dq, &b.foot_pos_body, &b.foot_vel_body);
  for (int leg = 0; leg < kNumLegs; ++leg) b.foot_pos_world[leg] = b.pos + b.R * b.foot_pos_body[leg];
  return b;
}

// One robot of the run: its own controller (adaptive layer, MPC, estimator), metrics and log.
struct RobotRun {
  RobotRun(const RobotParams& params, const ControllerSettings& settings, const Scenario& scenario)
      : controller(params, settings),
        recorder(scenario.terrain, scenario.window_start, scenario.window_end, settings.dt, scenario.object) {}
  LocomotionController controller;
  MetricsRecorder recorder;
  std::ofstream log;
  VelocityCommand current{};
  Vec3 offset = Vec3::Zero();
  PerLeg<double> foot_force{};  // as the controller saw them this tick (log.csv)
  Metrics metrics;
};

// The command list's first bad command as a ConfigError naming it (`field`[i].vx ...).
void validateCommands(LocomotionController& controller, const std::vector<CommandSegment>& command,
                      const std::string& field) {
  for (std::size_t i = 0; i < command.size(); ++i) {
    try {
      controller.setCommand(command[i].cmd);
    } catch (const ConfigError& e) {
      throw ConfigError(field + "[" + std::to_string(i) + "]." + e.field().substr(e.field().find('.') + 1),
                        std::string(e.what()).substr(e.field().size() + 2));
    }
  }
}

}  // namespace

Metrics ScenarioRunner::run(const Scenario& scenario, const RunOptions& options) {
  const ControllerSettings settings = controllerSettings(scenario, options);
  const RobotParams params =
      RobotParams::load(options.robot_params_path.empty() ? defaultRobotParamsPath() : options.robot_params_path);

  const SimSettings sim_settings = simSettings(scenario, options, params);
  const std::size_t n_robots = scenario.robots.size();
  if (n_robots == 0) throw ConfigError("robots", "the scenario has no robot");
  if (n_robots > 1 && (options.command_filter || options.on_mpc_problem)) {
    throw ConfigError("robots", "a command filter or MPC recorder runs with one robot only, the scenario has " +
                                    std::to_string(n_robots));
  }
  MujocoSim sim(scenario.robot_model, scenario.terrain, scenario.object, params, sim_settings, scenario.placements());
  sim.reset();

  std::vector<std::unique_ptr<RobotRun>> robots;
  for (std::size_t r = 0; r < n_robots; ++r) {
    robots.push_back(std::make_unique<RobotRun>(params, settings, scenario));
    RobotRun& rr = *robots.back();
    // Validate every command against the controller's limits before running.
    validateCommands(rr.controller, scenario.robotCommand(r),
                     scenario.robots[r].own_command ? "robots[" + std::to_string(r) + "].command" : "command");
    rr.offset = startOffset(scenario.robots[r].placement);
    rr.controller.reset(sim.read(static_cast<int>(r)));  // the controller side sees only its robot's LowState
  }

  if (!options.out_dir.empty()) {
    fs::create_directories(options.out_dir);
    for (std::size_t r = 0; r < n_robots; ++r) {
      // log.csv is the first robot's (CONTRACT.md); the others' are log_<name>.csv beside it.
      const std::string file = r == 0 ? "log.csv" : "log_" + scenario.robots[r].placement.name + ".csv";
      robots[r]->log.open(fs::path(options.out_dir) / file);
      robots[r]->log << std::setprecision(6);
      writeRunLogHeader(robots[r]->log);
    }
  }

  for (std::size_t r = 0; r < n_robots; ++r) {
    Metrics& m = robots[r]->metrics;
    m.scenario = scenario.name;
    m.controller = options.controller;
    m.has_object = scenario.object.enabled;
    m.robot_mass_sim_kg = sim.totalRobotMass(static_cast<int>(r));
    m.robot = scenario.robots[r].placement.name;
  }

  if (options.state_source != "estimator" && options.state_source != "ground_truth") {
    throw ConfigError("--state-source", "must be estimator or ground_truth");
  }
  const bool use_truth = options.state_source == "ground_truth";
  const LegKinematics kinematics(params);
  const long ticks = std::lround(scenario.duration / settings.dt);
  const auto wall_start = std::chrono::steady_clock::now();
  long tick = 0;
  bool completed = false;
  std::string error;
  try {
    for (; tick < ticks; ++tick) {
      const double t = tick * settings.dt;
      for (std::size_t r = 0; r < n_robots; ++r) {
        RobotRun& rr = *robots[r];
        const int id = static_cast<int>(r);
        const VelocityCommand c = scenario.commandAt(t, r);
        if (c.vx != rr.current.vx || c.vy != rr.current.vy || c.yaw_rate != rr.current.yaw_rate) {
          rr.controller.setCommand(c);
          rr.current = c;
        }
        const long solves_before = rr.controller.mpcStats().solves;
        const LowState low = sim.read(id);
        rr.foot_force = low.foot_force;
        BodyState truth_state;
        if (use_truth) truth_state = bodyStateFromTruth(sim.groundTruth(id), low, kinematics, rr.offset);
        const LowCmd cmd = rr.controller.update(low, use_truth ? &truth_state : nullptr);
        if (options.on_mpc_problem && rr.controller.mpcStats().solves != solves_before) {
          options.on_mpc_problem(rr.controller.mpc());
        }
        sim.write(id, options.command_filter ? options.command_filter(t, low, cmd) : cmd);
      }
      sim.advance();

      for (std::size_t r = 0; r < n_robots; ++r) {
        RobotRun& rr = *robots[r];
        const LocomotionController& controller = rr.controller;
        MetricsSample sample;
        sample.t = sim.time();
        sample.truth = sim.groundTruth(static_cast<int>(r));
        sample.estimate = controller.estimate();
        sample.estimate.pos = toWorld(sample.estimate.pos, rr.offset);
        sample.desired_pos = toWorld(controller.desired().position(), rr.offset);
        sample.desired_yaw = controller.desired().yaw();
        sample.command = rr.current;
        rr.recorder.record(sample);
        if (r == 0 && options.on_tick) options.on_tick(sim, controller);

        if (rr.log.is_open() && tick % options.log_every == 0) {
          RunLogRow row;
          row.t = sample.t;
          row.truth = sample.truth;
          row.forward_velocity_mean = rr.recorder.forwardVelocityMean();
          row.estimate = sample.estimate;
          row.desired.position = sample.desired_pos;
          row.desired.yaw = sample.desired_yaw;
          row.desired.velocity = controller.desired().velocity();
          row.desired.command = rr.current;
          row.adaptive = controller.adaptiveState();
          row.F_b_world = controller.manipulationForceWorld();
          row.ground_forces = controller.groundForces();
          row.contact = controller.contact();
          row.foot_force = rr.foot_force;
          row.fallen = controller.mode() != ControlMode::Walking;
          row.traction_mu = controller.traction().mu;
          row.slip = controller.traction().slip;
          row.slip_drift = controller.traction().drift;
          row.terrain_pitch = controller.terrain().bodyPitch(sample.estimate.rpy.z());
          row.weight_ratio = controller.weight().ratio();
          writeRunLogRow(rr.log, row);
        }
      }
    }
    completed = true;
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  for (std::size_t r = 0; r < n_robots; ++r) {
    RobotRun& rr = *robots[r];
    Metrics& m = rr.metrics;
    m.completed = completed;
    m.error = error;
    m.sim_time_s = tick * settings.dt;
    m.wall_time_s = wall;
    m.realtime_factor = wall > 0.0 ? m.sim_time_s / wall : 0.0;
    rr.recorder.finish(&m);
    const AdaptiveState& a = rr.controller.adaptiveState();
    m.mass_hat_final = a.m_hat;
    for (int i = 0; i < 3; ++i) {
      if (settings.adaptive.active_axes[i] > 0.5) m.theta_hat_final.push_back(a.theta_hat[i]);
    }
    const MpcStats& st = rr.controller.mpcStats();
    m.mpc_solves = st.solves;
    m.mpc_failures = st.failures;
    m.mpc_solve_ms_p50 = st.solve_ms.percentile(0.5);
    m.mpc_solve_ms_p99 = st.solve_ms.percentile(0.99);
    m.mpc_solve_ms_max = st.solve_ms.max();
    m.mpc_iters_mean = st.itersMean();
  }
  // The first robot's keys at the top level; with `robots:` every robot's under "robots" (CONTRACT.md).
  Metrics m = robots.front()->metrics;
  if (scenario.robots_given) {
    for (const auto& rr : robots) m.robots.push_back(rr->metrics);
  }

  if (!options.out_dir.empty()) {
    std::ofstream(fs::path(options.out_dir) / "metrics.json") << m.toJson();
  }
  return m;
}

}  // namespace adaptive_locomanip
