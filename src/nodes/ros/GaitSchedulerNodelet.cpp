// gait_scheduler_node: cmd_vel -> GaitStage -> gait schedule + desired state, once per tick (triggered by
// the low-level state stamped t_k; the first one also gives the desired trajectory's start).
// Live cmd_vel limits: dynamic_reconfigure (cfg/VelocityLimits.cfg), applied at the next tick (a command
// beyond new limits is capped to them). Diagnostics: the input rate, the command and refused commands.
#include <cstdio>

#include <pluginlib/class_list_macros.hpp>

#include "adaptive_locomanip/VelocityLimitsConfig.h"
#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/Mailbox.h"
#include "adaptive_locomanip/control/EstimationStage.h"
#include "adaptive_locomanip/control/GaitStage.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/NodeDiagnostics.h"
#include "adaptive_locomanip/ros/Reconfigure.h"
#include "adaptive_locomanip/ros/TickSync.h"

namespace adaptive_locomanip {
namespace ros_nodes {

namespace {

VelocityLimitsConfig toConfig(const VelocityLimits& l) {
  VelocityLimitsConfig c;
  c.max_abs_vx = l.max_abs_vx;
  c.max_abs_vy = l.max_abs_vy;
  c.max_abs_yaw_rate = l.max_abs_yaw_rate;
  return c;
}

VelocityLimits fromConfig(const VelocityLimitsConfig& c) { return {c.max_abs_vx, c.max_abs_vy, c.max_abs_yaw_rate}; }

}  // namespace

class GaitSchedulerNodelet : public GraphNodelet {
 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = loadControllerConfig(pnh);
    frames_ = loadFrames(pnh);
    stage_ = std::make_unique<GaitStage>(config_.settings);
    schedule_pub_ = nh.advertise<GaitSchedule>(topic(pnh, "gait_schedule"), kQueueSize);
    desired_pub_ = nh.advertise<DesiredState>(topic(pnh, "desired_state"), kQueueSize);
    ack_pub_ = nh.advertise<geometry_msgs::Twist>(topic(pnh, "cmd_vel_ack"), 1, true);
    diagnostics_ = std::make_unique<NodeDiagnostics>(nh, pnh, getName(), topic(pnh, "imu"), 1.0 / config_.settings.dt);
    diagnostics_->updater().add("command", this, &GaitSchedulerNodelet::reportCommand);
    cmd_sub_ = subscribe<geometry_msgs::Twist>(nh, topic(pnh, "cmd_vel"),
                                               [this](const geometry_msgs::TwistConstPtr& m) { onCommand(*m); });
    imu_sub_ = subscribe<sensor_msgs::Imu>(nh, topic(pnh, "imu"),
                                           [this](const sensor_msgs::ImuConstPtr& m) { sync_.add<0>(m); });
    joint_sub_ = subscribe<sensor_msgs::JointState>(
        nh, topic(pnh, "joint_state"), [this](const sensor_msgs::JointStateConstPtr& m) { sync_.add<1>(m); });
    reconfigure_ = std::make_unique<ReconfigureServer<VelocityLimitsConfig>>(
        pnh, toConfig(config_.settings.safety.velocityLimits()), [this](const VelocityLimitsConfig& c) {
          const VelocityLimits l = fromConfig(c);
          l.validate("safety");
          limits_.post(l);
        });
  }

