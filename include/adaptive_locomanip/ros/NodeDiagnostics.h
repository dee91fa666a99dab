#pragma once
// A node's diagnostics: a diagnostic_updater on /diagnostics (the updater's own absolute topic; status
// names start with the node's resolved name, so robots in namespaces stay apart), the rate of the input
// that drives the node's tick (a FrequencyStatus around the expected rate, measured in ROS time: per second of
// the robot's clock) and the node's own tasks. It publishes every ~diagnostic_period (diagnostic_updater's
// param, default 1 s) from a timer, never from the tick: of ROS time in lockstep (the sim's, which may run
// faster or slower than the wall clock), of the wall clock in the real-time graph (<robot ns>/graph/realtime
// true, a1_hardware.launch): there a stalled sim stops ROS time, and the statuses still come, the input rate's
// "No events recorded" (ERROR) within kRateWindow periods. Nothing is published while ROS time is still 0.
#include <memory>
#include <string>

#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/update_functions.h>
#include <ros/node_handle.h>

#include "adaptive_locomanip/control/Health.h"

namespace adaptive_locomanip {
namespace ros_nodes {

// diagnostic_updater's Updater publishes a "Node starting up" status the moment a task is added, stamped
// ros::Time::now(): under use_sim_time before the first /clock that is 0, which diagnostic_aggregator
// warns about ("No timestamp set for diagnostic message"). This one publishes it only on a running clock;
// before, the first periodic update (its timer waits for the clock) is the first message.
class ClockedUpdater : public diagnostic_updater::Updater {
 public:
  using diagnostic_updater::Updater::Updater;

 private:
  void addedTaskCallback(DiagnosticTaskInternal&) override {
    if (!ros::Time::now().isZero()) broadcast(diagnostic_msgs::DiagnosticStatus::OK, "Node starting up");
  }
};

class NodeDiagnostics {
 public:
  // `node_name`: the node's resolved name (a nodelet's getName()); `input`: the topic whose messages
  // tickInput() counts, expected at `expected_rate` Hz (within kRateTolerance).
  NodeDiagnostics(ros::NodeHandle& nh, ros::NodeHandle& private_nh, const std::string& node_name,
                  const std::string& input, double expected_rate);
  // Once per message of the input (a counter under the FrequencyStatus's short lock).
  void tickInput() { input_rate_.tick(); }
  diagnostic_updater::Updater& updater() { return updater_; }

  static constexpr double kRateTolerance = 0.1;  // fraction of the expected rate either side
  static constexpr int kRateWindow = 5;          // reporting periods the rate is averaged over
  // Outgoing queue of /diagnostics. The nodelets of one process share one publication of the topic, whose
  // queue the first advertiser sets; diagnostic_updater advertises with 1, so the arrays that every node's
  // timer publishes at the same ROS time dropped one another (the MPC's status went missing in a 7 s run).
  static constexpr int kDiagnosticsQueue = 100;

 private:
  ros::Publisher queue_keeper_;  // advertised before updater_: the publication gets kDiagnosticsQueue
  ClockedUpdater updater_;
  double min_rate_, max_rate_;  // both the expected rate: FrequencyStatus reads them through pointers
  diagnostic_updater::FrequencyStatus input_rate_;
  ros::Timer timer_;           // lockstep: ROS time
  ros::WallTimer wall_timer_;  // real time: the wall clock
};

// The core's verdict into a diagnostic status (level and message).
void summarize(diagnostic_updater::DiagnosticStatusWrapper& status, const Health& health);

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
