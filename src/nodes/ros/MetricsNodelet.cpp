// metrics_node: records ground truth (t_{k+1}, after the step) against the estimate, desired state and
// command of tick k with the runner's MetricsRecorder; at the scenario's duration writes
// <out_dir>/metrics.json (the runner's keys) and log.csv, and shuts the graph down.
// Real time (~realtime true): counts the MPC's solves from its plans (mpc_plan), adds the leg loop's own
// figures (control_stats: control_period_p99_ms ...) and the bridge loop's (bridge_stats), and a tick whose controller outputs never came (the
// loop did not answer that state) is recorded with the previous tick's outputs and counted
// (metrics_ticks_without_controller_output).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>

#include <geometry_msgs/PoseStamped.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/callback_queue.h>
#include <ros/spinner.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include "adaptive_locomanip/ControlLoopStats.h"
#include "adaptive_locomanip/control/MpcStage.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/TickSync.h"
#include "adaptive_locomanip/scenario/MetricsRecorder.h"
#include "adaptive_locomanip/scenario/RunLog.h"

namespace adaptive_locomanip {
namespace ros_nodes {

namespace fs = std::filesystem;

class MetricsNodelet : public GraphNodelet {
 public:
  // Shut down before the end (roslaunch tore the graph down, a signal): the record is still written,
  // completed false, with where the inputs stopped.
  ~MetricsNodelet() override {
    if (spinner_) spinner_->stop();
    if (recorder_ && !done_) {
      char head[120];
      std::snprintf(head, sizeof(head), "shut down at t=%.3f before the scenario's end (%.3f s); ",
                    next_ * config_.settings.dt, config_.scenario.duration);
      finish(false, head + diagnoseInputs());
    }
  }

 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = loadGraphConfig(pnh);
    out_dir_ = requireString(pnh, "out_dir");
    log_every_ = requireInt(pnh, "log_every", 1, 1000000);
    realtime_ = requireBool(pnh, "realtime");
    const Scenario& sc = config_.scenario;
    recorder_ = std::make_unique<MetricsRecorder>(sc.terrain, sc.window_start, sc.window_end, config_.settings.dt,
                                                  sc.object);
    ticks_ = std::lround(sc.duration / config_.settings.dt);
    fs::create_directories(out_dir_);
    log_.open(fs::path(out_dir_) / "log.csv");
    if (!log_) throw ParamError("param " + pnh.resolveName("out_dir") + ": cannot write " + out_dir_ + "/log.csv");
    log_ << std::setprecision(6);
    writeRunLogHeader(log_);

