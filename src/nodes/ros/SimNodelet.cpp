// sim_node: MuJoCo in lockstep with the controller graph. Publishes the low-level state of tick k (imu,
// joint_state, foot_forces), ground truth, the object pose and /clock, all stamped t_k, and steps only
// when the LowCmd stamped t_k has arrived. Also publishes the scenario's piecewise-constant command on
// cmd_vel (waiting for the gait node's echo, so a command change reaches tick k deterministically).
// Several robots (~robot_graphs true, the scenario's `robots:`; launch/robots.launch): the one scene, each
// robot's topics under <name>/ (its controller graph's namespace) and frames prefixed <name>/, its own
// command list on <name>/cmd_vel; the scene steps once every robot's LowCmd stamped t_k is in.
#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/callback_queue.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/control/GaitStage.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/FaultRecord.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/NodeDiagnostics.h"
#include "adaptive_locomanip/scenario/FaultHold.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

namespace adaptive_locomanip {
namespace ros_nodes {

class SimNodelet : public GraphNodelet {
 public:
  ~SimNodelet() override {
    stop_ = true;
    if (worker_.joinable()) worker_.join();
  }

 private:
  // One robot's side of the sim: its topics (under prefix), the LowCmd of the tick, its command.
  struct Link {
    std::string prefix;  // "" (one robot, at the root) or "<name>/"
    Frames frames;
    ros::Publisher imu_pub, joint_pub, feet_pub, truth_pub, object_pub, contact_pub, cmd_vel_pub;
    ros::Subscriber low_cmd_sub, ack_sub;
    bool have_cmd = false;
    LowCmd received;
    geometry_msgs::Twist ack;
    bool have_ack = false;
    VelocityCommand current{};
    bool have_current = false;
  };

  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = loadGraphConfig(pnh);
    frames_ = loadFrames(pnh);
    real_time_factor_ = requireDouble(pnh, "real_time_factor", 0.0, 1000.0);
    command_timeout_ = requireDouble(pnh, "command_timeout", 1e-3, 3600.0);
    startup_timeout_ = requireDouble(pnh, "startup_timeout", 1e-3, 3600.0);
    resend_period_ = requireDouble(pnh, "resend_period", 1e-3, 60.0);
    spin_wait_ = requireDouble(pnh, "spin_wait", 0.0, 0.01);
    fault_hold_ = requireDouble(pnh, "fault_hold", 0.0, 60.0);
    if (!pnh.getParam("wait_for_metrics", wait_for_metrics_)) {
      throw ParamError("param " + pnh.resolveName("wait_for_metrics") + ": missing or not a bool");
    }
    const Scenario& sc = config_.scenario;
    for (const auto& w : sc.warnings) NODELET_WARN("%s: warning: %s", sc.path.c_str(), w.c_str());
    const bool robot_graphs = requireBool(pnh, "robot_graphs");
    std::string names;  // the scenario's robots, as robots.launch's `robots` arg lists them
    for (const ScenarioRobot& r : sc.robots) names += (names.empty() ? "" : " ") + r.placement.name;
    if (sc.robots_given && !robot_graphs) {
      throw ParamError(sc.path + ": robots: runs one graph per robot, give its robots: roslaunch adaptive_locomanip "
                       "scenario.launch (or robots.launch) scenario:=" + sc.path + " robots:=\"" + names + "\"");
    }
    if (robot_graphs && !sc.robots_given) {
      throw ParamError(sc.path + ": no robots: list, but " + pnh.resolveName("robot_graphs") +
                       " is true (robots.launch): use scenario.launch");
    }
    if (robot_graphs && requireString(pnh, "robots") != names) {
      throw ParamError("param " + pnh.resolveName("robots") + ": \"" + requireString(pnh, "robots") +
                       "\" are not the robots of " + sc.path + ": robots:=\"" + names + "\"");
    }
    for (std::size_t r = 0; r < sc.robots.size(); ++r) {
      for (std::size_t i = 0; i < sc.robotCommand(r).size(); ++i) {
        try {
          GaitStage::validateCommand(config_.settings.safety, sc.robotCommand(r)[i].cmd);
        } catch (const ConfigError& e) {
          // The runner's field names: a robot's own list, else the scenario's `command`.
          const std::string list = sc.robots[r].own_command ? "robots[" + std::to_string(r) + "].command" : "command";
          throw ParamError(sc.path + ": " + list + "[" + std::to_string(i) + "]: " + e.what());
        }
      }
    }
    const SimSettings sim_settings = loadSimSettings(pnh, config_);
    if (robot_graphs) {
      sim_ = std::make_unique<MujocoSim>(sc.robot_model, sc.terrain, sc.object, config_.params, sim_settings,
                                         sc.placements());
    } else {
      sim_ = std::make_unique<MujocoSim>(sc.robot_model, sc.terrain, sc.object, config_.params, sim_settings);
    }
    sim_->reset();
    nh.deleteParam(kFaultRecordParam);  // a previous run's, on the same master