  void reportCommand(diagnostic_updater::DiagnosticStatusWrapper& status) {
    const VelocityLimits l = stage_->safety().velocityLimits();
    const VelocityCommand& c = stage_->desired().command();
    if (refused_ > refused_reported_) {
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                     std::to_string(refused_ - refused_reported_) + " cmd_vel refused since the last report");
    } else {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, started_ ? "following cmd_vel" : "waiting for the first state");
    }
    refused_reported_ = refused_;
    char buf[96];
    std::snprintf(buf, sizeof(buf), "vx %.3f, vy %.3f, yaw_rate %.3f", c.vx, c.vy, c.yaw_rate);
    status.add("command", buf);
    std::snprintf(buf, sizeof(buf), "|vx| %.3f, |vy| %.3f, |yaw_rate| %.3f", l.max_abs_vx, l.max_abs_vy,
                  l.max_abs_yaw_rate);
    status.add("limits", buf);
    status.add("cmd_vel refused", refused_);
  }

  // A NaN, infinite or out-of-limits cmd_vel is refused: the previous command stays, a warning at most once
  // per kRefusedWarningPeriod, and no echo (cmd_vel_ack carries only the commands the gait node took).
  void onCommand(const geometry_msgs::Twist& twist) {
    const VelocityCommand cmd = fromTwist(twist);
    try {
      GaitStage::validateCommand(stage_->safety(), cmd);
    } catch (const ConfigError& e) {
      ++refused_;
      NODELET_WARN_THROTTLE(kRefusedWarningPeriod, "cmd_vel refused, keeping the previous command: %s", e.what());
      return;
    }
    command_ = cmd;
    have_command_ = true;
    if (started_) stage_->setCommand(cmd);
    ack_pub_.publish(twist);
  }

  static constexpr double kRefusedWarningPeriod = 1.0;  // s

  void onTick(const sensor_msgs::ImuConstPtr& imu, const sensor_msgs::JointStateConstPtr& joints, bool repeat) {
    if (!repeat) {
      diagnostics_->tickInput();
      if (limits_.take(&new_limits_)) applyLimits(new_limits_);
      LowState low;
      try {
        low = lowStateFrom(*imu, *joints, nullptr);
      } catch (const std::invalid_argument& e) {
        NODELET_ERROR_THROTTLE(kBadMessageLogPeriod, "%s (message dropped)", e.what());
        return;
      }
      if (!started_) {
        stage_->reset(EstimationStage::initialBodyState(config_.params, config_.settings, low));
        if (have_command_) stage_->setCommand(command_);
        started_ = true;
      }
      auto schedule = boost::make_shared<GaitSchedule>(toMsg(stage_->update()));
      auto desired = boost::make_shared<DesiredState>(toMsg(stage_->desired().sample(), frames_));
      schedule->header.stamp = desired->header.stamp = imu->header.stamp;
      schedule_ = schedule;
      desired_ = desired;
    }
    schedule_pub_.publish(schedule_);
    desired_pub_.publish(desired_);
  }

  // Validated when posted. The command being followed (or waiting for the start) is capped to them.
  void applyLimits(const VelocityLimits& limits) {
    if (stage_->setVelocityLimits(limits)) {
      const VelocityCommand& c = stage_->desired().command();
      NODELET_WARN("new cmd_vel limits: the command is capped to vx %.3f, vy %.3f, yaw_rate %.3f", c.vx, c.vy,
                   c.yaw_rate);
    }
    command_ = GaitStage::capCommand(limits, command_);
  }

  ControllerConfig config_;
  Frames frames_;  // the robot's tf prefix applied (loadFrames)
  std::unique_ptr<GaitStage> stage_;
  Mailbox<VelocityLimits> limits_;  // from the reconfigure callback to the tick
  VelocityLimits new_limits_;
  std::unique_ptr<ReconfigureServer<VelocityLimitsConfig>> reconfigure_;
  std::unique_ptr<NodeDiagnostics> diagnostics_;
  long refused_ = 0, refused_reported_ = 0;
  VelocityCommand command_;
  bool have_command_ = false;
  bool started_ = false;
  // Published as shared pointers: zero-copy between nodelets.
  GaitScheduleConstPtr schedule_;
  DesiredStateConstPtr desired_;
  ros::Publisher schedule_pub_, desired_pub_, ack_pub_;
  ros::Subscriber cmd_sub_, imu_sub_, joint_sub_;
  TickSync<sensor_msgs::Imu, sensor_msgs::JointState> sync_{
      [this](const sensor_msgs::ImuConstPtr& i, const sensor_msgs::JointStateConstPtr& j, bool r) { onTick(i, j, r); }};
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::GaitSchedulerNodelet, nodelet::Nodelet)
