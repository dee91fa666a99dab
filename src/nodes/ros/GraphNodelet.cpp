#include "adaptive_locomanip/ros/GraphNodelet.h"

#include <atomic>
#include <chrono>
#include <exception>

#include <unistd.h>

#include <nodelet/loader.h>
#include <ros/master.h>

#include "adaptive_locomanip/common/ProcessState.h"

namespace adaptive_locomanip {
namespace ros_nodes {

namespace {
std::atomic<bool> init_failed{false};
constexpr double kWatchPeriod = 0.25;  // s (wall) between two checks of the inputs

double steadyNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The nodes publishing `topic`, from the master ("" when it cannot be asked).
std::vector<std::string> publishersOf(const std::string& topic) {
  std::vector<std::string> nodes;
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, false)) return nodes;
  XmlRpc::XmlRpcValue& pubs = payload[0];
  for (int i = 0; i < pubs.size(); ++i) {
    if (static_cast<std::string>(pubs[i][0]) != topic) continue;
    for (int j = 0; j < pubs[i][1].size(); ++j) nodes.push_back(pubs[i][1][j]);
  }
  return nodes;
}
}  // namespace

const char* tickStageName(int stage) {
  static const char* const kNames[] = {"the sim / robot side", "the gait scheduler", "the state estimator",
                                       "the adaptive force estimator", "the MPC", "the leg controller"};
  return stage >= 0 && stage < 6 ? kNames[stage] : "unknown";
}

bool graphInitFailed() { return init_failed; }

void GraphNodelet::onInit() {
  try {
    init();
    // Every node says which process it is, for another node's fault report (processState()).
    getPrivateNodeHandle().setParam("pid", static_cast<int>(getpid()));
    getPrivateNodeHandle().param("input_timeout", input_timeout_, kInputTimeout);
    if (!watch_.empty()) {
      watch_timer_ = watchHandle().createWallTimer(ros::WallDuration(kWatchPeriod),
                                                   [this](const ros::WallTimerEvent&) { checkInputs(); });
    }
  } catch (const std::exception& e) {
    NODELET_FATAL("%s", e.what());
    init_failed = true;
    ros::shutdown();
  }
}

int GraphNodelet::watchInput(const std::string& name, int stage) {
  std::lock_guard<std::mutex> lock(watch_mutex_);
  return watch_.add(name, stage);
}

void GraphNodelet::fedInput(int index, double stamp) {
  const double now = steadyNow();
  std::lock_guard<std::mutex> lock(watch_mutex_);
  watch_.feed(index, stamp, now);
}

void GraphNodelet::checkInputs() {
  {
    std::lock_guard<std::mutex> lock(watch_mutex_);
    if (!watch_.stalled(steadyNow(), input_timeout_)) return;
  }
  char head[96];
  std::snprintf(head, sizeof(head), "no input has advanced for %.1f s (wall): ", input_timeout_);
  onInputsStalled(head + diagnoseInputs());
}

void GraphNodelet::onInputsStalled(const std::string& diagnosis) { NODELET_ERROR("%s", diagnosis.c_str()); }

std::string GraphNodelet::diagnoseInputs() {
  InputWatch::Culprit c;
  std::string what;
  int stage = -1;
  std::string topic_name;
  {
    std::lock_guard<std::mutex> lock(watch_mutex_);
    c = watch_.culprit();
    if (c.index < 0) return "";
    what = watch_.describe(c);
    stage = watch_.inputs()[c.index].stage;
    topic_name = watch_.inputs()[c.index].name;
  }
  std::string out = what + " stopped first: from " + tickStageName(stage);
  const std::vector<std::string> nodes = publishersOf(topic_name);
  for (const std::string& node : nodes) {
    int pid = 0;
    const bool known = ros::param::get(node + "/pid", pid);
    out += ", " + node;
    if (known) out += " (pid " + std::to_string(pid) + ": " + processStateName(processState(pid)) + ")";
  }
  if (nodes.empty()) out += " (no publisher registered)";
  return out;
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
