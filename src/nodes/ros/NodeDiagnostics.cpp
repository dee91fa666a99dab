#include "adaptive_locomanip/ros/NodeDiagnostics.h"

#include <ros/names.h>

#include "adaptive_locomanip/ros/GraphConfig.h"

namespace adaptive_locomanip {
namespace ros_nodes {

NodeDiagnostics::NodeDiagnostics(ros::NodeHandle& nh, ros::NodeHandle& private_nh, const std::string& node_name,
                                 const std::string& input, double expected_rate)
    : queue_keeper_(nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", kDiagnosticsQueue)),
      updater_(nh, private_nh, node_name),
      min_rate_(expected_rate),
      max_rate_(expected_rate),
      input_rate_(diagnostic_updater::FrequencyStatusParam(&min_rate_, &max_rate_, kRateTolerance, kRateWindow),
                  "input rate (" + input + ")") {
  // The hardware is the robot: its namespace ("/" for a graph outside any).
  const std::string ns = ros::names::parentNamespace(private_nh.getNamespace());
  updater_.setHardwareID(ns == "/" ? "a1" : ns);
  updater_.add(input_rate_);
  bool realtime = false;
  private_nh.param(graphParam(private_nh, "realtime"), realtime, false);
  if (realtime) {
    wall_timer_ = nh.createWallTimer(ros::WallDuration(updater_.getPeriod()), [this](const ros::WallTimerEvent&) {
      if (!ros::Time::now().isZero()) updater_.force_update();  // a zero stamp: diagnostic_aggregator warns
    });
  } else {
    timer_ = nh.createTimer(ros::Duration(updater_.getPeriod()), [this](const ros::TimerEvent&) { updater_.force_update(); });
  }
}

void summarize(diagnostic_updater::DiagnosticStatusWrapper& status, const Health& health) {
  using diagnostic_msgs::DiagnosticStatus;
  const unsigned char level = health.level == HealthLevel::Ok     ? DiagnosticStatus::OK
                              : health.level == HealthLevel::Warn ? DiagnosticStatus::WARN
                                                                  : DiagnosticStatus::ERROR;
  status.summary(level, health.message);
}

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
