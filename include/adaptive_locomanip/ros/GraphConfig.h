#pragma once
// What every node of the graph loads: the scenario file, the controller settings and the robot's
// parameters, from the YAML files named by the /graph/* params (the same files and the same loaders as
// the in-process runner: one source of truth), and the topic names (~topics/<key>, config/topics.yaml).
// A missing or invalid param throws ParamError whose what() is one line naming it.
#include <stdexcept>
#include <string>

#include <ros/node_handle.h>
#include <ros/transport_hints.h>

#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/scenario/Scenario.h"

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

// Reads /graph/{scenario, controller, controller_config, robot_params} and loads the files.
GraphConfig loadGraphConfig(const ros::NodeHandle& nh);

std::string requireString(const ros::NodeHandle& nh, const std::string& name);
double requireDouble(const ros::NodeHandle& nh, const std::string& name, double min, double max);
int requireInt(const ros::NodeHandle& nh, const std::string& name, int min, int max);
// The topic name ~topics/<key>.
std::string topic(const ros::NodeHandle& private_nh, const std::string& key);

// Every subscription of the graph: lockstep traffic wants no Nagle delay.
inline ros::TransportHints transportHints() { return ros::TransportHints().tcpNoDelay(); }
// Queue length of every publisher and subscriber: lockstep keeps at most a couple of ticks in flight.
constexpr int kQueueSize = 100;
// For a node outside the lockstep loop (metrics_node): the sim does not wait for it, so nothing may drop.
constexpr int kUnboundedQueue = 0;

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