    // Real time: this node's callbacks run on a thread of their own at normal scheduling, off the
    // controller chain's (real-time) callback thread; nothing is dropped (unbounded queues).
    sub_nh_ = nh;
    if (realtime_) sub_nh_.setCallbackQueue(&queue_);
    subs_.push_back(subscribe<BodyEstimate>(sub_nh_, topic(pnh, "body_estimate"),
                                            [this](const BodyEstimateConstPtr& m) { tick_sync_.add<0>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<DesiredState>(sub_nh_, topic(pnh, "desired_state"),
                                            [this](const DesiredStateConstPtr& m) { tick_sync_.add<1>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<GaitSchedule>(sub_nh_, topic(pnh, "gait_schedule"),
                                            [this](const GaitScheduleConstPtr& m) { tick_sync_.add<2>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<AdaptiveStateStamped>(sub_nh_, topic(pnh, "adaptive_state"),
        [this](const AdaptiveStateStampedConstPtr& m) { tick_sync_.add<3>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<geometry_msgs::WrenchStamped>(sub_nh_, topic(pnh, "manipulation_force"),
        [this](const geometry_msgs::WrenchStampedConstPtr& m) { tick_sync_.add<4>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<GroundReactionForces>(
        sub_nh_, topic(pnh, "ground_forces"), [this](const GroundReactionForcesConstPtr& m) { tick_sync_.add<5>(m); },
        kUnboundedQueue));
    subs_.push_back(subscribe<FootForces>(sub_nh_, topic(pnh, "foot_forces"),
                                          [this](const FootForcesConstPtr& m) { tick_sync_.add<6>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<nav_msgs::Odometry>(sub_nh_, topic(pnh, "ground_truth"),
                                                  [this](const nav_msgs::OdometryConstPtr& m) { truth_sync_.add<0>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<geometry_msgs::PoseStamped>(
        sub_nh_, topic(pnh, "object_pose"),
        [this](const geometry_msgs::PoseStampedConstPtr& m) { truth_sync_.add<1>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<ObjectContact>(
        sub_nh_, topic(pnh, "object_contact"), [this](const ObjectContactConstPtr& m) { truth_sync_.add<2>(m); },
        kUnboundedQueue));
    // The leg controller's command only tells where a stopped graph broke (InputWatch).
    low_cmd_sub_ = subscribe<LowCmdStamped>(sub_nh_, topic(pnh, "low_cmd"), [](const LowCmdStampedConstPtr&) {},
                                            kUnboundedQueue);
    subs_.push_back(subscribe<std_msgs::String>(sub_nh_, topic(pnh, "sim_status"), [this](const std_msgs::StringConstPtr& m) {
      if (m->data.rfind("error", 0) == 0) finish(false, m->data + "; cause: " + diagnoseInputs());
    }, kUnboundedQueue));
    if (realtime_) {
      subs_.push_back(subscribe<MpcPlanStamped>(sub_nh_, topic(pnh, "mpc_plan"), [this](const MpcPlanStampedConstPtr& m) {
        // The MPC thread's own counts; solve time and iterations per plan.
        mpc_stats_.solves = static_cast<long>(m->solves);
        mpc_stats_.failures = static_cast<long>(m->failures);
        mpc_stats_.solve_ms.add(m->solve_ms);
        ++plans_received_;
        plan_iterations_ += m->iterations;
      }, kUnboundedQueue));
      subs_.push_back(subscribe<ControlLoopStats>(sub_nh_, topic(pnh, "control_stats"),
                                                  [this](const ControlLoopStatsConstPtr& m) { loop_stats_ = m; },
                                                  kUnboundedQueue));
      subs_.push_back(subscribe<ControlLoopStats>(sub_nh_, topic(pnh, "bridge_stats"),
                                                  [this](const ControlLoopStatsConstPtr& m) { bridge_stats_ = m; },
                                                  kUnboundedQueue));
    }
    ready_pub_ = nh.advertise<std_msgs::Empty>(topic(pnh, "metrics_ready"), 1, true);
    ready_timer_ = sub_nh_.createWallTimer(ros::WallDuration(kReadyPoll), [this](const ros::WallTimerEvent&) {
      announceWhenConnected();
    });
    if (realtime_) {
      spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
      spinner_->start();
    }
  }

  // No input has advanced for ~input_timeout: the sim (or robot side) stalled, or everything did.
  void onInputsStalled(const std::string& diagnosis) override {
    NODELET_ERROR("%s", diagnosis.c_str());
    finish(false, "stalled: " + diagnosis);
  }
  ros::NodeHandle& watchHandle() override { return sub_nh_; }

  // The sim does not wait for this node tick by tick, so it waits for this before its first tick.
  void announceWhenConnected() {
    for (const ros::Subscriber& s : subs_) {
      if (s.getNumPublishers() == 0) return;
    }
    ready_pub_.publish(std_msgs::Empty());
    ready_timer_.stop();
  }

  long tickOf(const ros::Time& stamp) const { return std::lround(stamp.toSec() / config_.settings.dt); }

  void onTick(const BodyEstimateConstPtr& body, const DesiredStateConstPtr& desired, const GaitScheduleConstPtr& gait,
              const AdaptiveStateStampedConstPtr& adaptive,
              const geometry_msgs::WrenchStampedConstPtr& force, const GroundReactionForcesConstPtr& forces,
              const FootForcesConstPtr& feet, bool repeat) {
    // The controllers also answer the last state (the run's end, tick ticks_): the runner never computes it,
    // and whether it arrives before the truth that ends the run is a race between connections.
    if (repeat || done_ || tickOf(body->header.stamp) >= ticks_) return;
    if (!wall_started_) {
      wall_start_ = std::chrono::steady_clock::now();
      wall_started_ = true;
    }
    RunLogRow row;
    const EstimationOutput est = fromMsg(*body);
    row.estimate = est.body;
    row.fallen = est.fallen;
    const TractionEstimate traction = tractionFrom(*body);
    row.traction_mu = traction.mu;
    row.slip = traction.slip;
    row.slip_drift = traction.drift;
    row.desired = fromMsg(*desired);
    const GaitOutput g = fromMsg(*gait);
    row.contact = g.contact;
    row.adaptive.m_hat = adaptive->m_hat;
    row.adaptive.theta_hat = toEigen(adaptive->theta_hat);
    row.adaptive.s = toEigen(adaptive->s);
    row.F_b_world = toEigen(force->wrench.force);
    const MpcStageOutput mpc = fromMsg(*forces);
    row.ground_forces = mpc.force_world;
    for (int leg = 0; leg < kNumLegs; ++leg) row.foot_force[leg] = feet->force[leg];
    if (mpc.fresh && !realtime_) {
      ++mpc_stats_.solves;
      if (mpc.status != QpStatus::Success) ++mpc_stats_.failures;
      mpc_stats_.solve_ms.add(mpc.solve_ms);
      mpc_stats_.iterations_total += mpc.iterations;
    }
    pending_[tickOf(body->header.stamp)] = row;
    process();
  }

  void onTruth(const nav_msgs::OdometryConstPtr& odom, const geometry_msgs::PoseStampedConstPtr& object,
               const ObjectContactConstPtr& contact, bool repeat) {
    if (repeat || done_) return;
    GroundTruth& g = truths_[tickOf(odom->header.stamp)];
    g = groundTruthFrom(*odom, config_.scenario.object.enabled ? &object->pose : nullptr);
    g.object_contact = config_.scenario.object.enabled && contact->head_contact;
    process();
  }

  // Records tick k once its controller outputs and the ground truth after its step are both in.
  void process() {
    while (!done_) {
      auto row_it = pending_.find(next_);
      const auto truth_it = truths_.find(next_ + 1);
      if (truth_it == truths_.end()) return;
      if (row_it == pending_.end()) {
        // Real time: a later tick's outputs have come, so this tick's never will.
        if (!realtime_ || !have_last_row_ || pending_.upper_bound(next_) == pending_.end()) return;
        row_it = pending_.emplace(next_, last_row_).first;
        ++rows_missing_;
      }
      RunLogRow& row = row_it->second;
      row.truth = truth_it->second;
      row.t = (next_ + 1) * config_.settings.dt;
      MetricsSample sample;
      sample.t = row.t;
      sample.truth = row.truth;
      sample.estimate = row.estimate;
      sample.desired_pos = row.desired.position;
      sample.desired_yaw = row.desired.yaw;
      sample.command = row.desired.command;
      recorder_->record(sample);
      row.forward_velocity_mean = recorder_->forwardVelocityMean();
      if (next_ % log_every_ == 0) writeRunLogRow(log_, row);
      last_adaptive_ = row.adaptive;
      last_row_ = row;
      have_last_row_ = true;
      pending_.erase(row_it);
      truths_.erase(truths_.begin(), truth_it);
      ++next_;
      if (next_ == ticks_) finish(true, "");
    }
  }

  void finish(bool completed, const std::string& error) {
    if (done_) return;
    done_ = true;
    const double wall =
        wall_started_ ? std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count() : 0.0;
    Metrics m;
    m.scenario = config_.scenario.name;
    m.controller = config_.controller;
    m.has_object = config_.scenario.object.enabled;
    getNodeHandle().param("graph/robot_mass_sim_kg", m.robot_mass_sim_kg, 0.0);
    m.completed = completed;
    m.error = error;
    m.sim_time_s = next_ * config_.settings.dt;
    m.wall_time_s = wall;
    m.realtime_factor = wall > 0.0 ? m.sim_time_s / wall : 0.0;
    recorder_->finish(&m);
    m.mass_hat_final = last_adaptive_.m_hat;
    for (int i = 0; i < 3; ++i) {
      if (config_.settings.adaptive.active_axes[i] > 0.5) m.theta_hat_final.push_back(last_adaptive_.theta_hat[i]);
    }
    m.mpc_solves = mpc_stats_.solves;
    m.mpc_failures = mpc_stats_.failures;
    m.mpc_solve_ms_p50 = mpc_stats_.solve_ms.percentile(0.5);
    m.mpc_solve_ms_p99 = mpc_stats_.solve_ms.percentile(0.99);
    m.mpc_solve_ms_max = mpc_stats_.solve_ms.max();
    m.mpc_iters_mean = realtime_ ? (plans_received_ ? static_cast<double>(plan_iterations_) / plans_received_ : 0.0)
                                 : mpc_stats_.itersMean();
    if (realtime_) {
      const ControlLoopStats stats = loop_stats_ ? *loop_stats_ : ControlLoopStats();
      m.extra.emplace_back("control_period_p99_ms", stats.period_p99_ms);
      m.extra.emplace_back("control_period_max_ms", stats.period_max_ms);
      m.extra.emplace_back("control_ticks", static_cast<double>(stats.ticks));
      m.extra.emplace_back("plan_age_ms_p99", stats.plan_age_p99_ms);
      m.extra.emplace_back("plan_age_ms_max", stats.plan_age_max_ms);
      m.extra.emplace_back("stale_plan_ticks", static_cast<double>(stats.stale_plan_ticks));
      m.extra.emplace_back("control_late_ticks", static_cast<double>(stats.late_ticks));
      m.extra.emplace_back("metrics_ticks_without_controller_output", static_cast<double>(rows_missing_));
      const ControlLoopStats bridge = bridge_stats_ ? *bridge_stats_ : ControlLoopStats();
      m.extra.emplace_back("bridge_period_p99_ms", bridge.period_p99_ms);
      m.extra.emplace_back("bridge_period_max_ms", bridge.period_max_ms);
      m.extra.emplace_back("bridge_damped_periods", static_cast<double>(bridge.stale_plan_ticks));
      m.extra.emplace_back("bridge_late_periods", static_cast<double>(bridge.late_ticks));
    }
    addFaultRecord(&m);
    log_.close();
    std::ofstream(fs::path(out_dir_) / "metrics.json") << m.toJson();
    NODELET_INFO("wrote %s/metrics.json (%s, realtime factor %.2f): shutting the graph down", out_dir_.c_str(),
                 completed ? "completed" : error.c_str(), m.realtime_factor);
    ros::shutdown();
  }

  // sim_node's record of its safe stand after a lost controller (SimNodelet::holdSafely), if there was one.
  void addFaultRecord(Metrics* m) {
    XmlRpc::XmlRpcValue f;
    if (!getNodeHandle().getParam("graph/sim_fault", f) || f.getType() != XmlRpc::XmlRpcValue::TypeStruct) return;
    auto num = [&f](const char* key) {
      if (!f.hasMember(key)) return std::nan("");
      XmlRpc::XmlRpcValue& v = f[key];
      if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(v);
      if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<double>(static_cast<int>(v));
      if (v.getType() == XmlRpc::XmlRpcValue::TypeBoolean) return static_cast<bool>(v) ? 1.0 : 0.0;
      return std::nan("");
    };
    m->extra.emplace_back("fault_t_last_command", num("t_last_command"));
    m->extra.emplace_back("fault_reaction_ms", (num("t_safe") - num("t_last_command")) * 1e3);
    m->extra.emplace_back("fault_held_s", num("held_s"));
    m->extra.emplace_back("fault_trunk_height_min_m", num("trunk_height_min_m"));
    m->extra.emplace_back("fault_tilt_max_rad", num("tilt_max_rad"));
    m->extra.emplace_back("fault_tau_command_max_nm", num("tau_command_max_nm"));
    m->extra.emplace_back("fault_tau_limit_nm", num("tau_limit_nm"));
    m->extra.emplace_back("fault_fell", num("fell"));
  }

  static constexpr double kReadyPoll = 0.02;  // s (wall)

  GraphConfig config_;
  bool realtime_ = false;
  ros::NodeHandle sub_nh_;
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  RunLogRow last_row_;
  bool have_last_row_ = false;
  long rows_missing_ = 0;
  ControlLoopStatsConstPtr loop_stats_, bridge_stats_;
  std::string out_dir_;
  ros::Publisher ready_pub_;
  ros::WallTimer ready_timer_;
  int log_every_ = 10;
  long ticks_ = 0;
  long next_ = 0;
  bool done_ = false;
  std::unique_ptr<MetricsRecorder> recorder_;
  std::ofstream log_;
  std::map<long, RunLogRow> pending_;
  std::map<long, GroundTruth> truths_;
  AdaptiveState last_adaptive_;
  MpcStats mpc_stats_;
  long plans_received_ = 0, plan_iterations_ = 0;  // real time: the plans that reached this node
  bool wall_started_ = false;
  std::chrono::steady_clock::time_point wall_start_;
  std::vector<ros::Subscriber> subs_;
  ros::Subscriber low_cmd_sub_;  // not in subs_: metrics_ready does not wait for it
  TickSync<BodyEstimate, DesiredState, GaitSchedule, AdaptiveStateStamped, geometry_msgs::WrenchStamped,
           GroundReactionForces, FootForces>
      tick_sync_{[this](const BodyEstimateConstPtr& b, const DesiredStateConstPtr& d, const GaitScheduleConstPtr& g,
                        const AdaptiveStateStampedConstPtr& a,
                        const geometry_msgs::WrenchStampedConstPtr& f, const GroundReactionForcesConstPtr& r,
                        const FootForcesConstPtr& ff, bool rep) { onTick(b, d, g, a, f, r, ff, rep); }};
  TickSync<nav_msgs::Odometry, geometry_msgs::PoseStamped, ObjectContact> truth_sync_{
      [this](const nav_msgs::OdometryConstPtr& o, const geometry_msgs::PoseStampedConstPtr& p,
             const ObjectContactConstPtr& c, bool r) { onTruth(o, p, c, r); }};
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::MetricsNodelet, nodelet::Nodelet)
