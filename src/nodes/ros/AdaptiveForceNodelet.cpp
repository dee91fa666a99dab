// adaptive_force_node: estimate + desired state -> AdaptiveStage -> F_b (WrenchStamped, odom frame) and
// the adaptive law's state (m_hat, theta_hat, s). F_b's bound from traction comes in BodyEstimate.
#include <pluginlib/class_list_macros.hpp>

#include "adaptive_locomanip/control/AdaptiveStage.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/TickSync.h"

namespace adaptive_locomanip {
namespace ros_nodes {

class AdaptiveForceNodelet : public GraphNodelet {
 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = loadControllerConfig(pnh);
    frames_ = loadFrames(pnh);
    stage_ = std::make_unique<AdaptiveStage>(config_.settings);
    stage_->reset();
    force_pub_ = nh.advertise<geometry_msgs::WrenchStamped>(topic(pnh, "manipulation_force"), kQueueSize);
    state_pub_ = nh.advertise<AdaptiveStateStamped>(topic(pnh, "adaptive_state"), kQueueSize);
    body_sub_ = subscribe<BodyEstimate>(nh, topic(pnh, "body_estimate"),
                                        [this](const BodyEstimateConstPtr& m) { sync_.add<0>(m); });
    desired_sub_ = subscribe<DesiredState>(nh, topic(pnh, "desired_state"),
                                           [this](const DesiredStateConstPtr& m) { sync_.add<1>(m); });
  }

  void onTick(const BodyEstimateConstPtr& body, const DesiredStateConstPtr& desired, bool repeat) {
    if (!repeat) {
      const EstimationOutput est = fromMsg(*body);
      const TractionEstimate traction = tractionFrom(*body);
      const AdaptiveOutput& out =
          stage_->update(est.body, fromMsg(*desired), est.fallen, body->traction_enabled ? &traction : nullptr);
      auto force = boost::make_shared<geometry_msgs::WrenchStamped>(toWrench(out, frames_));
      auto state = boost::make_shared<AdaptiveStateStamped>(toMsg(out, stage_->enabled()));
      force->header.stamp = state->header.stamp = body->header.stamp;
      force_ = force;
      state_ = state;
    }
    force_pub_.publish(force_);
    state_pub_.publish(state_);
  }

  ControllerConfig config_;
  Frames frames_;  // the robot's tf prefix applied (loadFrames)
  std::unique_ptr<AdaptiveStage> stage_;
  // Published as shared pointers: zero-copy between nodelets.
  geometry_msgs::WrenchStampedConstPtr force_;
  AdaptiveStateStampedConstPtr state_;
  ros::Publisher force_pub_, state_pub_;
  ros::Subscriber body_sub_, desired_sub_;
  TickSync<BodyEstimate, DesiredState> sync_{
      [this](const BodyEstimateConstPtr& b, const DesiredStateConstPtr& d, bool r) { onTick(b, d, r); }};
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::AdaptiveForceNodelet, nodelet::Nodelet)
