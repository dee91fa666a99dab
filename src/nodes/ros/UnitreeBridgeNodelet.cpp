// unitree_bridge_node: the robot side of the real-time graph. A 1 kHz loop on the wall clock
// (steady_clock, absolute deadlines: clock_nanosleep TIMER_ABSTIME; SCHED_FIFO and mlockall where allowed) that, every period, takes the newest LowCmd, passes it through gate()
// (the safety layer, hardware/BridgeCore.h: mode machine, watchdogs, joint/torque/power limits, from
// config/hardware.yaml), hands it to the robot link (RobotIo), lets one period pass (advance) and publishes
// the state it reads back (imu, joint_state, foot_forces). It never waits for the controller. Stamps are ROS
// time: with link sim the sim's time, which this loop also publishes on /clock every period (/use_sim_time
// true, as Gazebo and sim_node); with link sdk the wall clock: the robot's tick plus an offset fixed at its
// first state (hardware/StampOffset.h), /use_sim_time false. The loop itself, its watchdogs' wall clock
// (link sdk), its waits and statistics run on steady_clock: a stalled sim stops ROS time, not them. Modes by
// the service ~set_mode (SetMode), the e-stop topic damps at once; the mode and the last safety action are
// published (latched) on bridge_mode and logged.
//   ~link sim: a MuJoCo A1 (terrain and object from /graph/scenario when it is set, else flat ground),
//              stepped once per period; also publishes /clock, ground truth, the object pose and its contact
//              with the head (metrics, rviz).
//              With a scenario, a watchdog's damping in walk (the controller lost: no LowCmd for
//              command_timeout) is recorded for ~fault_hold s (FaultHold's record: graph/sim_fault, metrics.json's
//              fault_* keys) and then the run ends with "error: controller lost: ..." on sim_status.
//              Before the loop starts it holds the sim and re-sends the first state until the first LowCmd
//              comes (the robot is "switched on" once the controller is up). With a scenario it stops at
//              `duration`.
//   ~link sdk: unitree_legged_sdk 3.3.x over UDP to ~robot_ip. Only in a build made with UNITREE_SDK_DIR;
//              this build refuses it with one line.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <geometry_msgs/PoseStamped.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/callback_queue.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include "adaptive_locomanip/ControlLoopStats.h"
#include "adaptive_locomanip/SetMode.h"
#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/LogHistogram.h"
#include "adaptive_locomanip/common/PeriodTrace.h"
#include "adaptive_locomanip/common/ThreadPriority.h"
#include "adaptive_locomanip/hardware/BridgeCore.h"
#include "adaptive_locomanip/hardware/HardwareSettings.h"
#include "adaptive_locomanip/hardware/StampOffset.h"
#include "adaptive_locomanip/hardware/UnitreeSdkLink.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/FaultRecord.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/HandOffPublisher.h"
#include "adaptive_locomanip/ros/NodeDiagnostics.h"
#include "adaptive_locomanip/scenario/FaultHold.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

