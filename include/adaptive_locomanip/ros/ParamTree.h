#pragma once
// The parameter server's tree under one name as a YAML::Node, so that the core's strict loaders
// (ControllerSettings, RobotParams) validate a param exactly as they validate the file it was loaded from.
// Scalars become YAML scalars in a form yaml-cpp reads back to the same value (doubles to 17 digits,
// NaN and infinities as .nan / .inf, which the loaders refuse by name); arrays become sequences and
// structs mappings. A base64 or date-time value, which no config file has, is refused naming its param.
#include <string>

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>
#include <yaml-cpp/yaml.h>

namespace adaptive_locomanip {
namespace ros_nodes {

// `name`: the param's full name, for the error (ParamError, one line naming the offending sub-param).
YAML::Node toYaml(const XmlRpc::XmlRpcValue& value, const std::string& name);

// toYaml of the param `name` (resolved against nh); throws ParamError when it is missing.
YAML::Node requireTree(const ros::NodeHandle& nh, const std::string& name);

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
