#pragma once
// Base of the graph's nodelets: init() parses params and wires topics; any error there is reported as
// one line naming it and the node (with a nodelet manager: the whole graph) refuses to start.
#include <string>

#include <boost/function.hpp>
#include <boost/make_shared.hpp>
#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include "adaptive_locomanip/ros/GraphConfig.h"

namespace adaptive_locomanip {
namespace ros_nodes {

class GraphNodelet : public nodelet::Nodelet {
 protected:
  virtual void init() = 0;

  template <class M, class F>
  ros::Subscriber subscribe(ros::NodeHandle& nh, const std::string& topic_name, F&& callback,
                            int queue_size = kQueueSize) {
    return nh.subscribe<M>(topic_name, queue_size,
                           boost::function<void(const boost::shared_ptr<const M>&)>(std::forward<F>(callback)),
                           ros::VoidConstPtr(), transportHints());
  }

 private:
  void onInit() final;
};

// Set when a nodelet's init() failed (the standalone executables exit with status 1).
bool graphInitFailed();

// main() of a thin *_node executable: loads nodelet `type` into this process under the node's name.
int runStandalone(int argc, char** argv, const std::string& default_name, const std::string& type);

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