namespace adaptive_locomanip {
namespace ros_nodes {

namespace {
using Clock = std::chrono::steady_clock;
// Deadlines missed by more than this many periods are dropped instead of caught up (the sim would
// otherwise run a burst of steps with no command in between).
constexpr int kMaxCatchUpPeriods = 10;
constexpr double kHistogramMinMs = 1e-3;
constexpr double kHistogramResolution = 0.01;  // 1 %: 0.01 ms at the 1 ms period
constexpr double kHistogramMaxMs = 1e4;  // the exact maximum is kept beyond it
constexpr double kReportEvery = 5.0;  // s (wall) between the loop's log lines
constexpr long kStatsEvery = 100;     // periods between bridge_stats messages
// Messages in the hand-off ring before the loop spills into its own queue: the sim's /clock and three ground-truth
// messages per period make this ~1 s of backlog at 1 kHz.
constexpr std::size_t kHandOffCapacity = 4096;
// The hand-off thread's SCHED_FIFO priority when the loop has one: the lowest, above every normal thread (at
// normal scheduling it fell 1024 messages behind at load 7, /tmp/soak_rtstall_5) and below every loop.
constexpr int kHandOffPriority = 1;

double seconds(Clock::time_point t) { return std::chrono::duration<double>(t.time_since_epoch()).count(); }
}  // namespace

class UnitreeBridgeNodelet : public GraphNodelet {
 public:
  ~UnitreeBridgeNodelet() override {
    stop_ = true;
    if (worker_.joinable()) worker_.join();
  }

 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    controller_ = loadControllerConfig(pnh);
    frames_ = loadFrames(pnh);
    link_ = requireString(pnh, "link");
    const std::string hardware_path = requireString(pnh, "hardware_config");
    HardwareSettings hardware;
    try {
      hardware = HardwareSettings::loadFile(hardware_path, controller_.params);
    } catch (const ConfigError& e) {
      throw ParamError("param " + pnh.resolveName("hardware_config") + ": " + hardware_path + ": " + e.what());
    }
    // link sim on a development machine without a real-time kernel: the controller graph's callback chain
    // has shown single gaps of 11-14 ms between LowCmds, which the robot's 10 ms watchdog latches into
    // damping. The simulated link may therefore be given a longer one (a1_hardware.launch: 50 ms for
    // link:=sim); the SDK link always keeps config/hardware.yaml's.
    const double sim_command_timeout = requireDouble(pnh, "sim_command_timeout", 0.0, 1.0);
    if (sim_command_timeout > 0.0) {
      if (link_ != "sim") throw ParamError("param " + pnh.resolveName("sim_command_timeout") + ": for link sim only");
      NODELET_WARN("link sim: command watchdog %.0f ms instead of config/hardware.yaml's %.0f ms (non-real-time host)",
                   sim_command_timeout * 1e3, hardware.watchdog.command_timeout * 1e3);
      hardware.watchdog.command_timeout = sim_command_timeout;
    }
    core_ = std::make_unique<BridgeCore>(hardware);
    const std::string start_mode = requireString(pnh, "start_mode");
    startup_timeout_ = requireDouble(pnh, "startup_timeout", 1e-3, 3600.0);
    resend_period_ = requireDouble(pnh, "resend_period", 1e-3, 60.0);
    wait_for_metrics_ = requireBool(pnh, "wait_for_metrics");
    priority_ = requireInt(pnh, "realtime_priority", 0, 99);
    period_ = controller_.settings.dt;
    fault_hold_ = requireDouble(pnh, "fault_hold", 0.0, 60.0);
    // The stamps are ROS time only with the clock the link implies (a1_hardware.launch sets it).
    if ((link_ == "sim") != ros::Time::isSimTime()) {
      throw ParamError("param /use_sim_time: must be " + std::string(link_ == "sim" ? "true" : "false") + " for link " +
                       link_ + (link_ == "sim" ? " (the bridge publishes /clock with the sim's time)"
                                               : " (a real robot's stamps are on the wall clock)"));
    }
    if (link_ == "sim") {
      initSim(nh);
    } else if (link_ == "sdk") {
      std::string scenario;
      if (nh.getParam("graph/scenario", scenario) && !scenario.empty()) {
        throw ParamError("link sdk: a scenario (" + scenario + ") is for link:=sim only");
      }
      const std::string ip = requireString(pnh, "robot_ip");
#ifdef ADAPTIVE_LOCOMANIP_HAVE_UNITREE_SDK
      try {
        sdk_ = std::make_unique<UnitreeSdkLink>(SdkLinkSettings::make(ip, hardware.sdk), hardware.foot_force);
      } catch (const ConfigError& e) {
        throw ParamError("param " + pnh.resolveName("robot_ip") + ": " + e.what());
      }
      robot_ = sdk_.get();
      state_ = robot_->read();
      stamps_.observe(state_.time, hostNowNs());  // the link's reading before the robot speaks
#else
      throw ParamError("link sdk (robot_ip " + ip + "): this build has no unitree_legged_sdk (it was built without "
                       "UNITREE_SDK_DIR); rebuild with UNITREE_SDK_DIR=/path/to/unitree_legged_sdk-3.3.x, or run "
                       "link:=sim");
#endif
    } else {
      throw ParamError("param " + pnh.resolveName("link") + ": must be sim or sdk, got '" + link_ + "'");
    }
    if (start_mode == "walk") {
      // Only a simulated robot can start walking: it is reset standing. A real one lies until stepped up.
      if (link_ != "sim") throw ParamError("param " + pnh.resolveName("start_mode") + ": walk is for link sim only");
      core_->startWalking();
    } else if (start_mode != "passive") {
      throw ParamError("param " + pnh.resolveName("start_mode") + ": must be passive or walk, got '" + start_mode + "'");
    }

