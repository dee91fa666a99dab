// graph_manager_node: a nodelet manager that loads the graph's nodelets itself, in-process, from
// ~nodelets ["name/Class", ...] (adaptive_locomanip/<Class> under the node name /<name>). Unlike
// `nodelet load` clients it never waits on a service: with /use_sim_time set and no /clock yet, those
// clients can sleep forever in sim time before the sim nodelet that would publish /clock is loaded.
#include <string>
#include <vector>

#include <nodelet/loader.h>
#include <ros/ros.h>

#include "adaptive_locomanip/ros/GraphNodelet.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "graph_manager");
  ros::NodeHandle pnh("~");
  std::vector<std::string> nodelets;
  if (!pnh.getParam("nodelets", nodelets) || nodelets.empty()) {
    ROS_FATAL("param %s: missing or not a list of \"name/Class\"", pnh.resolveName("nodelets").c_str());
    return 1;
  }
  nodelet::Loader loader(false);
  const nodelet::M_string no_remappings;
  const nodelet::V_string no_argv;
  for (const std::string& entry : nodelets) {
    const std::size_t slash = entry.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == entry.size()) {
      ROS_FATAL("param %s: entry '%s' is not \"name/Class\"", pnh.resolveName("nodelets").c_str(), entry.c_str());
      return 1;
    }
    const std::string name = "/" + entry.substr(0, slash);
    const std::string type = "adaptive_locomanip/" + entry.substr(slash + 1);
    if (!loader.load(name, type, no_remappings, no_argv) || adaptive_locomanip::ros_nodes::graphInitFailed()) {
      ROS_FATAL("nodelet %s (%s) failed to load", name.c_str(), type.c_str());
      return 1;
    }
  }
  ros::spin();
  return adaptive_locomanip::ros_nodes::graphInitFailed() ? 1 : 0;
}
