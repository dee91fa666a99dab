// graph_manager_node: a nodelet manager that loads the graph's nodelets itself, in-process, from
// ~nodelets ["name/Class", ...] (adaptive_locomanip/<Class> under the node name <its namespace>/<name>). Unlike
// `nodelet load` clients it never waits on a service: with /use_sim_time set and no /clock yet, those
// clients can sleep forever in sim time before the sim nodelet that would publish /clock is loaded.
//
// ~executor:
//   single_thread (default): every nodelet's callbacks run on this process's main thread, from one
//     queue. In lockstep the graph is a chain (sim -> gait/estimator -> adaptive -> MPC -> leg -> sim)
//     with nothing to overlap, and nodelet's worker pool costs two thread hand-offs per callback (its
//     manager thread, then a worker) for ~35 callbacks a tick; here a tick costs two hand-offs in all
//     (to and from the sim's own lockstep thread). Results are the same: nodes synchronise on stamps.
//     ~spin_wait (s wall, default 0): poll the queue that long before sleeping on it.
//     ~realtime_priority (default 0: none): SCHED_FIFO for the callback thread once the nodelets are
//     loaded, where the system allows it (a1_hardware.launch: the real-time controller chain); then every
//     other thread of the process not already real time (roscpp's, the nodelets' spinners and workers) at
//     SCHED_FIFO 1, looked for again every second (threads started since).
//     ~stall_trace (s wall, default 0: off): a StallWatch on the callback thread; every time it runs no
//     callback for that long, one warning (at most one a second, the others counted) says what it was
//     doing: waiting for input, or inside a callback and on what (a lock and its owner thread, I/O, not
//     run). Its watcher thread runs at SCHED_FIFO 90 when the callback thread is real-time.
//   nodelet: nodelet::Loader with ~num_worker_threads workers. Use it when the graph runs against
//     hardware in real time, where a 2 ms MPC solve must not hold up the 1 kHz leg controller.
//
// ~expand_robots (sim.launch: true): when graph/scenario has a `robots:` list, the controller nodelets of
// ~nodelets are loaded once per robot, as /<ns>/<robot>/<node>, with the params the launch loaded for the
// one-robot graph copied under /<ns>/<robot>/ (controller/, a1/, graph/, each node's own) and tf_prefix
// <robot>; sim_node and metrics_node stay in the manager's namespace and serve every robot (robot_graphs).
// roslaunch cannot read the scenario, so this is how `scenario.launch scenario:=...` runs a robots: file;
// launch/robots.launch does the same with one manager per robot (and nodelets:=false).
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <nodelet/loader.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_loader.hpp>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/StallWatch.h"
#include "adaptive_locomanip/common/ThreadPriority.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/scenario/Scenario.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"

namespace {

struct Entry {
  std::string name, type;
};

bool parseEntries(const ros::NodeHandle& pnh, std::vector<Entry>* entries) {
  std::vector<std::string> nodelets;
  if (!pnh.getParam("nodelets", nodelets) || nodelets.empty()) {
    ROS_FATAL("param %s: missing or not a list of \"name/Class\"", pnh.resolveName("nodelets").c_str());
    return false;
  }
  for (const std::string& entry : nodelets) {
    const std::size_t slash = entry.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == entry.size()) {
      ROS_FATAL("param %s: entry '%s' is not \"name/Class\"", pnh.resolveName("nodelets").c_str(), entry.c_str());
      return false;
    }
    // In the manager's own namespace (<group ns="a1"> gives /a1/sim_node, ...), as a nodelet manager does.
    entries->push_back({ros::names::append(ros::this_node::getNamespace(), entry.substr(0, slash)),
                        "adaptive_locomanip/" + entry.substr(slash + 1)});
  }
  return true;
}

// The nodelets that serve every robot of a scene from the manager's namespace; the others are per robot.
bool isSceneNodelet(const std::string& type) {
  return type == "adaptive_locomanip/SimNodelet" || type == "adaptive_locomanip/MetricsNodelet" ||
         type == "adaptive_locomanip/BagRecorderNodelet";
}