    status_pub_ = nh.advertise<std_msgs::String>(topic(pnh, "sim_status"), 1, true);
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", kQueueSize);
    // The lockstep loop runs on its own thread and waits on its own callback queue.
    cb_nh_ = nh;
    cb_nh_.setCallbackQueue(&queue_);
    diagnostics_ = std::make_unique<NodeDiagnostics>(nh, pnh, getName(), topic(pnh, "low_cmd"), 1.0 / config_.settings.dt);
    diagnostics_->updater().add("simulation", this, &SimNodelet::reportRun);
    for (int r = 0; r < sim_->robotCount(); ++r) {
      links_.push_back(std::make_unique<Link>());
      Link& l = *links_.back();
      // At the root (one robot): the names of topics.yaml and the frames of loadFrames; else the robot's.
      l.prefix = robot_graphs ? sc.robots[r].placement.name + "/" : "";
      l.frames = robot_graphs ? Frames::withPrefix(sc.robots[r].placement.name) : frames_;
      nh.deleteParam(l.prefix + kFaultRecordParam);
      nh.setParam(l.prefix + "graph/robot_mass_sim_kg", sim_->totalRobotMass(r));
      l.imu_pub = nh.advertise<sensor_msgs::Imu>(l.prefix + topic(pnh, "imu"), kQueueSize);
      l.joint_pub = nh.advertise<sensor_msgs::JointState>(l.prefix + topic(pnh, "joint_state"), kQueueSize);
      l.feet_pub = nh.advertise<FootForces>(l.prefix + topic(pnh, "foot_forces"), kQueueSize);
      l.truth_pub = nh.advertise<nav_msgs::Odometry>(l.prefix + topic(pnh, "ground_truth"), kQueueSize);
      l.object_pub = nh.advertise<geometry_msgs::PoseStamped>(l.prefix + topic(pnh, "object_pose"), kQueueSize);
      l.contact_pub = nh.advertise<ObjectContact>(l.prefix + topic(pnh, "object_contact"), kQueueSize);
      l.cmd_vel_pub = nh.advertise<geometry_msgs::Twist>(l.prefix + topic(pnh, "cmd_vel"), kQueueSize);
      Link* lp = &l;
      l.low_cmd_sub = subscribe<LowCmdStamped>(cb_nh_, l.prefix + topic(pnh, "low_cmd"),
                                               [this, lp](const LowCmdStampedConstPtr& m) {
                                                 if (lp == links_.front().get()) diagnostics_->tickInput();
                                                 if (m->header.stamp == expected_) {
                                                   lp->received = fromMsg(*m);
                                                   lp->have_cmd = true;
                                                 }
                                               });
      l.ack_sub = subscribe<geometry_msgs::Twist>(cb_nh_, l.prefix + topic(pnh, "cmd_vel_ack"),
                                                  [lp](const geometry_msgs::TwistConstPtr& m) {
                                                    lp->ack = *m;
                                                    lp->have_ack = true;
                                                  });
    }
    metrics_ready_sub_ = subscribe<std_msgs::Empty>(cb_nh_, topic(pnh, "metrics_ready"),
                                                    [this](const std_msgs::EmptyConstPtr&) { metrics_ready_ = true; });
    worker_ = std::thread([this] { run(); });
  }

