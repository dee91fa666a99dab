// bag_recorder: writes every topic of the graph (~topics, config/topics.yaml, resolved in its namespace) plus
// /clock, /tf and /tf_static into a rosbag (~bag). Loaded into the graph's nodelet manager (sim.launch
// record:=true) it gets every message through the manager's own queue, unbounded: nothing is dropped however
// loaded the machine is (a separate `rosbag record` process keeps 100 messages per topic and, on this 2-core
// machine at a load of 7, lost 15-35 % of the ticks of push_5kg_8s). Listed before metrics_node, it is
// subscribed before the sim starts (the sim waits for metrics_node), so the bag holds every tick from the first.
// Bag time is the wall clock of receipt (the first tick's sim time 0 is below rosbag's TIME_MIN); every message
// keeps its sim-time header stamp.
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <pluginlib/class_list_macros.hpp>
#include <ros/message_event.h>
#include <rosbag/bag.h>
#include <topic_tools/shape_shifter.h>

#include "adaptive_locomanip/ros/GraphNodelet.h"

namespace adaptive_locomanip {
namespace ros_nodes {

class BagRecorderNodelet : public GraphNodelet {
 public:
  ~BagRecorderNodelet() override {
    subs_.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    bag_.close();
  }

 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    const std::string path = requireString(pnh, "bag");
    std::map<std::string, std::string> topics;
    if (!pnh.getParam("topics", topics)) throw ParamError("param " + pnh.resolveName("topics") + ": missing or not a map");
    std::set<std::string> names{"/clock", "/tf", "/tf_static"};
    for (const auto& kv : topics) names.insert(nh.resolveName(kv.second));
    try {
      const std::filesystem::path folder = std::filesystem::path(path).parent_path();
      if (!folder.empty()) std::filesystem::create_directories(folder);
      bag_.open(path, rosbag::bagmode::Write);
    } catch (const std::exception& e) {  // rosbag::BagException, std::filesystem::filesystem_error
      throw ParamError("param " + pnh.resolveName("bag") + ": cannot write " + path + ": " + e.what());
    }
    for (const std::string& name : names) {
      subs_.push_back(nh.subscribe<topic_tools::ShapeShifter>(
          name, kUnboundedQueue,
          boost::function<void(const ros::MessageEvent<const topic_tools::ShapeShifter>&)>(
              [this, name](const ros::MessageEvent<const topic_tools::ShapeShifter>& e) { write(name, e); }),
          ros::VoidConstPtr(), transportHints()));
    }
    NODELET_INFO("recording %zu topics to %s", names.size(), path.c_str());
  }

  void write(const std::string& topic, const ros::MessageEvent<const topic_tools::ShapeShifter>& e) {
    const ros::WallTime now = ros::WallTime::now();
    std::lock_guard<std::mutex> lock(mutex_);
    bag_.write(topic, ros::Time(now.sec, now.nsec), *e.getConstMessage(), e.getConnectionHeaderPtr());
  }

  std::mutex mutex_;  // executor:=nodelet calls back from several threads
  rosbag::Bag bag_;
  std::vector<ros::Subscriber> subs_;
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::BagRecorderNodelet, nodelet::Nodelet)
