#include "adaptive_locomanip/ros/GraphConfig.h"

#include <algorithm>
#include <cmath>

#include <ros/names.h>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/ros/ParamTree.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"

namespace adaptive_locomanip {
namespace ros_nodes {

namespace {
std::string fullName(const ros::NodeHandle& nh, const std::string& name) { return nh.resolveName(name); }
}  // namespace

std::string graphParam(const ros::NodeHandle& private_nh, const std::string& key) {
  return ros::names::append(ros::names::parentNamespace(private_nh.getNamespace()), "graph/" + key);
}

std::string requireString(const ros::NodeHandle& nh, const std::string& name) {
  std::string v;
  if (!nh.getParam(name, v)) throw ParamError("param " + fullName(nh, name) + ": missing or not a string");
  if (v.empty()) throw ParamError("param " + fullName(nh, name) + ": empty");
  return v;
}

double requireDouble(const ros::NodeHandle& nh, const std::string& name, double min, double max) {
  double v = 0.0;
  if (!nh.getParam(name, v)) throw ParamError("param " + fullName(nh, name) + ": missing or not a number");
  if (!std::isfinite(v) || v < min || v > max) {
    throw ParamError("param " + fullName(nh, name) + ": " + std::to_string(v) + " outside [" +
                     std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return v;
}

int requireInt(const ros::NodeHandle& nh, const std::string& name, int min, int max) {
  int v = 0;
  if (!nh.getParam(name, v)) throw ParamError("param " + fullName(nh, name) + ": missing or not an integer");
  if (v < min || v > max) {
    throw ParamError("param " + fullName(nh, name) + ": " + std::to_string(v) + " outside [" +
                     std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return v;
}

bool requireBool(const ros::NodeHandle& nh, const std::string& name) {
  bool v = false;
  if (!nh.getParam(name, v)) throw ParamError("param " + fullName(nh, name) + ": missing or not a bool");
  return v;
}

Frames loadFrames(const ros::NodeHandle& private_nh) {
  std::string key;
  if (!private_nh.searchParam("tf_prefix", key)) return Frames{};
  std::string prefix;
  if (!private_nh.getParam(key, prefix)) throw ParamError("param " + key + ": not a string");
  return Frames::withPrefix(prefix);
}

std::string topic(const ros::NodeHandle& private_nh, const std::string& key) {
  return requireString(private_nh, "topics/" + key);
}

namespace {

// The node's own namespace (its private one's parent): where the launch files load the shared trees.
std::string graphName(const ros::NodeHandle& private_nh, const std::string& name) {
  return ros::names::append(ros::names::parentNamespace(private_nh.getNamespace()), name);
}

// One line naming the bad value: the param ("param /controller/adaptive/K_D: ...") for a key of the tree,
// the overrides file for one of its keys ("controller.<key>", mergeConfig's names), else the tree's name.
std::string describe(const ConfigError& e, const std::string& tree, const std::string& overrides_source) {
  const std::string& field = e.field();
  const std::string reason = std::string(e.what()).substr(field.size() + 2);
  if (field.rfind("controller.", 0) == 0) return overrides_source + ": " + e.what();
  if (field.find('.') == std::string::npos) {
    return "param " + tree + (overrides_source.empty() ? "" : " with " + overrides_source) + ": " + e.what();
  }
  std::string param = field;
  std::replace(param.begin(), param.end(), '.', '/');
  return "param " + tree + "/" + param +
         (overrides_source.empty() ? "" : " (or its override in " + overrides_source + ")") + ": " + reason;
}

// The controller.yaml tree (kControllerParam) with `overrides` and the gait, validated by the core loader.
ControllerSettings settingsFromServer(const ros::NodeHandle& nh, const YAML::Node& overrides,
                                      const std::string& gait, const std::string& controller,
                                      const std::string& overrides_source) {
  const std::string name = graphName(nh, kControllerParam);
  const YAML::Node base = requireTree(nh, name);
  try {
    return loadControllerSettings(base, name, overrides, gait, controller);
  } catch (const ConfigError& e) {
    throw ParamError(describe(e, name, overrides_source));
  }
}

}  // namespace

bool hasRobotParams(const ros::NodeHandle& private_nh) {
  return private_nh.hasParam(graphName(private_nh, kRobotParam));
}

RobotParams loadRobotParams(const ros::NodeHandle& nh) {
  const std::string name = graphName(nh, kRobotParam);
  YAML::Node root;
  root["a1"] = requireTree(nh, name);
  try {
    return RobotParams::load(root);
  } catch (const ConfigError& e) {
    throw ParamError("param " + name + ": " + e.what());
  }
}

ControllerConfig loadControllerConfig(const ros::NodeHandle& nh) {
  const std::string controller = requireString(nh, graphParam(nh, "controller"));
  const std::string gait = requireString(nh, graphParam(nh, "gait"));
  std::string overrides_path;
  if (!nh.getParam(graphParam(nh, "controller_overrides"), overrides_path)) {
    throw ParamError("param " + fullName(nh, graphParam(nh, "controller_overrides")) + ": missing or not a string (\"\" for none)");
  }
  YAML::Node overrides;
  std::string gait_name = gait;
  if (!overrides_path.empty()) {
    try {
      const YAML::Node file = yaml::loadFile(overrides_path);
      if (file["controller"]) overrides = file["controller"];
      if (file["gait"]) gait_name = yaml::getString(file, "", "gait");
    } catch (const ConfigError& e) {
      throw ParamError(overrides_path + ": " + e.what());
    }
  }
  ControllerConfig c;
  c.settings = settingsFromServer(nh, overrides, gait_name, controller, overrides_path);
  c.params = loadRobotParams(nh);
  c.controller = controller;
  return c;
}

GraphConfig loadGraphConfig(const ros::NodeHandle& nh) {
  const std::string scenario_path = requireString(nh, graphParam(nh, "scenario"));
  GraphConfig c;
  c.controller = requireString(nh, graphParam(nh, "controller"));
  try {
    c.scenario = Scenario::load(scenario_path, ScenarioRunner::defaultRobotModelPath());
  } catch (const ConfigError& e) {
    throw ParamError(scenario_path + ": " + e.what());
  }
  c.settings = settingsFromServer(nh, c.scenario.controller, c.scenario.gait, c.controller, scenario_path);
  // A run shorter than one control tick never produces the tick that ends it (as ScenarioRunner).
  if (c.scenario.duration < c.settings.dt) {
    throw ParamError(scenario_path + ": duration: must be at least one control tick (control.dt = " +
                     std::to_string(c.settings.dt) + " s), got " + std::to_string(c.scenario.duration));
  }
  c.params = loadRobotParams(nh);
  return c;
}

SimSettings loadSimSettings(const ros::NodeHandle& nh, const GraphConfig& config) {
  const std::string sim_config = requireString(nh, graphParam(nh, "sim_config"));
  try {
    return ScenarioRunner::simSettings(config.scenario, sim_config, config.params, config.settings.dt);
  } catch (const ConfigError& e) {
    throw ParamError(config.scenario.path + ": " + e.what());
  }
}

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
