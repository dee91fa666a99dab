#pragma once
// What the nodes of the graph load: the controller's settings and the robot's parameters from the parameter
// server (loaded there from the in-process runner's files, validated by its loaders: one source of truth),
// the scenario from the file /graph/scenario names, and the topic names (~topics/<key>,
// config/topics.yaml). The controller nodes load only the controller's params (loadControllerConfig): they
// run the same on a real robot, where there is no scenario. The simulation-only nodes (sim, metrics,
// scenario playback) load the scenario (loadGraphConfig).
// A missing or invalid param throws ParamError whose what() is one line naming it.
#include <stdexcept>
#include <string>

#include <ros/node_handle.h>
#include <ros/transport_hints.h>

#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/ros/Frames.h"
#include "adaptive_locomanip/scenario/Scenario.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"
#include "adaptive_locomanip/sim/SimSettings.h"

namespace adaptive_locomanip {
namespace ros_nodes {

class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GraphConfig {
  Scenario scenario;
  ControllerSettings settings;
  RobotParams params;
  std::string controller;  // adaptive | baseline
};

// The parameter server's trees, in the node's namespace (the parent of its private one), which the
// launch files load from the files the in-process runner reads: config/controller.yaml as `controller`
// (controller/adaptive/K_D, ...) and config/a1.yaml's a1: as `a1` (a1/trunk/mass, ...). The core's loaders
// validate them as they validate the files; a bad param stops the node with one line naming it.
constexpr const char* kControllerParam = "controller";
constexpr const char* kRobotParam = "a1";

// The controller's side: /graph/controller (adaptive | baseline), the `controller` and `a1` trees,
// /graph/gait (a key of controller/gaits) and /graph/controller_overrides: "" or a YAML file whose
// `controller:` mapping overrides the `controller` tree (same nesting, only keys it has) and whose `gait:`,
// if there, replaces /graph/gait. A scenario file is such a file (its other keys are not read): that is how
// the lockstep graph gives the controllers the runner's settings.
struct ControllerConfig {
  ControllerSettings settings;
  RobotParams params;
  std::string controller;
};
ControllerConfig loadControllerConfig(const ros::NodeHandle& nh);
// The `a1` tree of the node's namespace (private_nh's parent), validated by RobotParams::load.
RobotParams loadRobotParams(const ros::NodeHandle& private_nh);
bool hasRobotParams(const ros::NodeHandle& private_nh);

// Reads /graph/scenario and /graph/controller and loads the scenario file; the settings are those
// loadControllerConfig gives when the scenario is the overrides file and its gait the gait.
GraphConfig loadGraphConfig(const ros::NodeHandle& nh);
// The sim node's SimSettings: /graph/sim_config (config/sim.yaml) with the scenario's `sim:` overrides,
// through ScenarioRunner::simSettings (the runner's loader: the same seed gives the same noise in both).
SimSettings loadSimSettings(const ros::NodeHandle& nh, const GraphConfig& config);

std::string requireString(const ros::NodeHandle& nh, const std::string& name);
double requireDouble(const ros::NodeHandle& nh, const std::string& name, double min, double max);
int requireInt(const ros::NodeHandle& nh, const std::string& name, int min, int max);
bool requireBool(const ros::NodeHandle& nh, const std::string& name);
// The name of graph param `key` of the node whose private handle is private_nh: <its namespace>/graph/<key>
// (/graph/<key> in the global namespace, /a1/graph/<key> under <group ns="a1">).
std::string graphParam(const ros::NodeHandle& private_nh, const std::string& key);
// The node's frames: tf_prefix as robot_state_publisher reads it (the nearest `tf_prefix` param up from the
// node's private namespace, "" when there is none) joined to each name: "a1" gives a1/odom, a1/trunk, ...
Frames loadFrames(const ros::NodeHandle& private_nh);
// The topic name ~topics/<key>.
std::string topic(const ros::NodeHandle& private_nh, const std::string& key);

// Every subscription of the graph: lockstep traffic wants no Nagle delay.
inline ros::TransportHints transportHints() { return ros::TransportHints().tcpNoDelay(); }
// Queue length of every publisher and subscriber: lockstep keeps at most a couple of ticks in flight.
constexpr int kQueueSize = 100;
// A real-time loop's period longer than this many control periods counts as late (ControlLoopStats
// late_ticks): issue 11's bound on the 1 kHz loop's p99 period, 1.5 ms.
constexpr double kLatePeriodFactor = 1.5;
// For a node outside the lockstep loop (metrics_node): the sim does not wait for it, so nothing may drop.
constexpr int kUnboundedQueue = 0;
// s between two logs of the same bad input message (e.g. a joint_state without one of the 12 joints).
constexpr double kBadMessageLogPeriod = 1.0;

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
