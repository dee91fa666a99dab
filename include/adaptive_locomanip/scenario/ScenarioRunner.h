#pragma once
// Runs one scenario in-process and in lockstep: MuJoCo sim + the same controller classes the ROS nodes
// use, one controller tick per physics step. Writes metrics.json and log.csv when an output folder is given.
#include <functional>
#include <string>

#include "adaptive_locomanip/control/LocomotionController.h"
#include "adaptive_locomanip/scenario/MetricsRecorder.h"
#include "adaptive_locomanip/scenario/Scenario.h"
#include "adaptive_locomanip/sim/SimSettings.h"

namespace adaptive_locomanip {

class MujocoSim;

struct RunOptions {
  std::string controller = "adaptive";  // adaptive | baseline
  std::string out_dir;                  // empty: write nothing
  std::string config_path;              // config/controller.yaml
  std::string sim_config_path;          // config/sim.yaml
  std::string robot_params_path;        // config/a1.yaml
  int log_every = 10;                   // ticks between log.csv rows
  bool quiet = false;
  // "estimator" (always, for reported results) or "ground_truth": the controller is fed the simulator's
  // true body state, an experiment that separates estimator error from control error.
  std::string state_source = "estimator";
  // Called once per MPC solve with the MPC just solved (its lastInput(), lastProblem(): benchmark
  // recording); may be empty.
  std::function<void(const UnifiedMpc&)> on_mpc_problem;
  // Called every tick between the controller and the sim with the time, the robot state the controller
  // saw and its command; what it returns is what the sim gets (a safety layer in the loop, e.g.
  // BridgeCore, or a recorder that returns the command unchanged). May be empty.
  std::function<LowCmd(double t, const LowState& state, const LowCmd& cmd)> command_filter;
  // Called every tick after the physics step with the sim and the first robot's controller (diagnostics
  // that compare the controller's view with the sim's truth). May be empty.
  std::function<void(const MujocoSim& sim, const LocomotionController& controller)> on_tick;
};

class ScenarioRunner {
 public:
  // Paths of the package's own files.
  static std::string defaultConfigPath();
  static std::string defaultRobotParamsPath();
  static std::string defaultRobotModelPath();
  static std::string defaultSimConfigPath();

  // Builds the controller settings for a scenario: config file, the scenario's overrides, the
  // controller choice. Throws ConfigError naming a bad field.
  static ControllerSettings controllerSettings(const Scenario& scenario, const RunOptions& options);
  // The simulated A1 for a scenario: config/sim.yaml (options.sim_config_path) with the scenario's `sim:`
  // overrides, the controller's tick as the physics step, the torque limit from `params`. Throws
  // ConfigError naming a bad field (sim.<key>).
  static SimSettings simSettings(const Scenario& scenario, const RunOptions& options, const RobotParams& params);
  // The same with the physics step given (control_dt: the controller's control.dt, however it was loaded).
  static SimSettings simSettings(const Scenario& scenario, const std::string& sim_config_path,
                                 const RobotParams& params, double control_dt);

  // Throws ConfigError for a bad scenario/option before anything runs; a simulator divergence during
  // the run gives Metrics with completed = false and the reason in `error`.
  static Metrics run(const Scenario& scenario, const RunOptions& options);
};

}  // namespace adaptive_locomanip