  // The lockstep loop's state (written by its thread): running, finished, or the error that ended it.
  void reportRun(diagnostic_updater::DiagnosticStatusWrapper& status) {
    std::string run_status;
    {
      std::lock_guard<std::mutex> lock(run_status_mutex_);
      run_status = run_status_;
    }
    const bool error = run_status.rfind("error", 0) == 0;
    status.summary(error ? diagnostic_msgs::DiagnosticStatus::ERROR : diagnostic_msgs::DiagnosticStatus::OK, run_status);
    status.add("sim time (s)", sim_time_.load());
    status.add("scenario", config_.scenario.name);
  }

  template <class Done>
  bool waitFor(Done done, double timeout) {
    const ros::WallTime start = ros::WallTime::now();
    const ros::WallTime deadline = start + ros::WallDuration(timeout);
    // Poll first: the answer to a tick usually comes within spin_wait, and waking a sleeping thread
    // costs more than that on an idle core.
    const ros::WallTime spin_until = start + ros::WallDuration(std::min(spin_wait_, timeout));
    while (ros::ok() && !stop_ && !done() && ros::WallTime::now() < spin_until) {
      queue_.callAvailable(ros::WallDuration(0));
    }
    // A slice that took far longer than asked means this process did not run (stopped by SIGSTOP, or
    // starved): that time is not the controller's, and the deadline moves by it.
    ros::WallTime deadline_moved = deadline;
    while (ros::ok() && !stop_ && !done()) {
      const ros::WallTime before = ros::WallTime::now();
      const double left = (deadline_moved - before).toSec();
      if (left <= 0.0) return false;
      queue_.callAvailable(ros::WallDuration(std::min(left, kPollSlice)));
      const ros::WallDuration took = ros::WallTime::now() - before;
      if (took.toSec() > kNotRunning) deadline_moved += took;
    }
    return done();
  }

  // Publishes the command and waits for the gait node's echo (re-sending while the graph connects).
  bool sendCommand(Link& l, const VelocityCommand& cmd) {
    const geometry_msgs::Twist twist = toTwist(cmd);
    auto acked = [&] {
      return l.have_ack && l.ack.linear.x == twist.linear.x && l.ack.linear.y == twist.linear.y &&
             l.ack.angular.z == twist.angular.z;
    };
    l.have_ack = false;
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(startup_timeout_);
    while (ros::ok() && !stop_ && ros::WallTime::now() < deadline) {
      l.cmd_vel_pub.publish(twist);
      if (waitFor(acked, resend_period_)) return true;
    }
    return false;
  }

  void publishState(const ros::Time& stamp) {
    // Shared pointers: zero-copy to the nodelets in the same manager.
    auto clock = boost::make_shared<rosgraph_msgs::Clock>();
    clock->clock = stamp;
    clock_pub_.publish(clock);
    for (std::size_t r = 0; r < links_.size(); ++r) {
      Link& l = *links_[r];
      const TruthMsgs truth = toTruthMsgs(sim_->groundTruth(static_cast<int>(r)), stamp, l.frames);
      l.truth_pub.publish(truth.odom);
      l.object_pub.publish(truth.object);
      l.contact_pub.publish(truth.contact);
      auto imu = boost::make_shared<sensor_msgs::Imu>();
      auto joints = boost::make_shared<sensor_msgs::JointState>();
      auto feet = boost::make_shared<FootForces>();
      toMsgs(sim_->read(static_cast<int>(r)), l.frames, imu.get(), joints.get(), feet.get());
      imu->header.stamp = joints->header.stamp = feet->header.stamp = stamp;
      l.feet_pub.publish(feet);
      l.joint_pub.publish(joints);
      l.imu_pub.publish(imu);
    }
  }

  bool allCommands() const {
    for (const auto& l : links_) {
      if (!l->have_cmd) return false;
    }
    return true;
  }

  void finish(const std::string& status) {
    {
      std::lock_guard<std::mutex> lock(run_status_mutex_);
      run_status_ = status;
    }
    std_msgs::String s;
    s.data = status;
    status_pub_.publish(s);
  }