    imu_pub_ = nh.advertise<sensor_msgs::Imu>(topic(pnh, "imu"), kQueueSize);
    joint_pub_ = nh.advertise<sensor_msgs::JointState>(topic(pnh, "joint_state"), kQueueSize);
    feet_pub_ = nh.advertise<FootForces>(topic(pnh, "foot_forces"), kQueueSize);
    if (sim_) {
      // Global, as sim_node's: one clock for every robot namespace.
      clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", kQueueSize);
      truth_pub_ = nh.advertise<nav_msgs::Odometry>(topic(pnh, "ground_truth"), kQueueSize);
      object_pub_ = nh.advertise<geometry_msgs::PoseStamped>(topic(pnh, "object_pose"), kQueueSize);
      contact_pub_ = nh.advertise<ObjectContact>(topic(pnh, "object_contact"), kQueueSize);
    }
    status_pub_ = nh.advertise<std_msgs::String>(topic(pnh, "sim_status"), 1, true);
    stats_pub_ = nh.advertise<ControlLoopStats>(topic(pnh, "bridge_stats"), 1, true);
    mode_pub_ = nh.advertise<std_msgs::String>(topic(pnh, "bridge_mode"), 1, true);
    // The loop thread polls its own queue: the newest command is taken at the top of every period.
    cb_nh_ = nh;
    cb_nh_.setCallbackQueue(&queue_);
    diagnostics_ = std::make_unique<NodeDiagnostics>(nh, pnh, getName(), topic(pnh, "low_cmd"), 1.0 / period_);
    diagnostics_->updater().add("bridge mode", this, &UnitreeBridgeNodelet::reportMode);
    low_cmd_sub_ = subscribe<LowCmdStamped>(cb_nh_, topic(pnh, "low_cmd"), [this](const LowCmdStampedConstPtr& m) {
      diagnostics_->tickInput();
      received_ = fromMsg(*m);
      received_at_ = safetyNow();
      received_stamp_ = m->header.stamp.toSec();
      have_cmd_ = true;
    });
    metrics_ready_sub_ = subscribe<std_msgs::Empty>(cb_nh_, topic(pnh, "metrics_ready"),
                                                    [this](const std_msgs::EmptyConstPtr&) { metrics_ready_ = true; });
    // The mode service and the e-stop run on the loop's own queue (BridgeCore is used by one thread).
    estop_sub_ = subscribe<std_msgs::Empty>(cb_nh_, topic(pnh, "estop"), [this](const std_msgs::EmptyConstPtr&) {
      if (robot_ != nullptr) robot_->write(core_->estop(safetyNow()));
      publishMode();
    });
    ros::NodeHandle service_nh(pnh);
    service_nh.setCallbackQueue(&queue_);
    mode_srv_ = service_nh.advertiseService<SetMode::Request, SetMode::Response>(
        "set_mode", [this](SetMode::Request& req, SetMode::Response& res) {
          BridgeMode target;
          if (!parseMode(req.mode, &target)) {
            res.accepted = false;
            res.reason = "unknown mode '" + req.mode + "' (passive, stand_up, walk, damping)";
          } else {
            const Transition t = core_->request(target, safetyNow());
            res.accepted = t.accepted;
            res.reason = t.reason;
          }
          res.mode = modeName(core_->mode());
          publishMode();
          return true;
        });
    publishMode();
    // What only metrics, rviz and scripts read (ground truth, the loop's statistics) is published by the hand-off's
    // thread (SCHED_FIFO 1, below the loop; roscpp's locks block it, not the loop); the controller's inputs (imu, joint_state, foot_forces: in-process subscribers) and
    // the rare mode changes stay on the loop.
    handoff_ = std::make_unique<HandOffPublisher>(kHandOffCapacity, period_, priority_ > 0 ? kHandOffPriority : 0);
    worker_ = std::thread([this] { run(); });
  }

