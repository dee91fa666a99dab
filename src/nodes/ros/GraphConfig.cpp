#include "adaptive_locomanip/ros/GraphConfig.h"

#include <cmath>

#include <ros/names.h>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/YamlLoad.h"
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

ControllerConfig loadControllerConfig(const ros::NodeHandle& nh) {
  const std::string controller = requireString(nh, graphParam(nh, "controller"));
  const std::string config_path = requireString(nh, graphParam(nh, "controller_config"));
  const std::string params_path = requireString(nh, graphParam(nh, "robot_params"));
  const std::string gait = requireString(nh, graphParam(nh, "gait"));
  std::string overrides_path;
  if (!nh.getParam(graphParam(nh, "controller_overrides"), overrides_path)) {
    throw ParamError("param " + fullName(nh, graphParam(nh, "controller_overrides")) + ": missing or not a string (\"\" for none)");
  }
  const std::string source = overrides_path.empty() ? config_path : overrides_path;
  try {
    YAML::Node overrides;
    std::string gait_name = gait;
    if (!overrides_path.empty()) {
      const YAML::Node file = yaml::loadFile(overrides_path);
      if (file["controller"]) overrides = file["controller"];
      if (file["gait"]) gait_name = yaml::getString(file, "", "gait");
    }
    ControllerConfig c;
    c.settings = loadControllerSettings(config_path, overrides, gait_name, controller);
    c.params = RobotParams::load(params_path);
    c.controller = controller;
    return c;
  } catch (const ConfigError& e) {
    throw ParamError(source + ": " + e.what());
  }
}

GraphConfig loadGraphConfig(const ros::NodeHandle& nh) {
  const std::string scenario_path = requireString(nh, graphParam(nh, "scenario"));
  RunOptions options;
  options.controller = requireString(nh, graphParam(nh, "controller"));
  options.config_path = requireString(nh, graphParam(nh, "controller_config"));
  options.robot_params_path = requireString(nh, graphParam(nh, "robot_params"));
  try {
    GraphConfig c;
    c.scenario = Scenario::load(scenario_path, ScenarioRunner::defaultRobotModelPath());
    c.settings = ScenarioRunner::controllerSettings(c.scenario, options);
    c.params = RobotParams::load(options.robot_params_path);
    c.controller = options.controller;
    c.options = options;
    return c;
  } catch (const ConfigError& e) {
    throw ParamError(scenario_path + ": " + e.what());
  }
}

SimSettings loadSimSettings(const ros::NodeHandle& nh, const GraphConfig& config) {
  RunOptions options = config.options;
  options.sim_config_path = requireString(nh, graphParam(nh, "sim_config"));
  try {
    return ScenarioRunner::simSettings(config.scenario, options, config.params);
  } catch (const ConfigError& e) {
    throw ParamError(config.scenario.path + ": " + e.what());
  }
}

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
