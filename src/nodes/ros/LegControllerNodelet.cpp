// leg_controller_node: joint state + estimate + gait schedule + desired state + ground reaction forces
// -> LegStage -> the low-level joint command (LowCmd) stamped t_k, every tick (1 ms of sim time).
#include <pluginlib/class_list_macros.hpp>

#include "adaptive_locomanip/control/LegStage.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/TickSync.h"

namespace adaptive_locomanip {
namespace ros_nodes {

class LegControllerNodelet : public GraphNodelet {
 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = loadGraphConfig(pnh);
    stage_ = std::make_unique<LegStage>(config_.params, config_.settings);
    cmd_pub_ = nh.advertise<LowCmdStamped>(topic(pnh, "low_cmd"), kQueueSize);
    joint_sub_ = subscribe<sensor_msgs::JointState>(
        nh, topic(pnh, "joint_state"), [this](const sensor_msgs::JointStateConstPtr& m) { sync_.add<0>(m); });
    body_sub_ = subscribe<BodyEstimate>(nh, topic(pnh, "body_estimate"),
                                        [this](const BodyEstimateConstPtr& m) { sync_.add<1>(m); });
    gait_sub_ = subscribe<GaitSchedule>(nh, topic(pnh, "gait_schedule"),
                                        [this](const GaitScheduleConstPtr& m) { sync_.add<2>(m); });
    desired_sub_ = subscribe<DesiredState>(nh, topic(pnh, "desired_state"),
                                           [this](const DesiredStateConstPtr& m) { sync_.add<3>(m); });
    forces_sub_ = subscribe<GroundReactionForces>(nh, topic(pnh, "ground_forces"),
                                                  [this](const GroundReactionForcesConstPtr& m) { sync_.add<4>(m); });
  }

  void onTick(const sensor_msgs::JointStateConstPtr& joints, const BodyEstimateConstPtr& body,
              const GaitScheduleConstPtr& gait, const DesiredStateConstPtr& desired,
              const GroundReactionForcesConstPtr& forces, bool repeat) {
    if (!repeat) {
      checkJointState(*joints);
      LowState low;
      for (int i = 0; i < kNumJoints; ++i) {
        low.q[i] = joints->position[i];
        low.dq[i] = joints->velocity[i];
      }
      const EstimationOutput est = fromMsg(*body);
      const TerrainEstimator terrain = terrainFromFootholds(config_.params.foot_radius, est.terrain_footholds);
      const LowCmd cmd =
          stage_->update(low, est, terrain, fromMsg(*gait), fromMsg(*desired), fromMsg(*forces).force_world);
      auto msg = boost::make_shared<LowCmdStamped>(toMsg(joints->header, cmd));
      msg->header.frame_id = "";
      cmd_ = msg;
    }
    cmd_pub_.publish(cmd_);
  }

  GraphConfig config_;
  std::unique_ptr<LegStage> stage_;
  LowCmdStampedConstPtr cmd_;  // shared: zero-copy between nodelets
  ros::Publisher cmd_pub_;
  ros::Subscriber joint_sub_, body_sub_, gait_sub_, desired_sub_, forces_sub_;
  TickSync<sensor_msgs::JointState, BodyEstimate, GaitSchedule, DesiredState, GroundReactionForces> sync_{
      [this](const sensor_msgs::JointStateConstPtr& j, const BodyEstimateConstPtr& b, const GaitScheduleConstPtr& g,
             const DesiredStateConstPtr& d, const GroundReactionForcesConstPtr& f, bool r) { onTick(j, b, g, d, f, r); }};
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::LegControllerNodelet, nodelet::Nodelet)