  void initSim(ros::NodeHandle& nh) {
    std::string scenario_path;
    nh.getParam("graph/scenario", scenario_path);
    const std::string sim_config = requireString(nh, "graph/sim_config");
    Scenario sc;
    try {
      if (scenario_path.empty()) {
        sc.name = "a1_sim";
        sc.robot_model = ScenarioRunner::defaultRobotModelPath();
        sc.duration = std::numeric_limits<double>::infinity();  // no end: runs until shut down
      } else {
        sc = Scenario::load(scenario_path, ScenarioRunner::defaultRobotModelPath());
        ticks_ = std::lround(sc.duration / period_);
      }
      sim_ = std::make_unique<MujocoSim>(sc.robot_model, sc.terrain, sc.object, controller_.params,
                                         ScenarioRunner::simSettings(sc, sim_config, controller_.params, controller_.settings.dt));
    } catch (const ConfigError& e) {
      throw ParamError((scenario_path.empty() ? sim_config : scenario_path) + ": " + e.what());
    }
    sim_->reset();
    robot_ = sim_.get();
    terrain_ = sc.terrain;
    nh.setParam("graph/robot_mass_sim_kg", sim_->totalRobotMass());
    nh.deleteParam(kFaultRecordParam);  // a previous run's, on the same master
  }

  // The clock of the safety layer (its watchdogs, the stand-up's timing). A real robot moves on the wall clock.
  // The simulated one moves only when this loop steps it: when the host does not run the loop's thread (this
  // 2-core VM has left any thread, even a lone SCHED_FIFO 90 one, unscheduled for ~100 ms: README, "Real-time
  // mode"), the simulated robot stands still as well, so a command is as old as the robot time stepped since
  // it came. On the wall clock such a stall of the bridge's own thread made the command it had just taken look
  // 50 ms old and damped a robot that had not moved. A stall of the controller's threads still ages the
  // command: the sim goes on stepping.
  double safetyNow() const { return sim_ ? robot_->time() : seconds(Clock::now()); }

  // The one place where a command is checked before it reaches the robot: the safety layer.
  LowCmd gate(const LowCmd& cmd, const LowState& state, double now) {
    const LowCmd out = core_->tick(now, state, have_cmd_ ? &cmd : nullptr, received_at_);
    const BridgeStatus& st = core_->status();
    if (st.mode != published_mode_ || st.last_reason_time != published_reason_time_) publishMode();
    return out;
  }

  // What the loop thread last handed over (on a mode change, and with its statistics): walk, passive and
  // stand_up are OK, damping (a fault, the e-stop, a tilt) is an error with its reason.
  void reportMode(diagnostic_updater::DiagnosticStatusWrapper& status) {
    std::lock_guard<std::mutex> lock(report_mutex_);
    status.summary(report_.damping ? diagnostic_msgs::DiagnosticStatus::ERROR : diagnostic_msgs::DiagnosticStatus::OK,
                   report_.mode);
    status.add("link", link_);
    status.add("periods", report_.periods);
    status.add("periods not in walk", report_.damped);
    status.add("period ms p99", report_.period_p99_ms);
    status.add("period ms max", report_.period_max_ms);
  }

