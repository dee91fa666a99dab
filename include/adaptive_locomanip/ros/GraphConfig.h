#pragma once
// What the nodes of the graph load, from the YAML files named by the /graph/* params (the same files and
// the same loaders as the in-process runner: one source of truth), and the topic names (~topics/<key>,
// config/topics.yaml). The controller nodes load only the controller's files (loadControllerConfig): they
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
  RunOptions options;      // the /graph/* file paths, as the in-process runner gets them
};

// The controller's side: /graph/controller (adaptive | baseline), /graph/controller_config
// (config/controller.yaml), /graph/robot_params (config/a1.yaml), /graph/gait (a key of `gaits:`) and
// /graph/controller_overrides: "" or a YAML file whose `controller:` mapping overrides controller.yaml
// (same nesting) and whose `gait:`, if there, replaces /graph/gait. A scenario file is such a file (its
// other keys are not read): that is how the lockstep graph gives the controllers the runner's settings.
struct ControllerConfig {
  ControllerSettings settings;
  RobotParams params;
  std::string controller;
};
ControllerConfig loadControllerConfig(const ros::NodeHandle& nh);

// Reads /graph/{scenario, controller, controller_config, robot_params} and loads the files. The settings
// are those loadControllerConfig gives when the scenario is the overrides file and its gait the gait.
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
