// state_estimator_node: imu + joint_state + foot_forces + gait schedule -> EstimationStage -> the full
// estimate (BodyEstimate), REP-105 odometry and tf odom -> trunk, joint_states for robot_state_publisher.
// The weight estimate (EstimationStage) and the traction estimate (TractionStage) run here on the forces the
// legs applied at the previous tick (ground_forces) and go out in BodyEstimate (the MPC's gravity comes from
// its weight). ~wait_for_forces true (lockstep): tick k+1 waits for tick
// k's ground_forces, so it uses exactly the forces the in-process runner does; false (real time, replay):
// the newest ones received before it.
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>

#include <geometry_msgs/TransformStamped.h>
#include <pluginlib/class_list_macros.hpp>
#include <tf2_ros/transform_broadcaster.h>

#include "adaptive_locomanip/control/EstimationStage.h"
#include "adaptive_locomanip/control/TractionStage.h"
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
    wait_for_forces_ = requireBool(pnh, "wait_for_forces");
    stage_ = std::make_unique<EstimationStage>(config_.params, config_.settings);
    traction_ = std::make_unique<TractionStage>(config_.params, config_.settings);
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
    forces_sub_ = subscribe<GroundReactionForces>(nh, topic(pnh, "ground_forces"),
                                                  [this](const GroundReactionForcesConstPtr& m) { onForces(m); });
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

  static std::int64_t nsec(const ros::Time& t) { return static_cast<std::int64_t>(t.toNSec()); }

  void onForces(const GroundReactionForcesConstPtr& m) {
    const std::int64_t stamp = nsec(m->header.stamp);
    if (stamp < last_stamp_) return;
    forces_[stamp] = m;
    estimatePending();
  }

  // The ticks waiting for their previous tick's forces, in order, as far as the forces are in. In the
  // lockstep graph at most one waits (the sim steps after the tick's command); a bag replayed over TCP can
  // deliver the next tick's state before the forces, so several may.
  void estimatePending() {
    while (!pending_.empty()) {
      MpcStageOutput applied;
      bool known = false;
      if (!appliedForces(&applied, &known)) return;
      const TickInputs in = pending_.front();
      pending_.pop_front();
      estimate(in, applied, known);
    }
  }

  // *applied: the forces applied at the tick before the one to estimate (*known false: none received yet, then
  // *applied is left as it was); false while they are still to come (lockstep).
  // The first tick has none: the runner's MPC then holds its standing forces (vertical, commanded ratio 0),
  // which give the same traction estimate as no forces; the weight estimate skips that tick in both.
  bool appliedForces(MpcStageOutput* applied, bool* known) {
    *known = false;
    if (last_stamp_ < 0) return true;
    auto it = forces_.upper_bound(last_stamp_);
    if (wait_for_forces_) {
      it = forces_.find(last_stamp_);
      if (it == forces_.end()) return false;
    } else if (it == forces_.begin()) {
      return true;
    } else {
      --it;
    }
    *applied = fromMsg(*it->second);
    *known = true;
    forces_.erase(forces_.begin(), it);
    return true;
  }

  struct TickInputs {
    sensor_msgs::ImuConstPtr imu;
    sensor_msgs::JointStateConstPtr joints;
    FootForcesConstPtr feet;
    GaitScheduleConstPtr gait;
  };

  void onTick(const sensor_msgs::ImuConstPtr& imu, const sensor_msgs::JointStateConstPtr& joints,
              const FootForcesConstPtr& feet, const GaitScheduleConstPtr& gait, bool repeat) {
    if (repeat) {
      if (pending_.empty() && body_) publish(false);  // else the pending tick publishes once its forces are in
      return;
    }
    diagnostics_->tickInput();
    const TickInputs in{imu, joints, feet, gait};
    MpcStageOutput applied;
    bool known = false;
    if (!pending_.empty() || !appliedForces(&applied, &known)) {
      if (pending_.size() >= kMaxPendingTicks) {
        ROS_WARN_THROTTLE(1.0, "state_estimator_node: %zu ticks waiting for ground_forces; dropping the oldest (t=%.3f)",
                          pending_.size(), pending_.front().imu->header.stamp.toSec());
        pending_.pop_front();
      }
      pending_.push_back(in);
      return;
    }
    estimate(in, applied, known);
  }

  // known: `applied` are forces received (not the default of a tick without any).
  void estimate(const TickInputs& in, const MpcStageOutput& applied, bool known) {
    const ros::Time stamp = in.imu->header.stamp;
    LowState low;
    try {
      low = lowStateFrom(*in.imu, *in.joints, in.feet.get());
    } catch (const std::invalid_argument& e) {
      NODELET_ERROR_THROTTLE(kBadMessageLogPeriod, "%s (message dropped)", e.what());
      return;
    }
    if (!started_) {
      stage_->reset(low);
      traction_->reset();
      started_ = true;
    }
    // The previous tick's traction estimate says which stance feet slide, as in LocomotionController.
    const EstimationOutput& est = stage_->update(low, fromMsg(*in.gait), nullptr,
                                                 traction_->enabled() ? &traction_->footTrust() : nullptr,
                                                 known ? &applied : nullptr);
    const TractionEstimate& traction =
        traction_->enabled() ? traction_->update(*stage_, applied) : traction_->output();
    auto body = boost::make_shared<BodyEstimate>(toMsg(est, frames_));
    setTraction(traction, traction_->enabled(), body.get());
    body->legs_stood = applied.safe_stand;  // for the adaptive node, as the runner's stages see it
    body->header.stamp = stamp;
    auto odom = boost::make_shared<nav_msgs::Odometry>(toOdometry(est.body, frames_));
    odom->header.stamp = stamp;
    body_ = body;
    odom_ = odom;
    joint_states_ = in.joints;
    last_stamp_ = nsec(stamp);
    publish(true);
  }

  void publish(bool fresh) {
    body_pub_.publish(body_);
    odom_pub_.publish(odom_);
    joints_pub_.publish(joint_states_);
    if (publish_tf_ && fresh) {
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
  bool wait_for_forces_ = true;
  std::unique_ptr<EstimationStage> stage_;
  std::unique_ptr<NodeDiagnostics> diagnostics_;
  std::unique_ptr<TractionStage> traction_;
  std::map<std::int64_t, GroundReactionForcesConstPtr> forces_;  // ground_forces by stamp (ns), not yet used
  std::int64_t last_stamp_ = -1;  // ns, the last tick estimated
  static constexpr std::size_t kMaxPendingTicks = 1000;  // 1 s of ticks: forces that never come are a fault
  std::deque<TickInputs> pending_;  // ~wait_for_forces: ticks waiting for the previous tick's forces, in order
  // Published as shared pointers: zero-copy between nodelets.
  BodyEstimateConstPtr body_;
  nav_msgs::OdometryConstPtr odom_;
  sensor_msgs::JointStateConstPtr joint_states_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Publisher body_pub_, odom_pub_, joints_pub_;
  ros::Subscriber imu_sub_, joint_sub_, feet_sub_, gait_sub_, forces_sub_;
  TickSync<sensor_msgs::Imu, sensor_msgs::JointState, FootForces, GaitSchedule> sync_{
      [this](const sensor_msgs::ImuConstPtr& i, const sensor_msgs::JointStateConstPtr& j, const FootForcesConstPtr& f,
             const GaitScheduleConstPtr& g, bool r) { onTick(i, j, f, g, r); }};
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::StateEstimatorNodelet, nodelet::Nodelet)
