#pragma once
// A dynamic_reconfigure server on a node's private namespace whose every request the core validates:
// `apply` throws ConfigError to refuse (the previous values are kept and sent back, with the reason in
// the config's `result` and a warning), else hands the values over to the node's tick (a Mailbox: applied
// at its next tick). The server starts from the values the node loaded (current and default), so the
// .cfg's placeholder defaults are never served.
#include <functional>
#include <string>

#include <boost/thread/recursive_mutex.hpp>
#include <dynamic_reconfigure/server.h>
#include <ros/console.h>

#include "adaptive_locomanip/common/ConfigError.h"

namespace adaptive_locomanip {
namespace ros_nodes {

template <class Config>
class ReconfigureServer {
 public:
  using Apply = std::function<void(const Config&)>;

  ReconfigureServer(const ros::NodeHandle& private_nh, Config loaded, Apply apply)
      : server_(mutex_, private_nh), name_(private_nh.getNamespace()), apply_(std::move(apply)) {
    loaded.result = "loaded";
    applied_ = loaded;
    server_.setConfigDefault(loaded);
    server_.updateConfig(loaded);
    server_.setCallback([this](Config& config, uint32_t) { onRequest(config); });
  }

 private:
  void onRequest(Config& config) {
    try {
      apply_(config);
      config.result = "applied";
      applied_ = config;
    } catch (const ConfigError& e) {
      ROS_WARN("%s: reconfigure refused, previous values kept: %s", name_.c_str(), e.what());
      config = applied_;
      config.result = std::string("refused: ") + e.what();
    }
  }

  boost::recursive_mutex mutex_;  // dynamic_reconfigure's, declared before the server that uses it
  dynamic_reconfigure::Server<Config> server_;
  std::string name_;
  Apply apply_;
  Config applied_;
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