  // Latched on bridge_mode, and logged: every mode change and safety action leaves a record.
  void publishMode() {
    const BridgeStatus& st = core_->status();
    std_msgs::String m;
    m.data = std::string("mode: ") + modeName(st.mode) + (st.estop_latched ? " (e-stop latched)" : "") +
             (st.last_reason.empty() ? "" : "; last safety action: " + st.last_reason);
    if (st.mode == BridgeMode::Damping) {
      NODELET_WARN("%s", m.data.c_str());
    } else {
      NODELET_INFO("%s", m.data.c_str());
    }
    mode_pub_.publish(m);
    {
      std::lock_guard<std::mutex> lock(report_mutex_);
      report_.mode = m.data;
      report_.damping = st.mode == BridgeMode::Damping;
    }
    published_mode_ = st.mode;
    published_reason_time_ = st.last_reason_time;
  }

  // link sdk: reads the robot until its first state comes (StampOffset::observe), at most startup_timeout (wall).
  bool waitForRobot() {
    const bool got = waitFor([this] {
      state_ = robot_->read();
      return stamps_.observe(state_.time, hostNowNs());
    }, startup_timeout_);
    if (!got) {
      if (!ros::ok() || stop_) return false;
      NODELET_ERROR("no state from the robot within startup_timeout %.1f s (wall)", startup_timeout_);
      finish("error: no state from the robot");
      return false;
    }
    NODELET_INFO("robot's first state at tick %.6f s: stamps are its tick + %.9f s (ROS time, fixed for the run)",
                 state_.time, stamps_.offsetNs() * 1e-9);
    return true;
  }

  // link sdk: the wall clock's lead over the stamps of the newest state (drift since the anchor and the change
  // of transport delay), for the loop's log lines.
  std::string stampLag() const {
    if (sim_) return "";
    char buf[96];
    std::snprintf(buf, sizeof(buf), "; ROS time - stamp %.3f ms", stamps_.lagNs(state_.time, hostNowNs()) * 1e-6);
    return buf;
  }

