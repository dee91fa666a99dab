// Scenario files: every bad field is refused with one line naming it; the CLI exits 2 on them. The `sim:`
// section merges onto config/sim.yaml.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "../common/RunCommand.h"
#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"

using namespace adaptive_locomanip;
namespace fs = std::filesystem;

namespace {

std::string writeScenario(const std::string& text) {
  static int n = 0;
  const fs::path dir = fs::temp_directory_path() / ("al_scenario_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / ("s" + std::to_string(n++) + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

// The ConfigError message for a scenario text, or "" if it loads.
std::string loadError(const std::string& text) {
  try {
    Scenario::load(writeScenario(text), ScenarioRunner::defaultRobotModelPath());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

void expectRefused(const std::string& text, const std::string& field) {
  const std::string err = loadError(text);
  ASSERT_FALSE(err.empty()) << "accepted:\n" << text;
  EXPECT_EQ(err.rfind(field, 0), 0u) << "message '" << err << "' does not start with " << field;
  EXPECT_EQ(err.find('\n'), std::string::npos) << "message is not one line: " << err;
}

}  // namespace

TEST(Scenario, LoadsTheContractExample) {
  const std::string path = writeScenario(R"(
name: push_example
duration: 20.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
terrain:
  friction: 0.6
  patches:
    - {x_min: 3.0, x_max: 30.0, y_min: -5.0, y_max: 5.0, friction: 0.8}
  slope: {start_x: 1.5, angle_deg: 10.0}
object:
  mass: 5.0
  size: [0.3, 0.4, 0.4]
  friction: 0.6
  x: 0.6
  events:
    - {t: 8.0, add_mass: 1.0}
    - {t: 6.0, remove: true}
    - {t: 10.0, place_ahead: 0.05}
controller:
  adaptive: {lambda: 2.0, K_D: 200.0, Gamma_m: 10.0, Gamma_f: 10.0}
metrics:
  window: [4.0, 20.0]
)");
  const Scenario s = Scenario::load(path, ScenarioRunner::defaultRobotModelPath());
  EXPECT_EQ(s.name, "push_example");
  EXPECT_DOUBLE_EQ(s.duration, 20.0);
  ASSERT_EQ(s.command.size(), 2u);
  EXPECT_DOUBLE_EQ(s.commandAt(0.5).vx, 0.0);
  EXPECT_DOUBLE_EQ(s.commandAt(1.0).vx, 0.3);
  EXPECT_DOUBLE_EQ(s.commandAt(5.0).vy, 0.0);  // carried over from the first segment
  EXPECT_NEAR(s.terrain.slope.angle, 10.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(s.terrain.heightAt(2.5, 0.0), std::tan(s.terrain.slope.angle), 1e-12);
  EXPECT_DOUBLE_EQ(s.terrain.frictionAt(4.0, 0.0), 0.8);
  EXPECT_DOUBLE_EQ(s.terrain.frictionAt(1.0, 0.0), 0.6);
  ASSERT_EQ(s.object.events.size(), 3u);
  EXPECT_EQ(s.object.events[0].type, ObjectEvent::Type::Remove);  // sorted by time
  EXPECT_EQ(s.object.events[1].type, ObjectEvent::Type::AddMass);
  EXPECT_DOUBLE_EQ(s.window_start, 4.0);
  EXPECT_EQ(s.robot_model, ScenarioRunner::defaultRobotModelPath());
  // The overrides merge onto config/controller.yaml.
  RunOptions o;
  EXPECT_DOUBLE_EQ(ScenarioRunner::controllerSettings(s, o).adaptive.K_D, 200.0);
}

TEST(Scenario, DefaultsAreTheContractDefaults) {
  const Scenario s = Scenario::load(writeScenario("duration: 8.0\n"), ScenarioRunner::defaultRobotModelPath());
  EXPECT_DOUBLE_EQ(s.window_start, 4.0);  // the run's second half
  EXPECT_DOUBLE_EQ(s.window_end, 8.0);
  EXPECT_FALSE(s.object.enabled);
  EXPECT_DOUBLE_EQ(s.commandAt(3.0).vx, 0.0);
}

TEST(Scenario, RelativeRobotModelResolvesAgainstTheScenarioFolder) {
  const fs::path dir = fs::temp_directory_path() / ("al_model_dir_" + std::to_string(getpid()));
  fs::create_directories(dir / "models");
  fs::copy_file(ScenarioRunner::defaultRobotModelPath(), dir / "models" / "robot.xml",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "s.yaml") << "duration: 1.0\nrobot_model: models/robot.xml\n";
  const Scenario s = Scenario::load((dir / "s.yaml").string(), "unused");
  EXPECT_EQ(fs::path(s.robot_model), fs::weakly_canonical(dir / "models" / "robot.xml"));
}

TEST(Scenario, BadFieldsAreRefusedNamingTheField) {
  expectRefused("name: x\n", "duration");
  expectRefused("duration: -1\n", "duration");
  expectRefused("duration: .nan\n", "duration");
  expectRefused("duration: abc\n", "duration");
  expectRefused("duration: 5\nobject: {mass: -5}\n", "object.mass");
  expectRefused("duration: 5\nobject: {mass: 0}\n", "object.mass");
  expectRefused("duration: 5\nobject: {size: [0.3, -0.4, 0.4]}\n", "object.size[1]");
  expectRefused("duration: 5\nobject: {size: [0.3, 0.4]}\n", "object.size");
  expectRefused("duration: 5\nobject: {friction: .nan}\n", "object.friction");
  expectRefused("duration: 5\nobject: {events: [{t: 1.0}]}\n", "object.events[0]");
  expectRefused("duration: 5\ncommand: [{t: 0.0, vx: .nan}]\n", "command[0].vx");
  expectRefused("duration: 5\ncommand: [{t: 2.0}, {t: 1.0}]\n", "command[1].t");
  expectRefused("duration: 5\ncommand: [{t: 0.0, speed: 1}]\n", "command[0].speed");
  expectRefused("duration: 5\nterrain: {friction: -0.1}\n", "terrain.friction");
  expectRefused("duration: 5\nterrain: {slope: {angle_deg: 60}}\n", "terrain.slope.angle_deg");
  expectRefused("duration: 5\nterrain: {patches: [{x_min: 2, x_max: 1, y_min: 0, y_max: 1, friction: 1}]}\n",
                "terrain.patches[0].x_max");
  expectRefused("duration: 5\nrobot_model: /nonexistent/robot.xml\n", "robot_model");
  expectRefused("duration: 5\nmetrics: {window: [3.0, 2.0]}\n", "metrics.window");
  expectRefused("duration: 5\nwibble: 1\n", "wibble");
  expectRefused("duration: 5\ncommand: [{t: 0, vx: 0.3}\n", "");  // malformed YAML names the file
}

TEST(Scenario, DuplicateKeysAreRefusedNamingTheKey) {
  // yaml-cpp would keep the first of two equal keys and silently drop the second.
  expectRefused("duration: 5\nduration: 8\n", "duration");
  EXPECT_NE(loadError("duration: 5\nduration: 8\n").find("duplicate key (again at line 2)"), std::string::npos);
  expectRefused("duration: 5\nobject: {mass: 5, mass: 3}\n", "object.mass");
  expectRefused("duration: 5\ncommand: [{t: 0.0, vx: 0.3, vx: 0.5}]\n", "command[0].vx");
  expectRefused("duration: 5\ncontroller:\n  adaptive: {lambda: 2.0}\n  adaptive: {K_D: 100.0}\n",
                "controller.adaptive");
}

TEST(Scenario, SuspiciousButLegalInputsAreWarnedAbout) {
  const auto load = [](const std::string& text) {
    return Scenario::load(writeScenario(text), ScenarioRunner::defaultRobotModelPath());
  };
  EXPECT_TRUE(load("duration: 5\ncommand: [{t: 0.0, vx: 0.3}]\n").warnings.empty());
  const Scenario empty = load("duration: 5\ncommand: []\n");
  ASSERT_EQ(empty.warnings.size(), 1u);
  EXPECT_EQ(empty.warnings[0].rfind("command:", 0), 0u) << empty.warnings[0];
  const Scenario late = load("duration: 5\ncommand: [{t: 0.0, vx: 0.3}, {t: 5.0, vx: 0.0}]\n");
  ASSERT_EQ(late.warnings.size(), 1u);
  EXPECT_EQ(late.warnings[0].rfind("command[1].t", 0), 0u) << late.warnings[0];
  const Scenario event = load("duration: 5\nobject: {events: [{t: 6.0, remove: true}]}\n");
  ASSERT_EQ(event.warnings.size(), 1u);
  EXPECT_EQ(event.warnings[0].rfind("object.events", 0), 0u) << event.warnings[0];
}

TEST(Scenario, ADurationUnderOneControlTickIsRefused) {
  // Loading alone cannot know the tick (control.dt lives in config/controller.yaml): the settings check it.
  const Scenario s = Scenario::load(writeScenario("duration: 0.0005\n"), ScenarioRunner::defaultRobotModelPath());
  try {
    ScenarioRunner::controllerSettings(s, RunOptions{});
    ADD_FAILURE() << "a 0.5 ms run accepted with a 1 ms tick";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("duration: must be at least one control tick", 0), 0u) << e.what();
  }
  const Scenario one = Scenario::load(writeScenario("duration: 0.001\n"), ScenarioRunner::defaultRobotModelPath());
  EXPECT_NO_THROW(ScenarioRunner::controllerSettings(one, RunOptions{}));
}

TEST(Scenario, BadControllerOverridesAndCommandsAreRefusedBeforeRunning) {
  const std::string over = writeScenario("duration: 1\ncontroller: {adaptive: {lamda: 2.0}}\n");
  const Scenario s1 = Scenario::load(over, ScenarioRunner::defaultRobotModelPath());
  RunOptions o;
  try {
    ScenarioRunner::controllerSettings(s1, o);
    ADD_FAILURE() << "misspelt override accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("controller.adaptive.lamda", 0), 0u) << e.what();
  }
  const Scenario s2 =
      Scenario::load(writeScenario("duration: 1\ncommand: [{t: 0, vx: 9.0}]\n"), ScenarioRunner::defaultRobotModelPath());
  try {
    ScenarioRunner::run(s2, o);
    ADD_FAILURE() << "out-of-range command accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("command[0].vx", 0), 0u) << e.what();
  }
  o.controller = "fancy";
  EXPECT_THROW(ScenarioRunner::controllerSettings(s2, o), ConfigError);
}

TEST(ScenarioRobots, WithoutRobotsOneA1AtTheOriginHasTheScenarioCommand) {
  const Scenario s = Scenario::load(writeScenario("duration: 5\ncommand: [{t: 1.0, vx: 0.3}]\n"),
                                    ScenarioRunner::defaultRobotModelPath());
  EXPECT_FALSE(s.robots_given);
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_EQ(s.robots[0].placement.name, "a1");
  EXPECT_EQ(s.robots[0].placement.x, 0.0);
  EXPECT_EQ(s.robots[0].placement.y, 0.0);
  EXPECT_EQ(s.robots[0].placement.yaw, 0.0);
  EXPECT_FALSE(s.robots[0].own_command);
  EXPECT_DOUBLE_EQ(s.commandAt(2.0, 0).vx, 0.3);
}

TEST(ScenarioRobots, LoadsTheContractExampleAndOwnCommands) {
  const Scenario s = Scenario::load(writeScenario(R"(
duration: 5
command: [{t: 0.0, vx: 0.0}, {t: 1.0, vx: 0.3}]
robots:
  - {name: a1_left,  x: 0.0, y: -0.3, yaw_deg: 0.0}
  - {name: a1_right, x: 0.5, y: 0.3, yaw_deg: 90.0, command: [{t: 0.0, vx: 0.1}, {t: 2.0, yaw_rate: 0.2}]}
)"),
                                    ScenarioRunner::defaultRobotModelPath());
  EXPECT_TRUE(s.robots_given);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].placement.name, "a1_left");
  EXPECT_DOUBLE_EQ(s.robots[0].placement.y, -0.3);
  EXPECT_EQ(s.robots[1].placement.name, "a1_right");
  EXPECT_DOUBLE_EQ(s.robots[1].placement.x, 0.5);
  EXPECT_NEAR(s.robots[1].placement.yaw, M_PI / 2, 1e-12);  // degrees in the file
  // The first robot follows the scenario's command, the second its own (fields carried over as in command:).
  EXPECT_DOUBLE_EQ(s.commandAt(1.5, 0).vx, 0.3);
  EXPECT_DOUBLE_EQ(s.commandAt(1.5, 1).vx, 0.1);
  EXPECT_DOUBLE_EQ(s.commandAt(2.5, 1).vx, 0.1);
  EXPECT_DOUBLE_EQ(s.commandAt(2.5, 1).yaw_rate, 0.2);
  EXPECT_EQ(&s.robotCommand(0), &s.command);  // not a copy: a test that edits `command` edits robot 0's
  ASSERT_EQ(s.placements().size(), 2u);
  EXPECT_EQ(s.placements()[1].name, "a1_right");
}

TEST(ScenarioRobots, BadRobotsAreRefusedNamingTheField) {
  expectRefused("duration: 5\nrobots: []\n", "robots");
  expectRefused("duration: 5\nrobots: {name: a}\n", "robots");
  expectRefused("duration: 5\nrobots: [{x: 0.0}]\n", "robots[0].name");
  expectRefused("duration: 5\nrobots: [{name: a}, {name: a}]\n", "robots[1].name");
  expectRefused("duration: 5\nrobots: [{name: a/b}]\n", "robots[0].name");
  expectRefused("duration: 5\nrobots: [{name: 1a}]\n", "robots[0].name");
  expectRefused("duration: 5\nrobots: [{name: a, x: .nan}]\n", "robots[0].x");
  expectRefused("duration: 5\nrobots: [{name: a}, {name: b, yaw_deg: 400}]\n", "robots[1].yaw_deg");
  expectRefused("duration: 5\nrobots: [{name: a, z: 1}]\n", "robots[0].z");
  expectRefused("duration: 5\nrobots: [{name: a, command: [{t: 0.0, vx: .nan}]}]\n", "robots[0].command[0].vx");
  expectRefused("duration: 5\nrobots: [{name: a, command: [{t: 2.0}, {t: 1.0}]}]\n", "robots[0].command[1].t");
  // A command beyond the controller's limits is refused before running, naming the robot's list.
  const Scenario s = Scenario::load(
      writeScenario("duration: 1\nrobots: [{name: a}, {name: b, command: [{t: 0, vx: 9.0}]}]\n"),
      ScenarioRunner::defaultRobotModelPath());
  try {
    ScenarioRunner::run(s, RunOptions{});
    ADD_FAILURE() << "out-of-range command accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("robots[1].command[0].vx", 0), 0u) << e.what();
  }
  // A command filter (a safety layer in the loop) is one robot's: refused with several.
  RunOptions filtered;
  filtered.command_filter = [](double, const LowState&, const LowCmd& c) { return c; };
  try {
    ScenarioRunner::run(Scenario::load(writeScenario("duration: 1\nrobots: [{name: a}, {name: b}]\n"),
                                       ScenarioRunner::defaultRobotModelPath()),
                        filtered);
    ADD_FAILURE() << "command filter with two robots accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("robots:", 0), 0u) << e.what();
  }
}

TEST(ScenarioRobots, LateOrEmptyOwnCommandsAreWarnedAbout) {
  const Scenario s = Scenario::load(
      writeScenario("duration: 5\nrobots: [{name: a, command: []}, {name: b, command: [{t: 6.0, vx: 0.1}]}]\n"),
      ScenarioRunner::defaultRobotModelPath());
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_EQ(s.warnings[0].rfind("robots[0].command: empty list", 0), 0u) << s.warnings[0];
  EXPECT_EQ(s.warnings[1].rfind("robots[1].command[0].t", 0), 0u) << s.warnings[1];
}

namespace {
// The ConfigError message of ScenarioRunner::simSettings for a scenario text, or "" if it is accepted.
std::string simError(const std::string& text) {
  try {
    const Scenario s = Scenario::load(writeScenario(text), ScenarioRunner::defaultRobotModelPath());
    ScenarioRunner::simSettings(s, RunOptions{}, RobotParams::load(ScenarioRunner::defaultRobotParamsPath()));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ScenarioSim, DefaultsAreConfigSimYaml) {
  const Scenario s = Scenario::load(writeScenario("duration: 1\n"), ScenarioRunner::defaultRobotModelPath());
  const RobotParams p = RobotParams::load(ScenarioRunner::defaultRobotParamsPath());
  const SimSettings sim = ScenarioRunner::simSettings(s, RunOptions{}, p);
  EXPECT_TRUE(sim.sensor_noise);
  EXPECT_EQ(sim.seed, 1u);
  EXPECT_DOUBLE_EQ(sim.command_latency, 0.001);
  EXPECT_EQ(sim.latencySteps(), 1);
  EXPECT_DOUBLE_EQ(sim.timestep, 0.001);
  EXPECT_DOUBLE_EQ(sim.torque_limit, 33.5);  // from config/a1.yaml
  EXPECT_DOUBLE_EQ(sim.motor.knee_speed, 10.5);
  EXPECT_DOUBLE_EQ(sim.motor.no_load_speed, 21.0);
  EXPECT_GT(sim.noise.imu.gyro_noise_density, 0.0);
  EXPECT_GT(sim.noise.foot_force.offset, 0.0);
}

TEST(ScenarioSim, OverridesMergeOntoTheDefaults) {
  const Scenario s = Scenario::load(
      writeScenario("duration: 1\nsim:\n  sensor_noise: false\n  seed: 42\n  command_latency: 0.003\n"
                    "  imu: {gyro_noise_density: 0.0}\n"),
      ScenarioRunner::defaultRobotModelPath());
  const SimSettings sim =
      ScenarioRunner::simSettings(s, RunOptions{}, RobotParams::load(ScenarioRunner::defaultRobotParamsPath()));
  EXPECT_FALSE(sim.sensor_noise);
  EXPECT_EQ(sim.seed, 42u);
  EXPECT_EQ(sim.latencySteps(), 3);
  EXPECT_EQ(sim.noise.imu.gyro_noise_density, 0.0);
  EXPECT_GT(sim.noise.imu.accel_noise_density, 0.0);  // untouched keys keep config/sim.yaml's values
}

TEST(ScenarioSim, BadSimValuesAreRefusedNamingTheField) {
  EXPECT_EQ(simError("duration: 1\nsim: {command_latency: 0.0015}\n"),
            "sim.command_latency: must be a positive multiple of the 0.001 s timestep, got 0.0015");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"sim: {command_latency: 0.0}", "sim.command_latency"},
      {"sim: {command_latency: -0.001}", "sim.command_latency"},
      {"sim: {command_latency: .nan}", "sim.command_latency"},
      {"sim: {seed: -1}", "sim.seed"},
      {"sim: {seed: 1.5}", "sim.seed"},
      {"sim: {sensor_noise: maybe}", "sim.sensor_noise"},
      {"sim: {wibble: 1}", "sim.wibble"},
      {"sim: {imu: {gyro_noise_density: -1.0}}", "sim.imu.gyro_noise_density"},
      {"sim: {imu: {gyro_nois_density: 1.0}}", "sim.imu.gyro_nois_density"},
      {"sim: {motor: {knee_speed: 30.0}}", "sim.motor.no_load_speed"},
      {"sim: {foot_force: {offset: abc}}", "sim.foot_force.offset"},
  };
  for (const auto& [text, field] : cases) {
    const std::string err = simError("duration: 1\n" + text + "\n");
    ASSERT_FALSE(err.empty()) << "accepted: " << text;
    EXPECT_EQ(err.rfind(field + ":", 0), 0u) << "message '" << err << "' does not start with " << field;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  }
  expectRefused("duration: 1\nsim: 3\n", "sim");
}

TEST(ScenarioCli, ExitsTwoWithOneLineOnABadSimSection) {
  const fs::path exe = test::toolPath("run_scenario");
  if (!fs::exists(exe)) GTEST_SKIP() << "run_scenario not built next to the test";
  const std::string bad = writeScenario("duration: 5\nsim: {command_latency: 0.0015}\n");
  const test::CommandResult r = test::runCommand(exe.string() + " " + bad + " --out /tmp/al_bad_sim_out 2>&1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("sim.command_latency: must be a positive multiple"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

TEST(ScenarioCli, ExitsTwoWithOneLineOnABadScenario) {
  const fs::path exe = test::toolPath("run_scenario");
  if (!fs::exists(exe)) GTEST_SKIP() << "run_scenario not built next to the test";
  const std::string bad = writeScenario("duration: 5\nobject: {mass: -5}\n");
  const test::CommandResult r = test::runCommand(exe.string() + " " + bad + " 2>&1");
  const std::string& out = r.output;
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(out.find("object.mass"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  const std::string opt = exe.string() + " " + bad + " --controller fancy > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(opt.c_str())), 2);
}
