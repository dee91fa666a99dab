#include "adaptive_locomanip/ros/GraphNodelet.h"

#include <atomic>
#include <exception>

#include <nodelet/loader.h>

namespace adaptive_locomanip {
namespace ros_nodes {

namespace {
std::atomic<bool> init_failed{false};
}  // namespace

bool graphInitFailed() { return init_failed; }

void GraphNodelet::onInit() {
  try {
    init();
  } catch (const std::exception& e) {
    NODELET_FATAL("%s", e.what());
    init_failed = true;
    ros::shutdown();
  }
}

int runStandalone(int argc, char** argv, const std::string& default_name, const std::string& type) {
  ros::init(argc, argv, default_name);
  nodelet::Loader loader(false);
  nodelet::V_string my_argv(argv + 1, argv + argc);
  if (!loader.load(ros::this_node::getName(), type, ros::names::getRemappings(), my_argv)) return 1;
  ros::spin();
  return graphInitFailed() ? 1 : 0;
}

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