  template <class Done>
  bool waitFor(Done done, double timeout) {
    const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout));
    while (ros::ok() && !stop_ && !done()) {
      if (Clock::now() >= deadline) return false;
      queue_.callAvailable(ros::WallDuration(kPollSlice));
    }
    return done();
  }

  // ROS time of the robot time `robot_s`: the sim's time itself (it is /clock), or the SDK state's tick plus the
  // offset fixed at the robot's first state (run() waits for it before the first publish).
  ros::Time stampOf(double robot_s) const {
    if (sim_) return ros::Time(robot_s);
    ros::Time t;
    t.fromNSec(static_cast<std::uint64_t>(stamps_.stampNs(robot_s)));
    return t;
  }

  // The host's clock for the SDK link's stamps: ROS time, which is the wall clock there (/use_sim_time false).
  static std::int64_t hostNowNs() { return static_cast<std::int64_t>(ros::Time::now().toNSec()); }

  void publishState() {
    auto imu = boost::make_shared<sensor_msgs::Imu>();
    auto joints = boost::make_shared<sensor_msgs::JointState>();
    auto feet = boost::make_shared<FootForces>();
    state_ = robot_->read();
    const ros::Time stamp = stampOf(state_.time);  // the state's own time (the SDK link: this read's tick)
    toMsgs(state_, frames_, imu.get(), joints.get(), feet.get());
    imu->header.stamp = joints->header.stamp = feet->header.stamp = stamp;
    if (sim_) {
      // Through the hand-off: every ROS process of the graph subscribes /clock over TCP (roscpp's locks).
      auto clock = boost::make_shared<rosgraph_msgs::Clock>();
      clock->clock = stamp;
      handoff_->push(clock_pub_, clock);
      const TruthMsgs truth = toTruthMsgs(sim_->groundTruth(), stamp, frames_);
      handoff_->push(truth_pub_, truth.odom);
      handoff_->push(object_pub_, truth.object);
      handoff_->push(contact_pub_, truth.contact);
      trace_.mark("hand off truth");
    }
    feet_pub_.publish(feet);
    joint_pub_.publish(joints);
    imu_pub_.publish(imu);
  }

  // The loop's own figures (ControlLoopStats: no plan here, so plan_age_p99_ms is 0 and stale_plan_ticks
  // counts the periods the gate damped for want of a command).
  void publishStats(long periods, long damped) {
    auto s = boost::make_shared<ControlLoopStats>();
    s->header.stamp = stampOf(robot_->time());
    s->ticks = periods;
    s->period_p99_ms = period_ms_.percentile(0.99);
    s->period_max_ms = period_ms_.max();
    s->stale_plan_ticks = damped;
    s->late_ticks = late_periods_;
    handoff_->push(stats_pub_, s);
    std::lock_guard<std::mutex> lock(report_mutex_);
    report_.periods = periods;
    report_.damped = damped;
    report_.period_p99_ms = s->period_p99_ms;
    report_.period_max_ms = s->period_max_ms;
  }

  void finish(const std::string& status) {
    std_msgs::String s;
    s.data = status;
    status_pub_.publish(s);
  }

  void run() {
    // The process' pages locked in RAM (no page fault inside a period), with the same switch as SCHED_FIFO;
    // before the start-up handshake: locking (and faulting in) the whole process took ~60 ms here, which in
    // between the first command and the first period made that command stale.
    std::string why;
    if (priority_ > 0 && !lockProcessMemory(&why)) {
      NODELET_WARN("bridge loop's process memory stays pageable (mlockall refused: %s)", why.c_str());
    }
    // link sdk: nothing is published before the robot's first state, which fixes the stamps' offset.
    if (!sim_ && !waitForRobot()) return;
    auto connected = [this] { return low_cmd_sub_.getNumPublishers() > 0 && (metrics_ready_ || !wait_for_metrics_); };
    if (!waitFor(connected, startup_timeout_)) {
      NODELET_ERROR("no controller connected within startup_timeout %.1f s (wall)", startup_timeout_);
      finish("error: no controller graph connected");
      return;
    }
    // The first state until the controller answers it (the sim holds still meanwhile).
    const Clock::time_point startup_deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(startup_timeout_));
    publishState();
    while (!waitFor([this] { return have_cmd_; }, resend_period_)) {
      if (!ros::ok() || stop_) return;
      if (Clock::now() >= startup_deadline) {
        NODELET_ERROR("no LowCmd for the first state within startup_timeout %.1f s (wall)", startup_timeout_);
        finish("error: no LowCmd for the first state");
        return;
      }
      publishState();
    }
    NODELET_INFO("controller up: %s link running at %.0f Hz of wall clock", link_.c_str(), 1.0 / period_);
    if (priority_ > 0 && !setRealtimePriority(priority_, &why)) {
      NODELET_WARN("bridge loop keeps normal scheduling (SCHED_FIFO %d refused: %s)", priority_, why.c_str());
    }


    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_));
    Clock::time_point next = Clock::now();
    Clock::time_point last = next;
    Clock::time_point report = next;
    long dropped = 0, damped = 0;
    was_walk_ = core_->mode() == BridgeMode::Walk;
    for (long k = 0; ros::ok() && !stop_; ++k) {
      trace_.begin();
      queue_.callAvailable(ros::WallDuration(0));
      trace_.mark("callbacks");
      const Clock::time_point now = Clock::now();
      if (k > 0) {
        const double period_ms = std::chrono::duration<double, std::milli>(now - last).count();
        period_ms_.add(period_ms);
        if (period_ms > kLatePeriodFactor * period_ * 1e3) ++late_periods_;
        wake_late_ms_.add(std::chrono::duration<double, std::milli>(now - next).count());
      }
      last = now;
      const LowCmd cmd = gate(received_, state_, safetyNow());
      if (core_->mode() != BridgeMode::Walk) ++damped;
      if (recordFault(cmd)) break;
      trace_.mark("gate");
      robot_->write(cmd);
      try {
        robot_->advance();
      } catch (const std::runtime_error& e) {
        NODELET_ERROR("robot link failed at t=%.3f: %s", robot_->time(), e.what());
        finish(std::string("error: ") + e.what());
        return;
      }
      trace_.mark("advance");
      publishState();
      trace_.mark("publish state");
      if ((k + 1) % kStatsEvery == 0) publishStats(k + 1, damped);
      trace_.mark("stats");
      if (ticks_ > 0 && k + 1 >= ticks_) break;
      if (now - report > std::chrono::seconds(static_cast<int>(kReportEvery))) {
        NODELET_INFO("bridge loop: %ld periods, p99 %.3f ms, max %.3f ms, %ld deadlines dropped, %ld ticks not in "
                     "walk; worst %s%s", k, period_ms_.percentile(0.99), period_ms_.max(), dropped, damped,
                     trace_.describeWorst().c_str(), stampLag().c_str());
        report = now;
      }
      trace_.mark("report");
      next += period;
      const Clock::time_point after = Clock::now();
      work_ms_.add(std::chrono::duration<double, std::milli>(after - now).count());
      if (after - next > kMaxCatchUpPeriods * period) {
        dropped += (after - next) / period;
        next = after;
      }
      sleepUntil(next);  // absolute deadline (clock_nanosleep TIMER_ABSTIME)
      trace_.woke(next);
    }
    NODELET_INFO("bridge loop done: period p99 %.3f ms, max %.3f ms over %ld periods (work p99 %.3f ms, max %.3f; "
                 "woken late p99 %.3f ms, max %.3f); %ld deadlines dropped, %ld ticks damped%s",
                 period_ms_.percentile(0.99), period_ms_.max(), static_cast<long>(period_ms_.count()),
                 work_ms_.percentile(0.99), work_ms_.max(), wake_late_ms_.percentile(0.99), wake_late_ms_.max(), dropped,
                 damped, stampLag().c_str());
    NODELET_INFO("bridge loop's worst %s; %ld messages spilled past a full hand-off ring%s",
                 trace_.describeWorst().c_str(), handoff_->spilled(),
                 handoff_->priorityRefused() ? " (its thread's SCHED_FIFO refused)" : "");
    handoff_->flush();  // every ground truth out before the status that ends the run
    if (fault_) {
      reportFault();
      return;
    }
    finish("finished");
  }

  // link sim with a scenario: the watchdogs' damping in walk (not the e-stop, not a requested mode) means the
  // controller was lost. Its damping is recorded (FaultHold::observe) until it has lasted fault_hold; true
  // then (the run ends). A real robot (link sdk) stays in damping until the user acts.
  bool recordFault(const LowCmd& cmd) {
    if (!sim_ || ticks_ == 0 || fault_hold_ <= 0.0) return false;
    const BridgeMode mode = core_->mode();
    if (!fault_ && was_walk_ && mode == BridgeMode::Damping && !core_->status().estop_latched) {
      fault_ = std::make_unique<FaultHold>(controller_.params, controller_.settings, terrain_, received_stamp_);
      fault_reason_ = core_->status().last_reason;
    }
    was_walk_ = mode == BridgeMode::Walk;
    if (!fault_) return false;
    fault_->observe(robot_->time(), cmd, state_, sim_->groundTruth());
    return fault_->summary().held_s >= fault_hold_ - 1e-9;
  }

  // After the loop (the parameter server's calls may block): the record for metrics_node, before the status
  // that makes it write metrics.json (as sim_node's holdSafely).
  void reportFault() {
    const FaultSummary& f = fault_->summary();
    ros::NodeHandle& nh = getNodeHandle();
    writeFaultRecord(nh, kFaultRecordParam, f, controller_.params.torque_limit);
    char status[400];
    std::snprintf(status, sizeof(status),
                  "error: controller lost: no LowCmd since t=%.3f; the bridge damped from t=%.3f (%s) for %.2f s",
                  f.t_last_command, f.t_safe, fault_reason_.c_str(), f.held_s);
    NODELET_ERROR("%s", status);
    finish(status);
  }

  static constexpr double kPollSlice = 0.001;  // s (wall) of one wait on the callback queue
  // Where the fault record goes for metrics_node (sim_node's key: metrics_node reads either).

  ControllerConfig controller_;
  Frames frames_;  // the robot's tf prefix applied (loadFrames)
  std::string link_;
  double startup_timeout_ = 0.0, resend_period_ = 0.0, period_ = 0.0;
  bool wait_for_metrics_ = false;
  int priority_ = 0;
  double fault_hold_ = 0.0;  // s of robot time a lost controller's damping is recorded before the run ends
  TerrainSpec terrain_;      // link sim: the scenario's (the fault record's trunk height above it)
  std::unique_ptr<FaultHold> fault_;
  std::string fault_reason_;
  bool was_walk_ = false;
  long late_periods_ = 0;  // the loop thread's own: periods over kLatePeriodFactor periods
  long ticks_ = 0;  // with a scenario: its duration in periods; else 0 (run until shut down)
  std::unique_ptr<MujocoSim> sim_;
