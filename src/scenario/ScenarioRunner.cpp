#include "adaptive_locomanip/scenario/ScenarioRunner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "adaptive_locomanip/common/Rotation.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

namespace adaptive_locomanip {

namespace fs = std::filesystem;

std::string ScenarioRunner::defaultConfigPath() {
  return std::string(ADAPTIVE_LOCOMANIP_SOURCE_DIR) + "/config/controller.yaml";
}
std::string ScenarioRunner::defaultRobotParamsPath() {
  return std::string(ADAPTIVE_LOCOMANIP_SOURCE_DIR) + "/config/a1.yaml";
}
std::string ScenarioRunner::defaultRobotModelPath() {
  return std::string(ADAPTIVE_LOCOMANIP_SOURCE_DIR) + "/mjcf/a1.xml";
}

ControllerSettings ScenarioRunner::controllerSettings(const Scenario& scenario, const RunOptions& options) {
  if (options.controller != "adaptive" && options.controller != "baseline") {
    throw ConfigError("--controller", "must be adaptive or baseline, got '" + options.controller + "'");
  }
  const std::string config = options.config_path.empty() ? defaultConfigPath() : options.config_path;
  YAML::Node root = mergeConfig(yaml::loadFile(config), scenario.controller, "controller");
  if (!root["gaits"] || !root["gaits"][scenario.gait]) throw ConfigError("gait", "unknown gait '" + scenario.gait + "'");
  ControllerSettings s = ControllerSettings::load(root, scenario.gait);
  if (options.controller == "baseline") s.adaptive_enabled = false;
  s.mpc.manipulation_states = s.adaptive_enabled;
  return s;
}

namespace {

void writeLogHeader(std::ostream& os) {
  os << "t,x,y,z,roll,pitch,yaw,vx,vy,vz,v_fwd_mean,est_x,est_y,est_z,est_roll,est_pitch,est_yaw,est_vx,est_vy,est_vz,"
        "des_x,des_y,des_yaw,des_vx,des_vy,cmd_vx,cmd_vy,cmd_yaw_rate,m_hat,theta_x,theta_y,theta_z,"
        "F_b_x,F_b_y,F_b_z,s_x,s_y,s_z,grf_x,grf_y,grf_z,obj_x,obj_y,obj_z,contact_FR,contact_FL,contact_RR,"
        "contact_RL,foot_force_FR,foot_force_FL,foot_force_RR,foot_force_RL,mode\n";
}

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

  SimSettings sim_settings;
  sim_settings.timestep = settings.dt;
  sim_settings.torque_limit = params.torque_limit;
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
  controller.reset(sim.read());

  std::ofstream log;
  if (!options.out_dir.empty()) {
    fs::create_directories(options.out_dir);
    log.open(fs::path(options.out_dir) / "log.csv");
    log << std::setprecision(6);
    writeLogHeader(log);
  }

  Metrics m;
  m.scenario = scenario.name;
  m.controller = options.controller;
  m.has_object = scenario.object.enabled;
  m.robot_mass_sim_kg = sim.totalRobotMass();
  MetricsRecorder recorder(scenario.terrain, scenario.window_start, scenario.window_end, settings.dt);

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
      const int solves_before = controller.mpcStats().solves;
      const LowState low = sim.read();
      BodyState truth_state;
      if (use_truth) truth_state = bodyStateFromTruth(sim.groundTruth(), low, kinematics);
      const LowCmd cmd = controller.update(low, use_truth ? &truth_state : nullptr);
      if (options.on_mpc_problem && controller.mpcStats().solves != solves_before) {
        options.on_mpc_problem(controller.mpc());
      }
      sim.write(cmd);
      sim.step();

      MetricsSample sample;
      sample.t = sim.time();
      sample.truth = sim.groundTruth();
      sample.estimate = controller.estimate();
      sample.desired_pos = controller.desired().position();
      sample.desired_yaw = controller.desired().yaw();
      sample.command = current;
      recorder.record(sample);

      if (log.is_open() && tick % options.log_every == 0) {
        const GroundTruth& g = sample.truth;
        const Vec3 rpy = rpyFromRotation(g.quat.toRotationMatrix());
        const BodyState& e = sample.estimate;
        const AdaptiveState& a = controller.adaptiveState();
        const Vec3 F_b = controller.manipulationForceWorld();
        Vec3 grf = Vec3::Zero();
        for (const auto& f : controller.groundForces()) grf += f;
        const Vec3 vd = controller.desired().velocity();
        log << sample.t << ',' << g.pos.x() << ',' << g.pos.y() << ',' << g.pos.z() << ',' << rpy[0] << ','
            << rpy[1] << ',' << rpy[2] << ',' << g.vel.x() << ',' << g.vel.y() << ',' << g.vel.z() << ','
            << recorder.forwardVelocityMean() << ',' << e.pos.x() << ',' << e.pos.y() << ',' << e.pos.z() << ','
            << e.rpy.x() << ',' << e.rpy.y() << ',' << e.rpy.z() << ',' << e.vel.x() << ',' << e.vel.y() << ',' << e.vel.z() << ',' << sample.desired_pos.x() << ','
            << sample.desired_pos.y() << ',' << sample.desired_yaw << ',' << vd.x() << ',' << vd.y() << ','
            << current.vx << ',' << current.vy << ',' << current.yaw_rate << ',' << a.m_hat << ','
            << a.theta_hat.x() << ',' << a.theta_hat.y() << ',' << a.theta_hat.z() << ',' << F_b.x() << ','
            << F_b.y() << ',' << F_b.z() << ',' << a.s.x() << ',' << a.s.y() << ',' << a.s.z() << ',' << grf.x()
            << ',' << grf.y() << ',' << grf.z() << ',' << g.object_pos.x() << ',' << g.object_pos.y() << ','
            << g.object_pos.z();
        for (int leg = 0; leg < kNumLegs; ++leg) log << ',' << (controller.contact()[leg] ? 1 : 0);
        for (int leg = 0; leg < kNumLegs; ++leg) log << ',' << low.foot_force[leg];
        log << ',' << (controller.mode() == ControlMode::Walking ? "walking" : "safe_damping") << '\n';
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
  m.mpc_solve_ms_p50 = percentile(st.solve_ms, 0.5);
  m.mpc_solve_ms_p99 = percentile(st.solve_ms, 0.99);
  m.mpc_solve_ms_max = st.solve_ms.empty() ? 0.0 : *std::max_element(st.solve_ms.begin(), st.solve_ms.end());
  double iters = 0;
  for (int it : st.iterations) iters += it;
  m.mpc_iters_mean = st.iterations.empty() ? 0.0 : iters / st.iterations.size();

  if (!options.out_dir.empty()) {
    std::ofstream(fs::path(options.out_dir) / "metrics.json") << m.toJson();
  }
  return m;
}

}  // namespace adaptive_locomanip
