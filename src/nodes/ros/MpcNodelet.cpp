// mpc_node: estimate + desired state + gait schedule + F_b -> the MPC.
// Lockstep (~realtime false): MpcStage inline, ground reaction forces every tick (fresh = true on the ticks
// it solved; the last solution is held in between), stamped with the tick.
// Real time (~realtime true): every tick's inputs go to an MpcThread as the newest observation and this
// callback returns at once; the MPC thread solves on the newest one when due and publishes the plan over
// its horizon (mpc_plan, stamped with the observation's time). leg_controller_node applies it.
// Live cost weights: dynamic_reconfigure (cfg/MpcWeights.cfg), applied before the next solve.
// Diagnostics: the input rate, solve time p50/p99 and failures.
#include <mutex>

#include <pluginlib/class_list_macros.hpp>

#include "adaptive_locomanip/MpcWeightsConfig.h"
#include "adaptive_locomanip/common/Mailbox.h"
#include "adaptive_locomanip/control/Health.h"
#include "adaptive_locomanip/control/MpcStage.h"
#include "adaptive_locomanip/control/MpcThread.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/NodeDiagnostics.h"
#include "adaptive_locomanip/ros/Reconfigure.h"
#include "adaptive_locomanip/ros/StampSeconds.h"
#include "adaptive_locomanip/ros/TickSync.h"

namespace adaptive_locomanip {
namespace ros_nodes {

namespace {

// The offered weights: Q of the 12 physical states (paper order), then R. Q's |g| entry is kept.
constexpr int kOfferedStates = 12;
double* offeredQ(MpcWeightsConfig& c, int i) {
  double* q[kOfferedStates] = {&c.Q_px, &c.Q_py, &c.Q_pz, &c.Q_roll, &c.Q_pitch, &c.Q_yaw,
                               &c.Q_vx, &c.Q_vy, &c.Q_vz, &c.Q_wx,   &c.Q_wy,    &c.Q_wz};
  return q[i];
}

MpcWeightsConfig toConfig(const MpcWeights& w) {
  MpcWeightsConfig c;
  for (int i = 0; i < kOfferedStates; ++i) *offeredQ(c, i) = w.Q[i];
  c.R = w.R;
  return c;
}

MpcWeights fromConfig(MpcWeightsConfig c, const MpcWeights& loaded) {
  MpcWeights w = loaded;
  for (int i = 0; i < kOfferedStates; ++i) w.Q[i] = *offeredQ(c, i);
  w.R = c.R;
  return w;
}

// What the diagnostics report of the MPC: the stage's statistics, or in real time the MPC thread's plans.
struct SolveWindow {
  long solves = 0, failures = 0;  // totals at the end of the last report
};

}  // namespace

class MpcNodelet : public GraphNodelet {
 public:
  ~MpcNodelet() override { thread_.reset(); }  // joins the MPC thread before the publisher goes

 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = loadControllerConfig(pnh);
    frames_ = loadFrames(pnh);
    realtime_ = requireBool(pnh, "realtime");
    if (realtime_) {
      // Latched: a subscriber that connects late still gets the newest plan. At start-up the robot side
      // re-sends its first state (the same stamp: every node re-publishes, this one does not solve again), so
      // the first plan is the only one until the first command; published before a leg controller in another
      // process had connected, it was lost and the graph never started ("no LowCmd for the first state",
      // /mpc/ground_forces never came: a1_faults, rarely; every time with that subscription made 2 s late).
      // The leg controller judges a latched plan's age as any other (stale: it stands).
      plan_pub_ = nh.advertise<MpcPlanStamped>(topic(pnh, "mpc_plan"), kQueueSize, true);
      MpcThread::Scheduling scheduling;
      scheduling.fifo_priority = requireInt(pnh, "mpc_thread_priority", 0, 99);
      scheduling.nice_increment = requireInt(pnh, "mpc_thread_nice", 0, 19);
      thread_ = std::make_unique<MpcThread>(config_.params, config_.settings,
                                            [this](const MpcPlan& plan) { publishPlan(plan); }, scheduling);
    } else {
      stage_ = std::make_unique<MpcStage>(config_.params, config_.settings);
      forces_pub_ = nh.advertise<GroundReactionForces>(topic(pnh, "ground_forces"), kQueueSize);
    }
    diagnostics_ = std::make_unique<NodeDiagnostics>(nh, pnh, getName(), topic(pnh, "body_estimate"),
                                                     1.0 / config_.settings.dt);
    diagnostics_->updater().add("MPC solve", this, &MpcNodelet::reportSolves);
    body_sub_ = subscribe<BodyEstimate>(nh, topic(pnh, "body_estimate"),
                                        [this](const BodyEstimateConstPtr& m) { sync_.add<0>(m); });
    desired_sub_ = subscribe<DesiredState>(nh, topic(pnh, "desired_state"),
                                           [this](const DesiredStateConstPtr& m) { sync_.add<1>(m); });
    gait_sub_ = subscribe<GaitSchedule>(nh, topic(pnh, "gait_schedule"),
                                        [this](const GaitScheduleConstPtr& m) { sync_.add<2>(m); });
    force_sub_ = subscribe<geometry_msgs::WrenchStamped>(
        nh, topic(pnh, "manipulation_force"), [this](const geometry_msgs::WrenchStampedConstPtr& m) { sync_.add<3>(m); });
    const MpcWeights loaded = config_.settings.mpc.weights();
    reconfigure_ = std::make_unique<ReconfigureServer<MpcWeightsConfig>>(
        pnh, toConfig(loaded), [this, loaded](const MpcWeightsConfig& c) {
          const MpcWeights w = fromConfig(c, loaded);
          w.validate("mpc");
          if (realtime_) {
            thread_->setWeights(w);
          } else {
            weights_.post(w);
          }
        });
  }