#ifdef ADAPTIVE_LOCOMANIP_HAVE_UNITREE_SDK
  std::unique_ptr<UnitreeSdkLink> sdk_;
#endif
  RobotIo* robot_ = nullptr;
  std::unique_ptr<BridgeCore> core_;
  BridgeMode published_mode_ = BridgeMode::Passive;
  double published_reason_time_ = -1.0;
  ros::Publisher imu_pub_, joint_pub_, feet_pub_, truth_pub_, object_pub_, contact_pub_, status_pub_, stats_pub_,
      mode_pub_, clock_pub_;
  StampOffset stamps_;  // link sdk: the robot's tick -> ROS time (the loop thread's, after init)
  ros::NodeHandle cb_nh_;
  ros::CallbackQueue queue_;
  ros::Subscriber low_cmd_sub_, metrics_ready_sub_, estop_sub_;
  ros::ServiceServer mode_srv_;
  // The loop thread's own (its callback queue runs on it).
  LowCmd received_;
  double received_at_ = -1e9;
  double received_stamp_ = 0.0;  // s, robot time of the state the newest LowCmd answered
  bool have_cmd_ = false;
  bool metrics_ready_ = false;
  LowState state_;
  LogHistogram period_ms_{kHistogramMinMs, kHistogramMaxMs, kHistogramResolution};
  LogHistogram work_ms_{kHistogramMinMs, kHistogramMaxMs, kHistogramResolution};       // one period's work, before the sleep
  LogHistogram wake_late_ms_{kHistogramMinMs, kHistogramMaxMs, kHistogramResolution};  // wake-up after the deadline
  PeriodTrace trace_;  // where the worst period went
  std::atomic<bool> stop_{false};
  // Handed from the loop thread to the diagnostics (the nodelet's own queue).
  struct Report {
    std::string mode = "starting";
    bool damping = false;
    long periods = 0, damped = 0;
    double period_p99_ms = 0.0, period_max_ms = 0.0;
  };
  std::mutex report_mutex_;
  Report report_;  // guarded by report_mutex_
  std::unique_ptr<NodeDiagnostics> diagnostics_;
  std::unique_ptr<HandOffPublisher> handoff_;  // after the publishers it uses: destroyed before them
  std::thread worker_;
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::UnitreeBridgeNodelet, nodelet::Nodelet)
