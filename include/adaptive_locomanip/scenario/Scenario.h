#pragma once
// A scenario file (CONTRACT.md): duration, robot model, piecewise-constant command, terrain, object,
// controller and sim overrides and the metrics window. load() validates every field and throws ConfigError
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

struct Scenario {
  std::string name;
  std::string path;            // the scenario file
  double duration = 0.0;       // s
  std::string robot_model;     // absolute path of the MJCF
  std::string gait = "trot";   // extension: gait name from config/controller.yaml `gaits:`
  std::vector<CommandSegment> command;  // sorted by t, each field carried over from the previous segment
  TerrainSpec terrain;
  ObjectSpec object;
  YAML::Node controller;       // overrides of config/controller.yaml (may be null)
  YAML::Node sim;              // overrides of config/sim.yaml's `sim` (may be null)
  double window_start = 0.0;   // s
  double window_end = 0.0;
  // Legal but probably not what the author meant (an empty command list, a command or an object
  // event after the end): the runner prints them, the graph logs them with ROS_WARN.
  std::vector<std::string> warnings;

  VelocityCommand commandAt(double t) const;

  // default_robot_model: used when the file has no robot_model.
  static Scenario load(const std::string& path, const std::string& default_robot_model);
};

}  // namespace adaptive_locomanip
