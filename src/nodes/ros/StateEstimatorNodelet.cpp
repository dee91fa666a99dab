// state_estimator_node: imu + joint_state + foot_forces + gait schedule -> EstimationStage -> the full
// estimate (BodyEstimate), REP-105 odometry and tf odom -> trunk, joint_states for robot_state_publisher.
#include <cmath>

#include <geometry_msgs/TransformStamped.h>
#include <pluginlib/class_list_macros.hpp>
#include <tf2_ros/transform_broadcaster.h>

#include "adaptive_locomanip/control/EstimationStage.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/NodeDiagnostics.h"
#include "adaptive_locomanip/ros/TickSync.h"

namespace adaptive_locomanip {
namespace ros_nodes {

class StateEstimatorNodelet : public GraphNodelet {
 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = loadControllerConfig(pnh);
    frames_ = loadFrames(pnh);
    publish_tf_ = pnh.param("publish_tf", true);
    stage_ = std::make_unique<EstimationStage>(config_.params, config_.settings);
    body_pub_ = nh.advertise<BodyEstimate>(topic(pnh, "body_estimate"), kQueueSize);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>(topic(pnh, "odom"), kQueueSize);
    joints_pub_ = nh.advertise<sensor_msgs::JointState>(topic(pnh, "joint_states"), kQueueSize);
    diagnostics_ = std::make_unique<NodeDiagnostics>(nh, pnh, getName(), topic(pnh, "imu"), 1.0 / config_.settings.dt);
    diagnostics_->updater().add("estimator health", this, &StateEstimatorNodelet::reportHealth);
    imu_sub_ = subscribe<sensor_msgs::Imu>(nh, topic(pnh, "imu"),
                                           [this](const sensor_msgs::ImuConstPtr& m) { sync_.add<0>(m); });
    joint_sub_ = subscribe<sensor_msgs::JointState>(
        nh, topic(pnh, "joint_state"), [this](const sensor_msgs::JointStateConstPtr& m) { sync_.add<1>(m); });
    feet_sub_ = subscribe<FootForces>(nh, topic(pnh, "foot_forces"),
                                      [this](const FootForcesConstPtr& m) { sync_.add<2>(m); });
    gait_sub_ = subscribe<GaitSchedule>(nh, topic(pnh, "gait_schedule"),
                                        [this](const GaitScheduleConstPtr& m) { sync_.add<3>(m); });
  }

  // The estimate's sanity (Health.h): finite, not fallen, a plausible speed, a trusted velocity.
  void reportHealth(diagnostic_updater::DiagnosticStatusWrapper& status) {
    if (!started_) {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "waiting for the first state");
      return;
    }
    const EstimationOutput& est = stage_->output();
    const Eigen::Matrix<double, 18, 18> P = stage_->estimator().covariance();
    summarize(status, estimatorHealth(est.body, est.fallen, P));
    status.add("speed (m/s)", est.body.vel.norm());
    status.add("velocity std (m/s)", std::sqrt(P.diagonal().segment<3>(3).maxCoeff()));
    status.add("height (m)", est.body.pos.z());
    status.add("fallen", est.fallen ? "true" : "false");
  }

  void onTick(const sensor_msgs::ImuConstPtr& imu, const sensor_msgs::JointStateConstPtr& joints,
              const FootForcesConstPtr& feet, const GaitScheduleConstPtr& gait, bool repeat) {
    const ros::Time stamp = imu->header.stamp;
    if (!repeat) {
      diagnostics_->tickInput();
      LowState low;
      try {
        low = lowStateFrom(*imu, *joints, feet.get());
      } catch (const std::invalid_argument& e) {
        NODELET_ERROR_THROTTLE(kBadMessageLogPeriod, "%s (message dropped)", e.what());
        return;
      }
      if (!started_) {
        stage_->reset(low);
        started_ = true;
      }
      const EstimationOutput& est = stage_->update(low, fromMsg(*gait));
      auto body = boost::make_shared<BodyEstimate>(toMsg(est, frames_));
      body->header.stamp = stamp;
      auto odom = boost::make_shared<nav_msgs::Odometry>(toOdometry(est.body, frames_));
      odom->header.stamp = stamp;
      body_ = body;
      odom_ = odom;
      joint_states_ = joints;
    }
    body_pub_.publish(body_);
    odom_pub_.publish(odom_);
    joints_pub_.publish(joint_states_);
    if (publish_tf_ && !repeat) {
      geometry_msgs::TransformStamped tf;
      tf.header = odom_->header;
      tf.child_frame_id = odom_->child_frame_id;
      tf.transform.translation.x = odom_->pose.pose.position.x;
      tf.transform.translation.y = odom_->pose.pose.position.y;
      tf.transform.translation.z = odom_->pose.pose.position.z;
      tf.transform.rotation = odom_->pose.pose.orientation;
      tf_.sendTransform(tf);
    }
  }

  ControllerConfig config_;
  Frames frames_;  // the robot's tf prefix applied (loadFrames)
  bool publish_tf_ = true;
  bool started_ = false;
  std::unique_ptr<EstimationStage> stage_;
  std::unique_ptr<NodeDiagnostics> diagnostics_;
  // Published as shared pointers: zero-copy between nodelets.
  BodyEstimateConstPtr body_;
  nav_msgs::OdometryConstPtr odom_;
  sensor_msgs::JointStateConstPtr joint_states_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Publisher body_pub_, odom_pub_, joints_pub_;
  ros::Subscriber imu_sub_, joint_sub_, feet_sub_, gait_sub_;
  TickSync<sensor_msgs::Imu, sensor_msgs::JointState, FootForces, GaitSchedule> sync_{
      [this](const sensor_msgs::ImuConstPtr& i, const sensor_msgs::JointStateConstPtr& j, const FootForcesConstPtr& f,
             const GaitScheduleConstPtr& g, bool r) { onTick(i, j, f, g, r); }};
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::StateEstimatorNodelet, nodelet::Nodelet)