  void run() {
    auto connected = [this] {
      for (const auto& l : links_) {
        if (l->low_cmd_sub.getNumPublishers() == 0 || l->cmd_vel_pub.getNumSubscribers() == 0) return false;
      }
      return metrics_ready_ || !wait_for_metrics_;
    };
    if (!waitFor(connected, startup_timeout_)) {
      NODELET_ERROR("no controller graph connected within startup_timeout %.1f s (wall)", startup_timeout_);
      finish("error: no controller graph connected");
      return;
    }
    const Scenario& sc = config_.scenario;
    const double dt = config_.settings.dt;
    const long ticks = std::lround(sc.duration / dt);
    ros::WallTime wall_start;
    for (long k = 0; ros::ok() && !stop_; ++k) {
      const ros::Time stamp(sim_->time());
      for (std::size_t r = 0; r < links_.size() && k < ticks; ++r) {
        Link& l = *links_[r];
        const VelocityCommand c = sc.commandAt(k * dt, r);
        if (!l.have_current || c.vx != l.current.vx || c.vy != l.current.vy || c.yaw_rate != l.current.yaw_rate) {
          if (!sendCommand(l, c)) {
            NODELET_ERROR("gait node of %s did not echo cmd_vel within startup_timeout %.1f s (wall)",
                          l.prefix.empty() ? "the robot" : l.prefix.c_str(), startup_timeout_);
            finish("error: cmd_vel not acknowledged");
            return;
          }
          l.current = c;
          l.have_current = true;
        }
      }
      expected_ = stamp;
      for (auto& l : links_) l->have_cmd = false;
      sim_time_ = stamp.toSec();
      publishState(stamp);
      if (k == ticks) break;  // the last state closes the metrics; the metrics node ends the graph
      bool got = false;
      if (k == 0) {
        // Until every link of the graph is up, the first state may be lost somewhere: re-send it.
        const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(startup_timeout_);
        while (!(got = waitFor([this] { return allCommands(); }, resend_period_)) && ros::ok() && !stop_ &&
               ros::WallTime::now() < deadline) {
          publishState(stamp);
        }
        if (!got) {
          NODELET_ERROR("no LowCmd for the first state within startup_timeout %.1f s (wall)", startup_timeout_);
          finish("error: no LowCmd for the first state");
          return;
        }
        wall_start = ros::WallTime::now();
        {
          std::lock_guard<std::mutex> lock(run_status_mutex_);
          run_status_ = "running";
        }
      } else {
        got = waitFor([this] { return allCommands(); }, command_timeout_);
      }
      if (!ros::ok() || stop_) return;
      if (!got) {
        // The controller is stalled or gone: the safe stand from this step on for fault_hold of sim time,
        // then the run ends (what would follow is no longer the lockstep result).
        NODELET_ERROR("no LowCmd for t=%.3f within command_timeout %.3f s (wall): safe stand for %.3f s, then the "
                      "run ends", stamp.toSec(), command_timeout_, fault_hold_);
        holdSafely(stamp.toSec(), k, wall_start);
        return;
      }
      for (std::size_t r = 0; r < links_.size(); ++r) sim_->write(static_cast<int>(r), links_[r]->received);
      last_command_t_ = stamp.toSec();
      try {
        sim_->step();
      } catch (const std::runtime_error& e) {
        NODELET_ERROR("simulation failed at t=%.3f: %s", stamp.toSec(), e.what());
        finish(std::string("error: ") + e.what());
        return;
      }
      if (real_time_factor_ > 0.0) {
        const ros::WallTime due = wall_start + ros::WallDuration((k + 1) * dt / real_time_factor_);
        const ros::WallDuration wait = due - ros::WallTime::now();
        if (wait > ros::WallDuration(0)) wait.sleep();
      }
    }
    finish("finished");
  }

