#pragma once
// Base of the graph's nodelets: init() parses params and wires topics; any error there is reported as
// one line naming it and the node (with a nodelet manager: the whole graph) refuses to start.
//
// Every stamped per-tick input subscribed through subscribe() is watched (common/InputWatch.h): when
// none has advanced for ~input_timeout (s wall, default kInputTimeout), onInputsStalled() gets one line
// naming the input where the flow broke, the node that publishes it and the state of its process (gone,
// stopped, running); by default it is logged as an error, once per stall.
#include <mutex>
#include <string>

#include <boost/function.hpp>
#include <boost/make_shared.hpp>
#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "adaptive_locomanip/common/InputWatch.h"
#include "adaptive_locomanip/ros/GraphConfig.h"
#include "adaptive_locomanip/ros/TickStage.h"

namespace adaptive_locomanip {
namespace ros_nodes {

// s (wall) without any input advancing before a node reports a stall: three times sim_node's
// command_timeout (config/ros.yaml, 1 s), so that a lost controller is reported by the sim first (it
// names the missing LowCmd and ends the run), and only a stalled sim or robot side by the controllers.
constexpr double kInputTimeout = 3.0;

class GraphNodelet : public nodelet::Nodelet {
 protected:
  virtual void init() = 0;

  // stage: the tick stage that publishes the topic, when not its type's (kTickStage; e.g. ground_forces comes
  // from the leg controller in real time); -1: not watched.
  template <class M, class F>
  ros::Subscriber subscribe(ros::NodeHandle& nh, const std::string& topic_name, F&& callback,
                            int queue_size = kQueueSize, int stage = kTickStage<M>) {
    boost::function<void(const boost::shared_ptr<const M>&)> cb(std::forward<F>(callback));
    if constexpr (kTickStage<M> >= 0) {
      if (stage < 0) return nh.subscribe<M>(topic_name, queue_size, cb, ros::VoidConstPtr(), transportHints());
      const int index = watchInput(nh.resolveName(topic_name), stage);
      cb = [this, index, inner = cb](const boost::shared_ptr<const M>& m) {
        fedInput(index, m->header.stamp.toSec());
        inner(m);
      };
    }
    return nh.subscribe<M>(topic_name, queue_size, cb, ros::VoidConstPtr(), transportHints());
  }

  // On the watch's timer (the callback queue of watchHandle()). Default: logs `diagnosis` as an error.
  virtual void onInputsStalled(const std::string& diagnosis);
  // The node handle whose callback queue runs the watch's timer (a node whose callbacks run on a queue
  // of its own returns that one's: it must be ownQueue()).
  virtual ros::NodeHandle& watchHandle() { return getNodeHandle(); }
  // The queue of a node whose callbacks run on a thread of their own (which the node stops in its destructor).
  // It lives here, not in the node, to outlive the watch's timer (a member of this base, destroyed after the
  // node's members): a timer whose queue is gone aborts the process as it goes (boost::lock_error in
  // CallbackQueue::removeByID), which metrics_node's own queue did at every real-time shutdown.
  ros::CallbackQueue& ownQueue() { return own_queue_; }
  // One line: the input where the flow broke (InputWatch::culprit), the node publishing it, its process'
  // state; "" when the node watches no input.
  std::string diagnoseInputs();

 private:
  void onInit() final;
  int watchInput(const std::string& name, int stage);
  void fedInput(int index, double stamp);
  void checkInputs();

  ros::CallbackQueue own_queue_;  // before watch_timer_ (and the node's members): destroyed after them
  std::mutex watch_mutex_;
  InputWatch watch_;  // guarded by watch_mutex_
  double input_timeout_ = kInputTimeout;
  ros::WallTimer watch_timer_;
};

// Set when a nodelet's init() failed (the standalone executables exit with status 1).
bool graphInitFailed();

// main() of a thin *_node executable: loads nodelet `type` into this process under the node's name.
int runStandalone(int argc, char** argv, const std::string& default_name, const std::string& type);

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
