// scenario_playback_node (simulation only, real-time graph): plays a scenario's piecewise-constant command
// on cmd_vel by the robot's clock (the stamps of the imu messages), as a user's joystick would: the
// controller takes it whenever it arrives. The scenario's object events are the sim's (MujocoSim applies
// them at their time) and the end of the run is metrics_node's (at `duration`). The lockstep sim_node
// plays the command itself: there a change must reach one exact tick (cmd_vel_ack).
#include <pluginlib/class_list_macros.hpp>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/control/GaitStage.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/NodeDiagnostics.h"

namespace adaptive_locomanip {
namespace ros_nodes {

class ScenarioPlaybackNodelet : public GraphNodelet {
 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = loadGraphConfig(pnh);
    const Scenario& sc = config_.scenario;
    for (std::size_t i = 0; i < sc.command.size(); ++i) {
      try {
        GaitStage::validateCommand(config_.settings.safety, sc.command[i].cmd);
      } catch (const ConfigError& e) {
        throw ParamError(sc.path + ": command[" + std::to_string(i) + "]: " + e.what());
      }
    }
    cmd_vel_pub_ = nh.advertise<geometry_msgs::Twist>(topic(pnh, "cmd_vel"), kQueueSize, true);
    diagnostics_ = std::make_unique<NodeDiagnostics>(nh, pnh, getName(), topic(pnh, "imu"), 1.0 / config_.settings.dt);
    diagnostics_->updater().add("command", [this](diagnostic_updater::DiagnosticStatusWrapper& status) {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, have_current_ ? "playing the scenario's command" : "waiting for the robot's clock");
      status.add("vx", current_.vx);
      status.add("vy", current_.vy);
      status.add("yaw_rate", current_.yaw_rate);
    });
    imu_sub_ = subscribe<sensor_msgs::Imu>(nh, topic(pnh, "imu"), [this](const sensor_msgs::ImuConstPtr& m) {
      diagnostics_->tickInput();
      onTime(m->header.stamp.toSec());
    });
  }

  void onTime(double t) {
    const VelocityCommand c = config_.scenario.commandAt(t);
    if (have_current_ && c.vx == current_.vx && c.vy == current_.vy && c.yaw_rate == current_.yaw_rate) return;
    current_ = c;
    have_current_ = true;
    cmd_vel_pub_.publish(toTwist(c));
    NODELET_INFO("t=%.3f: cmd_vel vx %.3f vy %.3f yaw_rate %.3f", t, c.vx, c.vy, c.yaw_rate);
  }

  GraphConfig config_;
  VelocityCommand current_;
  bool have_current_ = false;
  ros::Publisher cmd_vel_pub_;
  ros::Subscriber imu_sub_;
  std::unique_ptr<NodeDiagnostics> diagnostics_;
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::ScenarioPlaybackNodelet, nodelet::Nodelet)
