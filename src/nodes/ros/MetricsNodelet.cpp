// metrics_node: records ground truth (t_{k+1}, after the step) against the estimate, desired state and
// command of tick k with the runner's MetricsRecorder; at the scenario's duration writes
// <out_dir>/metrics.json (the runner's keys) and log.csv, and shuts the graph down.
// Real time (~realtime true): counts the MPC's solves from its plans (mpc_plan), adds the leg loop's own
// figures (control_stats: control_period_p99_ms ...) and the bridge loop's (bridge_stats), and a tick whose controller outputs never came (the
// loop did not answer that state) is recorded with the previous tick's outputs and counted
// (metrics_ticks_without_controller_output).
// Several robots (~robot_graphs true, the scenario's `robots:`; launch/robots.launch): one record per robot from
// its inputs under <name>/, in the world frame (its estimate and desired trajectory moved by where it started,
// as the runner does); metrics.json holds the first robot's keys at the top and every robot's under "robots",
// log.csv is the first robot's, log_<name>.csv the others' (the runner's files).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <type_traits>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/callback_queue.h>
#include <ros/spinner.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include "adaptive_locomanip/ControlLoopStats.h"
#include "adaptive_locomanip/control/MpcStage.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/FaultRecord.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/NodeDiagnostics.h"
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
    if (!tracks_.empty() && !done_) {
      char head[120];
      std::snprintf(head, sizeof(head), "shut down at t=%.3f before the scenario's end (%.3f s); ",
                    minNext() * config_.settings.dt, config_.scenario.duration);
      finish(false, head + diagnoseInputs());
    }
  }

 private:
  // One robot's record: its inputs (synchronised by stamp), its recorder and log.
  struct Track {
    std::string prefix;  // "" (one robot, at the root) or "<name>/"
    std::string name;    // its key under "robots" ("" with one robot)
    Vec3 offset = Vec3::Zero();  // where it started (world): its estimator's odom origin
    std::unique_ptr<MetricsRecorder> recorder;
    std::ofstream log;
    long next = 0;
    std::map<long, RunLogRow> pending;
    std::map<long, GroundTruth> truths;
    AdaptiveState last_adaptive;
    MpcStats mpc_stats;
    long plans_received = 0, plan_iterations = 0;  // real time: the plans that reached this node
    RunLogRow last_row;
    bool have_last_row = false;
    long rows_missing = 0;
    ControlLoopStatsConstPtr loop_stats, bridge_stats;
    std::unique_ptr<TickSync<BodyEstimate, DesiredState, GaitSchedule, AdaptiveStateStamped,
                             geometry_msgs::WrenchStamped, GroundReactionForces, FootForces>> tick_sync;
    std::unique_ptr<TickSync<nav_msgs::Odometry, geometry_msgs::PoseStamped, ObjectContact>> truth_sync;
  };

  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = loadGraphConfig(pnh);
    out_dir_ = requireString(pnh, "out_dir");
    log_every_ = requireInt(pnh, "log_every", 1, 1000000);
    realtime_ = requireBool(pnh, "realtime");
    const bool robot_graphs = requireBool(pnh, "robot_graphs");
    const Scenario& sc = config_.scenario;
    if (sc.robots_given != robot_graphs) {
      throw ParamError(sc.path + ": " + (sc.robots_given ? "robots: runs only through robots.launch" :
                                                            "no robots: list, but robot_graphs is true") +
                       " (" + pnh.resolveName("robot_graphs") + ")");
    }
    ticks_ = std::lround(sc.duration / config_.settings.dt);
    fs::create_directories(out_dir_);
    sub_nh_ = nh;
    if (realtime_) sub_nh_.setCallbackQueue(&ownQueue());
    // Only the rate of what it records (ground_truth, one per tick; the first robot's with several).
    diagnostics_ = std::make_unique<NodeDiagnostics>(nh, pnh, getName(), topic(pnh, "ground_truth"),
                                                     1.0 / config_.settings.dt);
    const std::size_t n = robot_graphs ? sc.robots.size() : 1;
    for (std::size_t r = 0; r < n; ++r) {
      tracks_.push_back(std::make_unique<Track>());
      Track& tr = *tracks_.back();
      if (robot_graphs) {
        const RobotPlacement& p = sc.robots[r].placement;
        tr.name = p.name;
        tr.prefix = p.name + "/";
        tr.offset = Vec3(p.x, p.y, 0.0);
      }
      tr.recorder = std::make_unique<MetricsRecorder>(sc.terrain, sc.window_start, sc.window_end,
                                                      config_.settings.dt, sc.object);
      const std::string file = r == 0 ? "log.csv" : "log_" + tr.name + ".csv";
      tr.log.open(fs::path(out_dir_) / file);
      if (!tr.log) throw ParamError("param " + pnh.resolveName("out_dir") + ": cannot write " + out_dir_ + "/" + file);
      tr.log << std::setprecision(6);
      writeRunLogHeader(tr.log);
      subscribeTrack(&tr, pnh);
    }
    // The sim's status is the root's (one sim for every robot).
    subs_.push_back(subscribe<std_msgs::String>(sub_nh_, topic(pnh, "sim_status"), [this](const std_msgs::StringConstPtr& m) {
      if (m->data.rfind("error", 0) == 0) finish(false, m->data + "; cause: " + diagnoseInputs());
    }, kUnboundedQueue));
    ready_pub_ = nh.advertise<std_msgs::Empty>(topic(pnh, "metrics_ready"), 1, true);
    ready_timer_ = sub_nh_.createWallTimer(ros::WallDuration(kReadyPoll), [this](const ros::WallTimerEvent&) {
      announceWhenConnected();
    });
    if (realtime_) {
      spinner_ = std::make_unique<ros::AsyncSpinner>(1, &ownQueue());
      spinner_->start();
    }
  }

  // Real time: this node's callbacks run on a thread of their own, off the controller chain's (real-time)
  // callback thread (graph_manager raises it to SCHED_FIFO 1 with the process' other threads, below every
  // loop); nothing is dropped (unbounded queues).
  void subscribeTrack(Track* tp, ros::NodeHandle& pnh) {
    Track& tr = *tp;
    const std::string& pre = tr.prefix;
    tr.tick_sync = std::make_unique<std::remove_reference_t<decltype(*tr.tick_sync)>>(
        [this, tp](const BodyEstimateConstPtr& b, const DesiredStateConstPtr& d, const GaitScheduleConstPtr& g,
                   const AdaptiveStateStampedConstPtr& a, const geometry_msgs::WrenchStampedConstPtr& f,
                   const GroundReactionForcesConstPtr& r, const FootForcesConstPtr& ff,
                   bool rep) { onTick(tp, b, d, g, a, f, r, ff, rep); });
    tr.truth_sync = std::make_unique<std::remove_reference_t<decltype(*tr.truth_sync)>>(
        [this, tp](const nav_msgs::OdometryConstPtr& o, const geometry_msgs::PoseStampedConstPtr& p,
                   const ObjectContactConstPtr& c, bool r) { onTruth(tp, o, p, c, r); });
    subs_.push_back(subscribe<BodyEstimate>(sub_nh_, pre + topic(pnh, "body_estimate"),
                                            [tp](const BodyEstimateConstPtr& m) { tp->tick_sync->add<0>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<DesiredState>(sub_nh_, pre + topic(pnh, "desired_state"),
                                            [tp](const DesiredStateConstPtr& m) { tp->tick_sync->add<1>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<GaitSchedule>(sub_nh_, pre + topic(pnh, "gait_schedule"),
                                            [tp](const GaitScheduleConstPtr& m) { tp->tick_sync->add<2>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<AdaptiveStateStamped>(sub_nh_, pre + topic(pnh, "adaptive_state"),
        [tp](const AdaptiveStateStampedConstPtr& m) { tp->tick_sync->add<3>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<geometry_msgs::WrenchStamped>(sub_nh_, pre + topic(pnh, "manipulation_force"),
        [tp](const geometry_msgs::WrenchStampedConstPtr& m) { tp->tick_sync->add<4>(m); }, kUnboundedQueue));
    // Real time: the forces the leg controller applied (its own output), not the MPC's.
    subs_.push_back(subscribe<GroundReactionForces>(
        sub_nh_, pre + topic(pnh, "ground_forces"), [tp](const GroundReactionForcesConstPtr& m) { tp->tick_sync->add<5>(m); },
        kUnboundedQueue, realtime_ ? kTickStage<LowCmdStamped> : kTickStage<GroundReactionForces>));
    subs_.push_back(subscribe<FootForces>(sub_nh_, pre + topic(pnh, "foot_forces"),
                                          [tp](const FootForcesConstPtr& m) { tp->tick_sync->add<6>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<nav_msgs::Odometry>(sub_nh_, pre + topic(pnh, "ground_truth"),
                                                  [this, tp](const nav_msgs::OdometryConstPtr& m) {
                                                    if (tp == tracks_.front().get()) diagnostics_->tickInput();
                                                    tp->truth_sync->add<0>(m);
                                                  }, kUnboundedQueue));
    subs_.push_back(subscribe<geometry_msgs::PoseStamped>(
        sub_nh_, pre + topic(pnh, "object_pose"),
        [tp](const geometry_msgs::PoseStampedConstPtr& m) { tp->truth_sync->add<1>(m); }, kUnboundedQueue));
    subs_.push_back(subscribe<ObjectContact>(
        sub_nh_, pre + topic(pnh, "object_contact"), [tp](const ObjectContactConstPtr& m) { tp->truth_sync->add<2>(m); },
        kUnboundedQueue));
    // The leg controller's command only tells where a stopped graph broke (InputWatch).
    low_cmd_subs_.push_back(subscribe<LowCmdStamped>(sub_nh_, pre + topic(pnh, "low_cmd"),
                                                     [](const LowCmdStampedConstPtr&) {}, kUnboundedQueue));
    if (realtime_) {
      subs_.push_back(subscribe<MpcPlanStamped>(sub_nh_, pre + topic(pnh, "mpc_plan"), [tp](const MpcPlanStampedConstPtr& m) {
        // The MPC thread's own counts; solve time and iterations per plan.
        tp->mpc_stats.solves = static_cast<long>(m->solves);
        tp->mpc_stats.failures = static_cast<long>(m->failures);
        tp->mpc_stats.solve_ms.add(m->solve_ms);
        ++tp->plans_received;
        tp->plan_iterations += m->iterations;
      }, kUnboundedQueue, -1));  // not watched: a plan per solve, its newest stamp lags the ticks' by up to a solve
      subs_.push_back(subscribe<ControlLoopStats>(sub_nh_, pre + topic(pnh, "control_stats"),
                                                  [tp](const ControlLoopStatsConstPtr& m) { tp->loop_stats = m; },
                                                  kUnboundedQueue));
      subs_.push_back(subscribe<ControlLoopStats>(sub_nh_, pre + topic(pnh, "bridge_stats"),
                                                  [tp](const ControlLoopStatsConstPtr& m) { tp->bridge_stats = m; },
                                                  kUnboundedQueue));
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
  long minNext() const {
    long n = ticks_;
    for (const auto& t : tracks_) n = std::min(n, t->next);
    return n;
  }

  void onTick(Track* tr, const BodyEstimateConstPtr& body, const DesiredStateConstPtr& desired,
              const GaitScheduleConstPtr& gait, const AdaptiveStateStampedConstPtr& adaptive,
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
    // As the runner's WeightEstimator::ratio(): the estimate over a1.yaml's m0 g.
    row.weight_ratio = est.weight / (config_.params.srb_mass * config_.params.gravity);
    const TractionEstimate traction = tractionFrom(*body);
    row.traction_mu = traction.mu;
    row.slip = traction.slip;
    row.slip_drift = traction.drift;
    row.desired = fromMsg(*desired);
    if (!tr->offset.isZero()) {  // the runner's world frame (ScenarioRunner: toWorld)
      row.estimate.pos += tr->offset;
      row.desired.position += tr->offset;
    }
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
      ++tr->mpc_stats.solves;
      if (mpc.status != QpStatus::Success) ++tr->mpc_stats.failures;
      tr->mpc_stats.solve_ms.add(mpc.solve_ms);
      tr->mpc_stats.iterations_total += mpc.iterations;
    }
    tr->pending[tickOf(body->header.stamp)] = row;
    process(tr);
  }

  void onTruth(Track* tr, const nav_msgs::OdometryConstPtr& odom, const geometry_msgs::PoseStampedConstPtr& object,
               const ObjectContactConstPtr& contact, bool repeat) {
    if (repeat || done_) return;
    GroundTruth& g = tr->truths[tickOf(odom->header.stamp)];
    g = groundTruthFrom(*odom, config_.scenario.object.enabled ? &object->pose : nullptr);
    g.object_contact = config_.scenario.object.enabled && contact->head_contact;
    process(tr);
  }

  // Records tick k once its controller outputs and the ground truth after its step are both in.
  void process(Track* tr) {
    while (!done_ && tr->next < ticks_) {
      auto row_it = tr->pending.find(tr->next);
      const auto truth_it = tr->truths.find(tr->next + 1);
      if (truth_it == tr->truths.end()) return;
      if (row_it == tr->pending.end()) {
        // Real time: a later tick's outputs have come, so this tick's never will.
        if (!realtime_ || !tr->have_last_row || tr->pending.upper_bound(tr->next) == tr->pending.end()) return;
        row_it = tr->pending.emplace(tr->next, tr->last_row).first;
        ++tr->rows_missing;
      }
      RunLogRow& row = row_it->second;
      row.truth = truth_it->second;
      row.t = (tr->next + 1) * config_.settings.dt;
      MetricsSample sample;
      sample.t = row.t;
      sample.truth = row.truth;
      sample.estimate = row.estimate;
      sample.desired_pos = row.desired.position;
      sample.desired_yaw = row.desired.yaw;
      sample.command = row.desired.command;
      tr->recorder->record(sample);
      row.forward_velocity_mean = tr->recorder->forwardVelocityMean();
      if (tr->next % log_every_ == 0) writeRunLogRow(tr->log, row);
      tr->last_adaptive = row.adaptive;
      tr->last_row = row;
      tr->have_last_row = true;
      tr->pending.erase(row_it);
      tr->truths.erase(tr->truths.begin(), truth_it);
      ++tr->next;
    }
    if (!done_ && minNext() == ticks_) finish(true, "");
  }

  Metrics trackMetrics(Track& tr, bool completed, const std::string& error, double wall) {
    Metrics m;
    m.scenario = config_.scenario.name;
    m.controller = config_.controller;
    m.has_object = config_.scenario.object.enabled;
    m.robot = tr.name;
    getNodeHandle().param(tr.prefix + "graph/robot_mass_sim_kg", m.robot_mass_sim_kg, 0.0);
    m.completed = completed;
    m.error = error;
    // Every robot's record ends at the same tick (the runner's): the first one still waiting.
    m.sim_time_s = minNext() * config_.settings.dt;
    m.wall_time_s = wall;
    m.realtime_factor = wall > 0.0 ? m.sim_time_s / wall : 0.0;
    tr.recorder->finish(&m);
    m.mass_hat_final = tr.last_adaptive.m_hat;
    for (int i = 0; i < 3; ++i) {
      if (config_.settings.adaptive.active_axes[i] > 0.5) m.theta_hat_final.push_back(tr.last_adaptive.theta_hat[i]);
    }
    const MpcStats& st = tr.mpc_stats;
    m.mpc_solves = st.solves;
    m.mpc_failures = st.failures;
    m.mpc_solve_ms_p50 = st.solve_ms.percentile(0.5);
    m.mpc_solve_ms_p99 = st.solve_ms.percentile(0.99);
    m.mpc_solve_ms_max = st.solve_ms.max();
    m.mpc_iters_mean = realtime_ ? (tr.plans_received ? static_cast<double>(tr.plan_iterations) / tr.plans_received : 0.0)
                                 : st.itersMean();
    if (realtime_) {
      const ControlLoopStats stats = tr.loop_stats ? *tr.loop_stats : ControlLoopStats();
      m.extra.emplace_back("control_period_p99_ms", stats.period_p99_ms);
      m.extra.emplace_back("control_period_max_ms", stats.period_max_ms);
      m.extra.emplace_back("control_ticks", static_cast<double>(stats.ticks));
      m.extra.emplace_back("plan_age_ms_p99", stats.plan_age_p99_ms);
      m.extra.emplace_back("plan_age_ms_max", stats.plan_age_max_ms);
      m.extra.emplace_back("stale_plan_ticks", static_cast<double>(stats.stale_plan_ticks));
      m.extra.emplace_back("stale_plan_episodes", static_cast<double>(stats.stale_plan_episodes));
      m.extra.emplace_back("control_late_ticks", static_cast<double>(stats.late_ticks));
      m.extra.emplace_back("metrics_ticks_without_controller_output", static_cast<double>(tr.rows_missing));
      const ControlLoopStats bridge = tr.bridge_stats ? *tr.bridge_stats : ControlLoopStats();
      m.extra.emplace_back("bridge_period_p99_ms", bridge.period_p99_ms);
      m.extra.emplace_back("bridge_period_max_ms", bridge.period_max_ms);
      m.extra.emplace_back("bridge_damped_periods", static_cast<double>(bridge.stale_plan_ticks));
      m.extra.emplace_back("bridge_late_periods", static_cast<double>(bridge.late_ticks));
    }
    addFaultRecord(tr.prefix, &m);
    tr.log.close();
    return m;
  }

  void finish(bool completed, const std::string& error) {
    if (done_) return;
    done_ = true;
    const double wall =
        wall_started_ ? std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count() : 0.0;
    std::vector<Metrics> per_robot;
    for (auto& tr : tracks_) per_robot.push_back(trackMetrics(*tr, completed, error, wall));
    // The first robot's keys at the top level; with `robots:` every robot's under "robots" (CONTRACT.md).
    Metrics m = per_robot.front();
    if (config_.scenario.robots_given) m.robots = per_robot;
    std::ofstream(fs::path(out_dir_) / "metrics.json") << m.toJson();
    NODELET_INFO("wrote %s/metrics.json (%s, realtime factor %.2f): shutting the graph down", out_dir_.c_str(),
                 completed ? "completed" : error.c_str(), m.realtime_factor);
    ros::shutdown();
  }

  // sim_node's record of its safe stand after a lost controller (SimNodelet::holdSafely), if there was one.
  void addFaultRecord(const std::string& prefix, Metrics* m) {
    XmlRpc::XmlRpcValue f;
    if (!getNodeHandle().getParam(prefix + kFaultRecordParam, f) || f.getType() != XmlRpc::XmlRpcValue::TypeStruct) return;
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
  ros::NodeHandle sub_nh_;  // real time: on ownQueue()
  std::unique_ptr<NodeDiagnostics> diagnostics_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  std::string out_dir_;
  ros::Publisher ready_pub_;
  ros::WallTimer ready_timer_;
  int log_every_ = 10;
  long ticks_ = 0;
  bool done_ = false;
  std::vector<std::unique_ptr<Track>> tracks_;  // robot r's at r (pointers: the callbacks hold them)
  bool wall_started_ = false;
  std::chrono::steady_clock::time_point wall_start_;
  std::vector<ros::Subscriber> subs_;
  std::vector<ros::Subscriber> low_cmd_subs_;  // not in subs_: metrics_ready does not wait for them
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::MetricsNodelet, nodelet::Nodelet)
