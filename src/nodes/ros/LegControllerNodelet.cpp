// leg_controller_node: joint state + estimate + gait schedule + desired state + ground reaction forces
// -> LegStage -> the low-level joint command (LowCmd) stamped t_k, every tick.
// Lockstep (~realtime false): waits for the MPC's forces stamped with the same tick.
// Real time (~realtime true): never waits for the MPC. Plans (mpc_plan) go into a PlanBuffer; each tick
// takes the newest and evaluates it at the tick's own time. From the tick at which the newest plan's
// observation is control.max_plan_age (20 ms) old, robot time (the MPC, or an input it waits for, stopped,
// killed or stalled; without its balance feedback no force is safe to hold) every joint is held by PD at the
// stand pose (LegController::stand), or damped once fallen. A killed MPC process is not told apart from a
// stopped one here: roscpp keeps a dropped publisher's link (retrying) until the master drops it, so the
// subscription's publisher count does not fall at once; the plan's own stamp is the watchdog for both. No command is published
// before the first plan: the robot side keeps its own safe command until the controller is ready. Publishes
// the forces it applied (ground_forces) and its own loop statistics (control_stats).
#include <chrono>

#include <pluginlib/class_list_macros.hpp>

#include "adaptive_locomanip/ControlLoopStats.h"
#include "adaptive_locomanip/common/LogHistogram.h"
#include "adaptive_locomanip/control/LegStage.h"
#include "adaptive_locomanip/control/PlanBuffer.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/NodeDiagnostics.h"
#include "adaptive_locomanip/ros/StampSeconds.h"
#include "adaptive_locomanip/ros/TickSync.h"

namespace adaptive_locomanip {
namespace ros_nodes {

namespace {
constexpr double kHistogramMinMs = 1e-3;
constexpr double kHistogramResolution = 0.01;  // 1 %: 0.01 ms at the 1 ms period
constexpr double kHistogramMaxMs = 1e4;  // the exact maximum is kept beyond it
constexpr long kStatsEvery = 100;         // ticks between control_stats messages
}  // namespace

class LegControllerNodelet : public GraphNodelet {
 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = loadControllerConfig(pnh);
    frames_ = loadFrames(pnh);
    realtime_ = requireBool(pnh, "realtime");
    stage_ = std::make_unique<LegStage>(config_.params, config_.settings);
    safe_ = std::make_unique<LegController>(config_.params, config_.settings);
    cmd_pub_ = nh.advertise<LowCmdStamped>(topic(pnh, "low_cmd"), kQueueSize);
    diagnostics_ = std::make_unique<NodeDiagnostics>(nh, pnh, getName(), topic(pnh, "joint_state"),
                                                     1.0 / config_.settings.dt);
    diagnostics_->updater().add("control loop", this, &LegControllerNodelet::reportLoop);
    joint_sub_ = subscribe<sensor_msgs::JointState>(nh, topic(pnh, "joint_state"),
                                                    [this](const sensor_msgs::JointStateConstPtr& m) {
                                                      if (realtime_) rt_sync_.add<0>(m); else sync_.add<0>(m);
                                                    });
    body_sub_ = subscribe<BodyEstimate>(nh, topic(pnh, "body_estimate"), [this](const BodyEstimateConstPtr& m) {
      if (realtime_) rt_sync_.add<1>(m); else sync_.add<1>(m);
    });
    gait_sub_ = subscribe<GaitSchedule>(nh, topic(pnh, "gait_schedule"), [this](const GaitScheduleConstPtr& m) {
      if (realtime_) rt_sync_.add<2>(m); else sync_.add<2>(m);
    });
    desired_sub_ = subscribe<DesiredState>(nh, topic(pnh, "desired_state"), [this](const DesiredStateConstPtr& m) {
      if (realtime_) rt_sync_.add<3>(m); else sync_.add<3>(m);
    });
    if (realtime_) {
      plans_ = std::make_unique<PlanBuffer>(config_.settings.mpc.horizon);
      incoming_.resize(config_.settings.mpc.horizon);
      forces_pub_ = nh.advertise<GroundReactionForces>(topic(pnh, "ground_forces"), kQueueSize);
      stats_pub_ = nh.advertise<ControlLoopStats>(topic(pnh, "control_stats"), 1, true);
      plan_sub_ = subscribe<MpcPlanStamped>(nh, topic(pnh, "mpc_plan"), [this](const MpcPlanStampedConstPtr& m) {
        onPlan(*m);
      });
    } else {
      forces_sub_ = subscribe<GroundReactionForces>(nh, topic(pnh, "ground_forces"),
                                                    [this](const GroundReactionForcesConstPtr& m) { sync_.add<4>(m); });
    }
  }