bool copyParam(const std::string& from, const std::string& to) {
  XmlRpc::XmlRpcValue v;
  if (!ros::param::get(from, v)) {
    ROS_FATAL("param %s: missing (needed for each robot of the scenario's robots:)", from.c_str());
    return false;
  }
  ros::param::set(to, v);
  return true;
}

// See ~expand_robots above. False (and one line) when the scenario cannot be read or a param is missing.
bool expandRobotGraphs(std::vector<Entry>* entries) {
  const std::string ns = ros::this_node::getNamespace();
  const auto at = [&](const std::string& name) { return ros::names::append(ns, name); };
  std::string path;
  if (!ros::param::get(at("graph/scenario"), path)) {
    ROS_FATAL("param %s: missing or not a string", at("graph/scenario").c_str());
    return false;
  }
  adaptive_locomanip::Scenario sc;
  try {
    sc = adaptive_locomanip::Scenario::load(path, adaptive_locomanip::ScenarioRunner::defaultRobotModelPath());
  } catch (const adaptive_locomanip::ConfigError& e) {
    ROS_FATAL("%s: %s", path.c_str(), e.what());
    return false;
  }
  if (!sc.robots_given) return true;
  std::vector<Entry> expanded;
  std::string names;
  for (const Entry& e : *entries) {
    if (isSceneNodelet(e.type)) expanded.push_back(e);
  }
  for (const adaptive_locomanip::ScenarioRobot& r : sc.robots) {
    const std::string robot = at(r.placement.name);
    names += (names.empty() ? "" : " ") + r.placement.name;
    for (const char* tree : {"controller", "a1", "graph"}) {
      if (!copyParam(at(tree), ros::names::append(robot, tree))) return false;
    }
    ros::param::set(ros::names::append(robot, "tf_prefix"), r.placement.name);
    for (const Entry& e : *entries) {
      if (isSceneNodelet(e.type)) continue;
      const std::string node = ros::names::append(robot, e.name.substr(e.name.rfind('/') + 1));
      if (!copyParam(e.name, node)) return false;
      expanded.push_back({node, e.type});
    }
  }
  ros::param::set(at("sim_node/robot_graphs"), true);
  ros::param::set(at("sim_node/robots"), names);
  ros::param::set(at("metrics_node/robot_graphs"), true);
  ROS_INFO("scenario %s: robots %s, each with its own controller nodelets", path.c_str(), names.c_str());
  *entries = expanded;
  return true;
}

int runWithNodeletLoader(const std::vector<Entry>& entries) {
  nodelet::Loader loader(false);
  const nodelet::M_string no_remappings;
  const nodelet::V_string no_argv;
  for (const Entry& e : entries) {
    if (!loader.load(e.name, e.type, no_remappings, no_argv) || adaptive_locomanip::ros_nodes::graphInitFailed()) {
      ROS_FATAL("nodelet %s (%s) failed to load", e.name.c_str(), e.type.c_str());
      return 1;
    }
  }
  ros::spin();
  return adaptive_locomanip::ros_nodes::graphInitFailed() ? 1 : 0;
}

// After the nodelets are loaded: the callback thread at SCHED_FIFO `priority` if > 0 and the system allows
// it, else a warning and normal scheduling (the process' other threads: raiseOtherThreads).
void raiseCallbackThread(int priority) {
  if (priority <= 0) return;
  std::string why;
  if (adaptive_locomanip::setRealtimePriority(priority, &why)) {
    ROS_INFO("callback thread at SCHED_FIFO priority %d", priority);
  } else {
    ROS_WARN("callback thread keeps normal scheduling (SCHED_FIFO %d refused: %s)", priority, why.c_str());
  }
}