  // The robot held by FaultHold (the joint-PD stand, damping once fallen) from tick k at sim time t for
  // fault_hold, states published as before (metrics and rviz see the hold); then the record goes to the
  // params under kFaultRecordParam and the run ends with an error naming the missing LowCmd.
  void holdSafely(double t, long k, const ros::WallTime& wall_start) {
    const double dt = config_.settings.dt;
    // Every robot is held (one whose controller still answers too: the lockstep run is over for all).
    std::vector<FaultHold> holds;
    for (std::size_t r = 0; r < links_.size(); ++r) {
      holds.emplace_back(config_.params, config_.settings, config_.scenario.terrain, last_command_t_);
    }
    const long steps = std::max(1L, std::lround(fault_hold_ / dt));
    for (long j = 0; j < steps && ros::ok() && !stop_; ++j) {
      for (std::size_t r = 0; r < links_.size(); ++r) {
        const int id = static_cast<int>(r);
        sim_->write(id, holds[r].command(sim_->time(), sim_->read(id), sim_->groundTruth(id)));
      }
      try {
        sim_->step();
      } catch (const std::runtime_error& e) {
        NODELET_ERROR("simulation failed at t=%.3f during the safe stand: %s", sim_->time(), e.what());
        break;
      }
      publishState(ros::Time(sim_->time()));
      if (real_time_factor_ > 0.0) {
        const ros::WallTime due = wall_start + ros::WallDuration((k + j + 1) * dt / real_time_factor_);
        const ros::WallDuration wait = due - ros::WallTime::now();
        if (wait > ros::WallDuration(0)) wait.sleep();
      }
    }
    ros::NodeHandle& nh = getNodeHandle();
    for (std::size_t r = 0; r < links_.size(); ++r) {
      const FaultSummary& f = holds[r].summary();
      writeFaultRecord(nh, links_[r]->prefix + kFaultRecordParam, f, config_.params.torque_limit);
      NODELET_ERROR("%ssafe stand from t=%.3f (last controller command t=%.3f) for %.3f s: trunk height min %.3f m, "
                    "tilt max %.3f rad, |tau| asked max %.1f N m (limit %.1f)%s", links_[r]->prefix.c_str(), f.t_safe,
                    f.t_last_command, f.held_s, f.trunk_height_min, f.tilt_max, f.tau_command_max,
                    config_.params.torque_limit, f.fell ? ", fell" : "");
    }
    const FaultSummary& f = holds.front().summary();
    char status[200];
    std::snprintf(status, sizeof(status),
                  "error: no LowCmd for t=%.3f within command_timeout %.3f s (controller lost): safe stand %.3f s", t,
                  command_timeout_, f.held_s);
    finish(status);
  }

  static constexpr double kPollSlice = 0.01;  // s (wall) of one wait on the callback queue
  // s (wall): one wait of kPollSlice that took longer than this means the process did not run meanwhile.
  static constexpr double kNotRunning = 0.25;
  // Where the safe stand's record goes for metrics_node (as graph/robot_mass_sim_kg: set before the status).

  GraphConfig config_;
  Frames frames_;  // the robot's tf prefix applied (loadFrames)
  double real_time_factor_ = 0.0, command_timeout_ = 0.0, startup_timeout_ = 0.0, resend_period_ = 0.0;
  double spin_wait_ = 0.0, fault_hold_ = 0.0;
  double last_command_t_ = 0.0;  // s, sim time of the last step driven by the controller's command
  std::unique_ptr<MujocoSim> sim_;
  ros::Publisher status_pub_, clock_pub_;
  ros::NodeHandle cb_nh_;
  ros::CallbackQueue queue_;
  // After queue_ (destroyed before it): its subscribers are on queue_ (cb_nh_).
  std::vector<std::unique_ptr<Link>> links_;  // robot r's at r (pointers: its callbacks hold it)
  ros::Subscriber metrics_ready_sub_;
  bool wait_for_metrics_ = true;
  bool metrics_ready_ = false;
  ros::Time expected_;
  std::atomic<bool> stop_{false};
  std::mutex run_status_mutex_;
  std::string run_status_ = "connecting";  // guarded by run_status_mutex_
  std::atomic<double> sim_time_{0.0};
  std::unique_ptr<NodeDiagnostics> diagnostics_;
  std::thread worker_;
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::SimNodelet, nodelet::Nodelet)
