// gait_scheduler_node: cmd_vel -> GaitStage -> gait schedule + desired state, once per tick (triggered by
// the low-level state stamped t_k; the first one also gives the desired trajectory's start).
#include <pluginlib/class_list_macros.hpp>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/control/EstimationStage.h"
#include "adaptive_locomanip/control/GaitStage.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/TickSync.h"

namespace adaptive_locomanip {
namespace ros_nodes {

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
    cmd_sub_ = subscribe<geometry_msgs::Twist>(nh, topic(pnh, "cmd_vel"),
                                               [this](const geometry_msgs::TwistConstPtr& m) { onCommand(*m); });
    imu_sub_ = subscribe<sensor_msgs::Imu>(nh, topic(pnh, "imu"),
                                           [this](const sensor_msgs::ImuConstPtr& m) { sync_.add<0>(m); });
    joint_sub_ = subscribe<sensor_msgs::JointState>(
        nh, topic(pnh, "joint_state"), [this](const sensor_msgs::JointStateConstPtr& m) { sync_.add<1>(m); });
  }

  // A NaN, infinite or out-of-limits cmd_vel is refused: the previous command stays, a warning at most once
  // per kRefusedWarningPeriod, and no echo (cmd_vel_ack carries only the commands the gait node took).
  void onCommand(const geometry_msgs::Twist& twist) {
    const VelocityCommand cmd = fromTwist(twist);
    try {
      GaitStage::validateCommand(config_.settings.safety, cmd);
    } catch (const ConfigError& e) {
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

  ControllerConfig config_;
  Frames frames_;  // the robot's tf prefix applied (loadFrames)
  std::unique_ptr<GaitStage> stage_;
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