// The process' other threads when the callback thread is real time: roscpp's (network poll, XMLRPC, rosout,
// its internal queue, timers), the spinners and worker threads of the nodelets, each at the lowest real-time
// priority: above every normal process (a thread holding a lock or queue the controller chain needs, such as
// roscpp's publication lock its poll thread takes, is not kept off the CPU by normal load), below every loop.
constexpr int kOtherThreadsPriority = 1;
// s (wall) between looks for threads created since (roscpp's timer threads start with the first timer, a
// nodelet's threads when it starts them); a look costs two system calls a thread.
constexpr double kThreadRecheckPeriod = 1.0;

// Raises the threads of this process below real time to kOtherThreadsPriority; one line when it raised any
// (`first`: the whole count, always) and one warning, the first time, when the system refused. False once
// refused (the caller stops looking).
bool raiseOtherThreads(bool first) {
  const adaptive_locomanip::ThreadRaise r = adaptive_locomanip::raiseNormalThreads(kOtherThreadsPriority);
  if (r.refused > 0) {
    ROS_WARN("%d threads of this process keep normal scheduling (SCHED_FIFO %d refused: %s); %d raised", r.refused,
             kOtherThreadsPriority, r.why.c_str(), r.raised);
    return false;
  }
  if (first) {
    ROS_INFO("%d threads below real time raised to SCHED_FIFO %d (%d already real time)%s%s", r.raised,
             kOtherThreadsPriority, r.realtime, r.names.empty() ? "" : ": ", r.names.c_str());
  } else if (r.raised > 0) {
    ROS_INFO("%d thread(s) started since raised to SCHED_FIFO %d: %s", r.raised, kOtherThreadsPriority, r.names.c_str());
  }
  return true;
}

constexpr int kStallWatchPriority = 90;  // above the callback thread's and the bridge loop's (80)
constexpr double kStallWatchPoll = 0.002;  // s
constexpr double kStallReportPeriod = 1.0;  // s (wall): at most one warning this often

// The warning of a StallWatch (called on its watcher thread only): one a second, the others counted.
adaptive_locomanip::StallWatch::Report stallWarning() {
  return [last = ros::WallTime(), skipped = 0L](const std::string& line) mutable {
    const ros::WallTime now = ros::WallTime::now();
    if (!last.isZero() && (now - last).toSec() < kStallReportPeriod) {
      ++skipped;
      return;
    }
    ROS_WARN("callback thread: %s%s", line.c_str(),
             skipped > 0 ? (" (" + std::to_string(skipped) + " more stalls since the last warning)").c_str() : "");
    last = now;
    skipped = 0;
  };
}