  // Real time: the loop's period and the plans' age; a tick without a fresh plan (joint-PD stand) warns.
  void reportLoop(diagnostic_updater::DiagnosticStatusWrapper& status) {
    if (!realtime_) {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "lockstep: one command per state");
      return;
    }
    const long stale = stale_ticks_ - stale_reported_;
    stale_reported_ = stale_ticks_;
    if (stale > 0) {
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                     std::to_string(stale) + " ticks without a fresh MPC plan (stand) in this window");
    } else {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, ticks_ > 0 ? "applying MPC plans" : "waiting for the first plan");
    }
    status.add("ticks", ticks_);
    status.add("stale plan ticks", stale_ticks_);
    status.add("late ticks", late_ticks_);
    status.add("period ms p99", period_.percentile(0.99));
    status.add("period ms max", period_.max());
    status.add("plan age ms p99", plan_age_.percentile(0.99));
  }

  // False (and a throttled one-line error) when the message lacks a joint: the tick is dropped.
  bool jointsOf(const sensor_msgs::JointState& joints, LowState* low) {
    try {
      jointsFrom(joints, low);
      return true;
    } catch (const std::invalid_argument& e) {
      NODELET_ERROR_THROTTLE(kBadMessageLogPeriod, "%s (message dropped)", e.what());
      return false;
    }
  }

  void onTick(const sensor_msgs::JointStateConstPtr& joints, const BodyEstimateConstPtr& body,
              const GaitScheduleConstPtr& gait, const DesiredStateConstPtr& desired,
              const GroundReactionForcesConstPtr& forces, bool repeat) {
    if (!repeat) {
      diagnostics_->tickInput();
      LowState low;
      if (!jointsOf(*joints, &low)) return;
      const EstimationOutput est = fromMsg(*body);
      const TerrainEstimator terrain = terrainFromFootholds(config_.params.foot_radius, est.terrain_footholds);
      const MpcStageOutput mpc = fromMsg(*forces);
      const LowCmd cmd = mpc.safe_stand ? stage_->safeStand(est)
                                        : stage_->update(low, est, terrain, fromMsg(*gait), fromMsg(*desired), mpc.force_world);
      publishCommand(joints->header, cmd);
    }
    cmd_pub_.publish(cmd_);
  }

  void publishCommand(const std_msgs::Header& header, const LowCmd& cmd) {
    auto msg = boost::make_shared<LowCmdStamped>(toMsg(header, cmd));
    msg->header.frame_id = "";
    cmd_ = msg;
  }

  // Any thread: a failed solve is counted by its sender and never applied (the last good plan goes on).
  void onPlan(const MpcPlanStamped& msg) {
    if (static_cast<QpStatus>(msg.status) != QpStatus::Success) return;
    fromMsg(msg, &incoming_);
    incoming_.t0 = stamp_seconds_.seconds(msg.header.stamp);  // on the ticks' epoch: ages exact at any stamp
    plans_->push(incoming_);
  }

  void onRealtimeTick(const sensor_msgs::JointStateConstPtr& joints, const BodyEstimateConstPtr& body,
                      const GaitScheduleConstPtr& gait, const DesiredStateConstPtr& desired, bool repeat) {
    // A repeated stamp (the robot side re-sends its first state until it gets a command) is computed
    // again only while no command exists yet: the first plan may have come in since.
    if (repeat && cmd_) {
      cmd_pub_.publish(cmd_);
      return;
    }
    // The period counts from the tick that sent the first command on (before it, the robot side waits).
    const auto now = std::chrono::steady_clock::now();
    if (!repeat) diagnostics_->tickInput();
    if (!repeat && cmd_) {
      const double period_ms = std::chrono::duration<double, std::milli>(now - last_tick_).count();
      period_.add(period_ms);
      if (period_ms > kLatePeriodFactor * config_.settings.dt * 1e3) ++late_ticks_;
    }
    last_tick_ = now;
    const bool new_plan = plans_->update();
    const double t = stamp_seconds_.seconds(joints->header.stamp);
    const PlanSample plan = plans_->evaluate(t, config_.settings.max_plan_age);
    if (plan.status == PlanStatus::None) return;  // not ready: nothing sent yet

    LowState low;
    if (!jointsOf(*joints, &low)) return;
    const EstimationOutput est = fromMsg(*body);
    LowCmd cmd;
    if (plan.status == PlanStatus::Fresh) {
      plan_age_.add(plan.age * 1e3);
      const TerrainEstimator terrain = terrainFromFootholds(config_.params.foot_radius, est.terrain_footholds);
      cmd = stage_->update(low, est, terrain, fromMsg(*gait), fromMsg(*desired), plan.force_world);
    } else {
      if (!standing_) ++stale_episodes_;
      ++stale_ticks_;
      NODELET_WARN_THROTTLE(1.0, "no MPC plan younger than max_plan_age %.3f s at t=%.3f (newest %.3f s old): %s",
                            config_.settings.max_plan_age, joints->header.stamp.toSec(), plan.age, est.fallen ? "damping" : "joint-PD stand");
      if (est.fallen) {
        safe_->damping(&cmd);
      } else {
        safe_->stand(&cmd);
      }
    }
    standing_ = plan.status != PlanStatus::Fresh;
    publishCommand(joints->header, cmd);
    cmd_pub_.publish(cmd_);

    auto forces = boost::make_shared<GroundReactionForces>();
    forces->header.stamp = joints->header.stamp;
    forces->header.frame_id = frames_.odom;
    const MpcPlan& active = plans_->active();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      forces->force[leg] = toVector3(plan.force_world[leg]);
      forces->contact[leg] = plan.contact[leg];
    }
    forces->status = static_cast<std::uint8_t>(active.status);
    forces->fresh = new_plan;
    forces->safe_stand = plan.status != PlanStatus::Fresh;  // the joint-PD stand: no force applied
    forces->solve_ms = active.solve_ms;
    forces->iterations = active.iterations;
    forces_pub_.publish(forces);

    if (++ticks_ % kStatsEvery == 0) publishStats(joints->header.stamp);
  }

  void publishStats(const ros::Time& stamp) {
    auto s = boost::make_shared<ControlLoopStats>();
    s->header.stamp = stamp;
    s->ticks = ticks_;
    s->period_p99_ms = period_.percentile(0.99);
    s->period_max_ms = period_.max();
    s->plan_age_p99_ms = plan_age_.percentile(0.99);
    s->plan_age_max_ms = plan_age_.max();
    s->stale_plan_ticks = stale_ticks_;
    s->stale_plan_episodes = stale_episodes_;
    s->late_ticks = late_ticks_;
    stats_pub_.publish(s);
  }

  ControllerConfig config_;
  Frames frames_;  // the robot's tf prefix applied (loadFrames)
  bool realtime_ = false;
  std::unique_ptr<LegStage> stage_;
  std::unique_ptr<LegController> safe_;  // the stand and damping of a stale plan
  LowCmdStampedConstPtr cmd_;  // shared: zero-copy between nodelets
  ros::Publisher cmd_pub_, forces_pub_, stats_pub_;
  ros::Subscriber joint_sub_, body_sub_, gait_sub_, desired_sub_, forces_sub_, plan_sub_;
  TickSync<sensor_msgs::JointState, BodyEstimate, GaitSchedule, DesiredState, GroundReactionForces> sync_{
      [this](const sensor_msgs::JointStateConstPtr& j, const BodyEstimateConstPtr& b, const GaitScheduleConstPtr& g,
             const DesiredStateConstPtr& d, const GroundReactionForcesConstPtr& f, bool r) { onTick(j, b, g, d, f, r); }};
  // Real time.
  std::unique_ptr<PlanBuffer> plans_;
  MpcPlan incoming_;  // the plan subscriber's conversion buffer
  StampSeconds stamp_seconds_;  // plan and tick stamps -> seconds on one epoch (plan subscriber and tick threads)
  TickSync<sensor_msgs::JointState, BodyEstimate, GaitSchedule, DesiredState> rt_sync_{
      [this](const sensor_msgs::JointStateConstPtr& j, const BodyEstimateConstPtr& b, const GaitScheduleConstPtr& g,
             const DesiredStateConstPtr& d, bool r) { onRealtimeTick(j, b, g, d, r); }};
  LogHistogram period_{kHistogramMinMs, kHistogramMaxMs, kHistogramResolution};
  LogHistogram plan_age_{kHistogramMinMs, kHistogramMaxMs, kHistogramResolution};
  std::chrono::steady_clock::time_point last_tick_;
  long ticks_ = 0, stale_ticks_ = 0, stale_episodes_ = 0, late_ticks_ = 0;
  bool standing_ = false;  // the last tick stood on a stale plan
  long stale_reported_ = 0;
  std::unique_ptr<NodeDiagnostics> diagnostics_;
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::LegControllerNodelet, nodelet::Nodelet)
