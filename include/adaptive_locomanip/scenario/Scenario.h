#pragma once
// A scenario file (CONTRACT.md): duration, robot model, piecewise-constant command, terrain, object,
// controller and sim overrides, the metrics window and the robots of the scene (`robots:`). load() validates every field and throws ConfigError
// with a one-line message naming the field and the reason.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/scenario/ScenarioTypes.h"

namespace adaptive_locomanip {

struct CommandSegment {
  double t = 0.0;
  VelocityCommand cmd;
};

// The command of the last segment that has started by t (zero before the first).
VelocityCommand commandAt(const std::vector<CommandSegment>& command, double t);

// One robot of the scenario (`robots:`): where it starts and the command it is given.
struct ScenarioRobot {
  RobotPlacement placement;
  bool own_command = false;             // the entry has its own `command:` list
  std::vector<CommandSegment> command;  // that list (own_command only)
};

struct Scenario {
  std::string name;
  std::string path;            // the scenario file
  double duration = 0.0;       // s
  std::string robot_model;     // absolute path of the MJCF
  std::string gait = "trot";   // extension: gait name from config/controller.yaml `gaits:`
  std::vector<CommandSegment> command;  // sorted by t, each field carried over from the previous segment
  // Never empty: without `robots:` one robot `a1` at the origin with `command`. robots_given: the file has
  // `robots:` (metrics.json then holds a "robots" section).
  std::vector<ScenarioRobot> robots{ScenarioRobot{}};
  bool robots_given = false;
  TerrainSpec terrain;
  ObjectSpec object;
  YAML::Node controller;       // overrides of config/controller.yaml (may be null)
  YAML::Node sim;              // overrides of config/sim.yaml's `sim` (may be null)
  double window_start = 0.0;   // s
  double window_end = 0.0;
  // Legal but probably not what the author meant (an empty command list, a command or an object
  // event after the end): the runner prints them, the graph logs them with ROS_WARN.
  std::vector<std::string> warnings;

  VelocityCommand commandAt(double t) const { return adaptive_locomanip::commandAt(command, t); }
  // Robot r's command list: its own, else the scenario's `command`.
  const std::vector<CommandSegment>& robotCommand(std::size_t r) const {
    return robots.at(r).own_command ? robots[r].command : command;
  }
  VelocityCommand commandAt(double t, std::size_t r) const { return adaptive_locomanip::commandAt(robotCommand(r), t); }
  std::vector<RobotPlacement> placements() const;

  // default_robot_model: used when the file has no robot_model.
  static Scenario load(const std::string& path, const std::string& default_robot_model);
};

}  // namespace adaptive_locomanip