int runSingleThreaded(const std::vector<Entry>& entries, double spin_wait, int priority, double stall_trace) {
  pluginlib::ClassLoader<nodelet::Nodelet> classes("nodelet", "nodelet::Nodelet");
  ros::CallbackQueue queue;
  std::vector<boost::shared_ptr<nodelet::Nodelet>> instances;  // destroyed before `classes`
  const nodelet::M_string no_remappings;
  const nodelet::V_string no_argv;
  for (const Entry& e : entries) {
    try {
      instances.push_back(classes.createInstance(e.type));
    } catch (const pluginlib::PluginlibException& ex) {
      ROS_FATAL("nodelet %s (%s) failed to load: %s", e.name.c_str(), e.type.c_str(), ex.what());
      return 1;
    }
    instances.back()->init(e.name, no_remappings, no_argv, &queue, &queue);
    if (adaptive_locomanip::ros_nodes::graphInitFailed()) {
      ROS_FATAL("nodelet %s (%s) failed to load", e.name.c_str(), e.type.c_str());
      return 1;
    }
  }
  raiseCallbackThread(priority);
  bool raise_others = priority > 0 && raiseOtherThreads(true);
  ros::WallTime next_raise = ros::WallTime::now() + ros::WallDuration(kThreadRecheckPeriod);
  std::unique_ptr<adaptive_locomanip::StallWatch> stalls;
  if (stall_trace > 0.0) {
    stalls = std::make_unique<adaptive_locomanip::StallWatch>(stall_trace, std::min(kStallWatchPoll, 0.5 * stall_trace),
                                          priority > 0 ? kStallWatchPriority : 0, stallWarning());
    stalls->setWorkQueue(&queue, sizeof queue);
  }
  constexpr double kIdleWait = 0.1;  // s (wall): how long one wait for callbacks may block
  while (ros::ok()) {
    if (stalls) {
      while (queue.callOne(ros::WallDuration(0)) == ros::CallbackQueue::Called) stalls->tick();
    } else {
      queue.callAvailable(ros::WallDuration(0));
    }
    // Poll for up to spin_wait before sleeping: in lockstep the next callback is one sim step away.
    const ros::WallTime spin_until = ros::WallTime::now() + ros::WallDuration(spin_wait);
    while (queue.isEmpty() && ros::ok() && ros::WallTime::now() < spin_until) {
    }
    if (queue.isEmpty()) {
      // With a StallWatch, what this wait calls counts as progress, and nothing else: a callback that cannot run
      // yet (TryAgain) leaves the queue non-empty and the loop above spinning without progress, which the
      // watch must see as a stall (it counted every pass as progress before).
      if (!stalls) {
        queue.callAvailable(ros::WallDuration(kIdleWait));
      } else if (queue.callOne(ros::WallDuration(kIdleWait)) == ros::CallbackQueue::Called) {
        stalls->tick();
      }
    }
    if (raise_others && ros::WallTime::now() >= next_raise) {
      raise_others = raiseOtherThreads(false);
      next_raise = ros::WallTime::now() + ros::WallDuration(kThreadRecheckPeriod);
    }
  }
  instances.clear();
  return adaptive_locomanip::ros_nodes::graphInitFailed() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "graph_manager");
  ros::NodeHandle pnh("~");
  std::vector<Entry> entries;
  if (!parseEntries(pnh, &entries)) return 1;
  bool expand_robots = false;
  if (pnh.hasParam("expand_robots") && !pnh.getParam("expand_robots", expand_robots)) {
    ROS_FATAL("param %s: not a bool", pnh.resolveName("expand_robots").c_str());
    return 1;
  }
  if (expand_robots && !expandRobotGraphs(&entries)) return 1;
  std::string executor = "single_thread";
  if (pnh.hasParam("executor") && !pnh.getParam("executor", executor)) {
    ROS_FATAL("param %s: not a string", pnh.resolveName("executor").c_str());
    return 1;
  }
  double spin_wait = 0.0;
  if (pnh.hasParam("spin_wait") && (!pnh.getParam("spin_wait", spin_wait) || !(spin_wait >= 0.0 && spin_wait <= 0.01))) {
    ROS_FATAL("param %s: must be a number of seconds in [0, 0.01]", pnh.resolveName("spin_wait").c_str());
    return 1;
  }
  int priority = 0;
  if (pnh.hasParam("realtime_priority") &&
      (!pnh.getParam("realtime_priority", priority) || priority < 0 || priority > 99)) {
    ROS_FATAL("param %s: must be an integer in [0, 99]", pnh.resolveName("realtime_priority").c_str());
    return 1;
  }
  if (priority > 0 && executor != "single_thread") {
    ROS_FATAL("param %s: only with executor single_thread", pnh.resolveName("realtime_priority").c_str());
    return 1;
  }
  double stall_trace = 0.0;
  if (pnh.hasParam("stall_trace") &&
      (!pnh.getParam("stall_trace", stall_trace) || !(stall_trace >= 0.0 && stall_trace <= 10.0))) {
    ROS_FATAL("param %s: must be a number of seconds in [0, 10]", pnh.resolveName("stall_trace").c_str());
    return 1;
  }
  if (stall_trace > 0.0 && executor != "single_thread") {
    ROS_FATAL("param %s: only with executor single_thread", pnh.resolveName("stall_trace").c_str());
    return 1;
  }
  if (executor == "single_thread") return runSingleThreaded(entries, spin_wait, priority, stall_trace);
  if (executor == "nodelet") return runWithNodeletLoader(entries);
  ROS_FATAL("param %s: must be single_thread or nodelet, got '%s'", pnh.resolveName("executor").c_str(),
            executor.c_str());
  return 1;
}