  // Solve times over the whole run (fixed-memory histogram), failures over the last reporting window.
  void reportSolves(diagnostic_updater::DiagnosticStatusWrapper& status) {
    long solves = 0, failures = 0;
    double p50 = 0.0, p99 = 0.0, max = 0.0;
    {
      std::lock_guard<std::mutex> lock(stats_mutex_);  // real time: the MPC thread's plans fill it
      const MpcStats& st = realtime_ ? rt_stats_ : stage_->stats();
      solves = st.solves;
      failures = st.failures;
      p50 = st.solve_ms.percentile(0.5);
      p99 = st.solve_ms.percentile(0.99);
      max = st.solve_ms.max();
    }
    summarize(status, mpcHealth(solves - window_.solves, failures - window_.failures));
    status.add("solves", solves);
    status.add("failures", failures);
    status.add("solves in window", solves - window_.solves);
    status.add("failures in window", failures - window_.failures);
    status.add("solve ms p50", p50);
    status.add("solve ms p99", p99);
    status.add("solve ms max", max);
    window_ = {solves, failures};
  }

  void onTick(const BodyEstimateConstPtr& body, const DesiredStateConstPtr& desired, const GaitScheduleConstPtr& gait,
              const geometry_msgs::WrenchStampedConstPtr& force, bool repeat) {
    if (realtime_) {
      if (repeat) return;
      diagnostics_->tickInput();
      obs_.t = stamp_seconds_.seconds(body->header.stamp);  // exact differences at wall-clock stamps too
      obs_.estimation = fromMsg(*body);
      obs_.desired = fromMsg(*desired);
      obs_.gait = fromMsg(*gait);
      obs_.F_b_world = toEigen(force->wrench.force);
      obs_.traction_enabled = body->traction_enabled;
      obs_.traction = tractionFrom(*body);
      thread_->setObservation(obs_);
      if (!scheduling_reported_) {
        const std::string applied = thread_->schedulingApplied();
        if (!applied.empty()) {
          NODELET_INFO("MPC thread scheduling: %s", applied.c_str());
          scheduling_reported_ = true;
        }
      }
      return;
    }
    if (!repeat) {
      diagnostics_->tickInput();
      if (weights_.take(&new_weights_)) stage_->setWeights(new_weights_);  // validated when posted
      const EstimationOutput est = fromMsg(*body);
      const TerrainEstimator terrain = terrainFromFootholds(config_.params.foot_radius, est.terrain_footholds);
      const TractionEstimate traction = tractionFrom(*body);
      const MpcStageOutput& out = stage_->update(est, terrain, fromMsg(*desired), fromMsg(*gait),
                                                 toEigen(force->wrench.force),
                                                 body->traction_enabled ? &traction : nullptr);
      if (out.fresh && out.status != QpStatus::Success) {
        NODELET_WARN_THROTTLE(1.0, "MPC solve failed at t=%.3f (%s): holding / standing forces",
                              body->header.stamp.toSec(), qpStatusName(out.status));
      }
      auto forces = boost::make_shared<GroundReactionForces>(toMsg(out, frames_));
      forces->header.stamp = body->header.stamp;
      forces_ = forces;
    }
    forces_pub_.publish(forces_);
  }

  // On the MPC thread.
  void publishPlan(const MpcPlan& plan) {
    {
      std::lock_guard<std::mutex> lock(stats_mutex_);
      rt_stats_.solves = plan.solves;
      rt_stats_.failures = plan.failures;
      rt_stats_.solve_ms.add(plan.solve_ms);
    }
    auto msg = boost::make_shared<MpcPlanStamped>(toMsg(plan, frames_));
    msg->header.stamp = stamp_seconds_.stamp(plan.t0);  // the observation's own stamp, to the ns
    if (plan.status != QpStatus::Success) {
      NODELET_WARN_THROTTLE(1.0, "MPC solve failed at t=%.3f (%s): the leg controller keeps the previous plan",
                            msg->header.stamp.toSec(), qpStatusName(plan.status));
    }
    plan_pub_.publish(msg);
  }

  ControllerConfig config_;
  Frames frames_;  // the robot's tf prefix applied (loadFrames)
  Mailbox<MpcWeights> weights_;  // lockstep: from the reconfigure callback to the tick
  MpcWeights new_weights_;
  std::unique_ptr<ReconfigureServer<MpcWeightsConfig>> reconfigure_;
  std::unique_ptr<NodeDiagnostics> diagnostics_;
  std::mutex stats_mutex_;
  MpcStats rt_stats_;  // real time, guarded by stats_mutex_
  SolveWindow window_;
  bool realtime_ = false;
  StampSeconds stamp_seconds_;  // real time: observation stamps -> obs.t -> the plan's stamp (the MPC thread's too)
  bool scheduling_reported_ = false;
  std::unique_ptr<MpcStage> stage_;      // lockstep
  std::unique_ptr<MpcThread> thread_;    // real time
  MpcObservation obs_;
  GroundReactionForcesConstPtr forces_;  // shared: zero-copy between nodelets
  ros::Publisher forces_pub_, plan_pub_;
  ros::Subscriber body_sub_, desired_sub_, gait_sub_, force_sub_;
  TickSync<BodyEstimate, DesiredState, GaitSchedule, geometry_msgs::WrenchStamped> sync_{
      [this](const BodyEstimateConstPtr& b, const DesiredStateConstPtr& d, const GaitScheduleConstPtr& g,
             const geometry_msgs::WrenchStampedConstPtr& f, bool r) { onTick(b, d, g, f, r); }};
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::MpcNodelet, nodelet::Nodelet)
