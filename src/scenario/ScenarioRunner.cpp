#include "adaptive_locomanip/scenario/ScenarioRunner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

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

BodyState bodyStateFromTruth(const GroundTruth& g, const LowState& low, const LegKinematics& kin) {
  BodyState b;
  b.pos = g.pos;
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

}  // namespace

Metrics ScenarioRunner::run(const Scenario& scenario, const RunOptions& options) {
  const ControllerSettings settings = controllerSettings(scenario, options);
  const RobotParams params =
      RobotParams::load(options.robot_params_path.empty() ? defaultRobotParamsPath() : options.robot_params_path);

  const SimSettings sim_settings = simSettings(scenario, options, params);
  MujocoSim sim(scenario.robot_model, scenario.terrain, scenario.object, params, sim_settings);
  sim.reset();

  LocomotionController controller(params, settings);
  // Validate every command against the controller's limits before running.
  for (std::size_t i = 0; i < scenario.command.size(); ++i) {
    try {
      controller.setCommand(scenario.command[i].cmd);
    } catch (const ConfigError& e) {
      throw ConfigError("command[" + std::to_string(i) + "]." + e.field().substr(e.field().find('.') + 1),
                        std::string(e.what()).substr(e.field().size() + 2));
    }
  }
  RobotIo& robot = sim;  // the controller side sees the robot only through this
  controller.reset(robot.read());

  std::ofstream log;
  if (!options.out_dir.empty()) {
    fs::create_directories(options.out_dir);
    log.open(fs::path(options.out_dir) / "log.csv");
    log << std::setprecision(6);
    writeRunLogHeader(log);
  }

  Metrics m;
  m.scenario = scenario.name;
  m.controller = options.controller;
  m.has_object = scenario.object.enabled;
  m.robot_mass_sim_kg = sim.totalRobotMass();
  MetricsRecorder recorder(scenario.terrain, scenario.window_start, scenario.window_end, settings.dt, scenario.object);

  if (options.state_source != "estimator" && options.state_source != "ground_truth") {
    throw ConfigError("--state-source", "must be estimator or ground_truth");
  }
  const bool use_truth = options.state_source == "ground_truth";
  const LegKinematics kinematics(params);
  const long ticks = std::lround(scenario.duration / settings.dt);
  const auto wall_start = std::chrono::steady_clock::now();
  VelocityCommand current{};
  long tick = 0;
  try {
    for (; tick < ticks; ++tick) {
      const double t = tick * settings.dt;
      const VelocityCommand c = scenario.commandAt(t);
      if (c.vx != current.vx || c.vy != current.vy || c.yaw_rate != current.yaw_rate) {
        controller.setCommand(c);
        current = c;
      }
      const long solves_before = controller.mpcStats().solves;
      const LowState low = robot.read();
      BodyState truth_state;
      if (use_truth) truth_state = bodyStateFromTruth(sim.groundTruth(), low, kinematics);
      const LowCmd cmd = controller.update(low, use_truth ? &truth_state : nullptr);
      if (options.on_mpc_problem && controller.mpcStats().solves != solves_before) {
        options.on_mpc_problem(controller.mpc());
      }
      robot.write(options.command_filter ? options.command_filter(t, low, cmd) : cmd);
      robot.advance();

      MetricsSample sample;
      sample.t = sim.time();
      sample.truth = sim.groundTruth();
      sample.estimate = controller.estimate();
      sample.desired_pos = controller.desired().position();
      sample.desired_yaw = controller.desired().yaw();
      sample.command = current;
      recorder.record(sample);

      if (log.is_open() && tick % options.log_every == 0) {
        RunLogRow row;
        row.t = sample.t;
        row.truth = sample.truth;
        row.forward_velocity_mean = recorder.forwardVelocityMean();
        row.estimate = sample.estimate;
        row.desired.position = sample.desired_pos;
        row.desired.yaw = sample.desired_yaw;
        row.desired.velocity = controller.desired().velocity();
        row.desired.command = current;
        row.adaptive = controller.adaptiveState();
        row.F_b_world = controller.manipulationForceWorld();
        row.ground_forces = controller.groundForces();
        row.contact = controller.contact();
        row.foot_force = low.foot_force;
        row.fallen = controller.mode() != ControlMode::Walking;
        writeRunLogRow(log, row);
      }
    }
    m.completed = true;
  } catch (const std::runtime_error& e) {
    m.completed = false;
    m.error = e.what();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  m.sim_time_s = tick * settings.dt;
  m.wall_time_s = wall;
  m.realtime_factor = wall > 0.0 ? m.sim_time_s / wall : 0.0;
  recorder.finish(&m);
  const AdaptiveState& a = controller.adaptiveState();
  m.mass_hat_final = a.m_hat;
  for (int i = 0; i < 3; ++i) {
    if (settings.adaptive.active_axes[i] > 0.5) m.theta_hat_final.push_back(a.theta_hat[i]);
  }
  const MpcStats& st = controller.mpcStats();
  m.mpc_solves = st.solves;
  m.mpc_failures = st.failures;
  m.mpc_solve_ms_p50 = st.solve_ms.percentile(0.5);
  m.mpc_solve_ms_p99 = st.solve_ms.percentile(0.99);
  m.mpc_solve_ms_max = st.solve_ms.max();
  m.mpc_iters_mean = st.itersMean();

  if (!options.out_dir.empty()) {
    std::ofstream(fs::path(options.out_dir) / "metrics.json") << m.toJson();
  }
  return m;
}

}  // namespace adaptive_locomanip
