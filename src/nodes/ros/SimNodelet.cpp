// sim_node: MuJoCo in lockstep with the controller graph. Publishes the low-level state of tick k (imu,
// joint_state, foot_forces), ground truth, the object pose and /clock, all stamped t_k, and steps only
// when the LowCmd stamped t_k has arrived. Also publishes the scenario's piecewise-constant command on
// cmd_vel (waiting for the gait node's echo, so a command change reaches tick k deterministically).
#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include <geometry_msgs/PoseStamped.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/callback_queue.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/control/GaitStage.h"
#include "adaptive_locomanip/ros/Conversions.h"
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
    for (std::size_t i = 0; i < sc.command.size(); ++i) {
      try {
        GaitStage::validateCommand(config_.settings.safety, sc.command[i].cmd);
      } catch (const ConfigError& e) {
        throw ParamError(sc.path + ": command[" + std::to_string(i) + "]: " + e.what());
      }
    }
    const SimSettings sim_settings = loadSimSettings(pnh, config_);
    sim_ = std::make_unique<MujocoSim>(sc.robot_model, sc.terrain, sc.object, config_.params, sim_settings);
    sim_->reset();
    robot_ = sim_.get();
    nh.setParam("graph/robot_mass_sim_kg", sim_->totalRobotMass());
    nh.deleteParam(kFaultParam);  // a previous run's, on the same master

    imu_pub_ = nh.advertise<sensor_msgs::Imu>(topic(pnh, "imu"), kQueueSize);
    joint_pub_ = nh.advertise<sensor_msgs::JointState>(topic(pnh, "joint_state"), kQueueSize);
    feet_pub_ = nh.advertise<FootForces>(topic(pnh, "foot_forces"), kQueueSize);
    truth_pub_ = nh.advertise<nav_msgs::Odometry>(topic(pnh, "ground_truth"), kQueueSize);
    object_pub_ = nh.advertise<geometry_msgs::PoseStamped>(topic(pnh, "object_pose"), kQueueSize);
    contact_pub_ = nh.advertise<ObjectContact>(topic(pnh, "object_contact"), kQueueSize);
    cmd_vel_pub_ = nh.advertise<geometry_msgs::Twist>(topic(pnh, "cmd_vel"), kQueueSize);
    status_pub_ = nh.advertise<std_msgs::String>(topic(pnh, "sim_status"), 1, true);
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", kQueueSize);

    // The lockstep loop runs on its own thread and waits on its own callback queue.
    cb_nh_ = nh;
    cb_nh_.setCallbackQueue(&queue_);
    diagnostics_ = std::make_unique<NodeDiagnostics>(nh, pnh, getName(), topic(pnh, "low_cmd"), 1.0 / config_.settings.dt);
    diagnostics_->updater().add("simulation", this, &SimNodelet::reportRun);
    low_cmd_sub_ = subscribe<LowCmdStamped>(cb_nh_, topic(pnh, "low_cmd"),
                                                        [this](const LowCmdStampedConstPtr& m) {
                                                          diagnostics_->tickInput();
                                                          if (m->header.stamp == expected_) {
                                                            received_ = fromMsg(*m);
                                                            have_cmd_ = true;
                                                          }
                                                        });
    ack_sub_ = subscribe<geometry_msgs::Twist>(cb_nh_, topic(pnh, "cmd_vel_ack"),
                                               [this](const geometry_msgs::TwistConstPtr& m) {
                                                 ack_ = *m;
                                                 have_ack_ = true;
                                               });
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
  bool sendCommand(const VelocityCommand& cmd) {
    const geometry_msgs::Twist twist = toTwist(cmd);
    auto acked = [&] {
      return have_ack_ && ack_.linear.x == twist.linear.x && ack_.linear.y == twist.linear.y && ack_.angular.z == twist.angular.z;
    };
    have_ack_ = false;
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(startup_timeout_);
    while (ros::ok() && !stop_ && ros::WallTime::now() < deadline) {
      cmd_vel_pub_.publish(twist);
      if (waitFor(acked, resend_period_)) return true;
    }
    return false;
  }

  void publishState(const ros::Time& stamp) {
    // Shared pointers: zero-copy to the nodelets in the same manager.
    auto clock = boost::make_shared<rosgraph_msgs::Clock>();
    clock->clock = stamp;
    clock_pub_.publish(clock);
    const TruthMsgs truth = toTruthMsgs(sim_->groundTruth(), stamp, frames_);
    truth_pub_.publish(truth.odom);
    object_pub_.publish(truth.object);
    contact_pub_.publish(truth.contact);
    auto imu = boost::make_shared<sensor_msgs::Imu>();
    auto joints = boost::make_shared<sensor_msgs::JointState>();
    auto feet = boost::make_shared<FootForces>();
    toMsgs(robot_->read(), frames_, imu.get(), joints.get(), feet.get());
    imu->header.stamp = joints->header.stamp = feet->header.stamp = stamp;
    feet_pub_.publish(feet);
    joint_pub_.publish(joints);
    imu_pub_.publish(imu);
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
      return low_cmd_sub_.getNumPublishers() > 0 && cmd_vel_pub_.getNumSubscribers() > 0 &&
             (metrics_ready_ || !wait_for_metrics_);
    };
    if (!waitFor(connected, startup_timeout_)) {
      NODELET_ERROR("no controller graph connected within startup_timeout %.1f s (wall)", startup_timeout_);
      finish("error: no controller graph connected");
      return;
    }
    const Scenario& sc = config_.scenario;
    const double dt = config_.settings.dt;
    const long ticks = std::lround(sc.duration / dt);
    VelocityCommand current{};
    bool have_current = false;
    ros::WallTime wall_start;
    for (long k = 0; ros::ok() && !stop_; ++k) {
      const ros::Time stamp(sim_->time());
      if (k < ticks) {
        const VelocityCommand c = sc.commandAt(k * dt);
        if (!have_current || c.vx != current.vx || c.vy != current.vy || c.yaw_rate != current.yaw_rate) {
          if (!sendCommand(c)) {
            NODELET_ERROR("gait node did not echo cmd_vel within startup_timeout %.1f s (wall)", startup_timeout_);
            finish("error: cmd_vel not acknowledged");
            return;
          }
          current = c;
          have_current = true;
        }
      }
      expected_ = stamp;
      have_cmd_ = false;
      sim_time_ = stamp.toSec();
      publishState(stamp);
      if (k == ticks) break;  // the last state closes the metrics; the metrics node ends the graph
      bool got = false;
      if (k == 0) {
        // Until every link of the graph is up, the first state may be lost somewhere: re-send it.
        const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(startup_timeout_);
        while (!(got = waitFor([this] { return have_cmd_; }, resend_period_)) && ros::ok() && !stop_ &&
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
        got = waitFor([this] { return have_cmd_; }, command_timeout_);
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
      robot_->write(received_);
      last_command_t_ = stamp.toSec();
      try {
        robot_->advance();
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
  // params under kFaultParam and the run ends with an error naming the missing LowCmd.
  void holdSafely(double t, long k, const ros::WallTime& wall_start) {
    const double dt = config_.settings.dt;
    FaultHold hold(config_.params, config_.settings, config_.scenario.terrain, last_command_t_);
    const long steps = std::max(1L, std::lround(fault_hold_ / dt));
    for (long j = 0; j < steps && ros::ok() && !stop_; ++j) {
      robot_->write(hold.command(sim_->time(), robot_->read(), sim_->groundTruth()));
      try {
        robot_->advance();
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
    const FaultSummary& f = hold.summary();
    ros::NodeHandle& nh = getNodeHandle();
    nh.setParam(std::string(kFaultParam) + "/t_last_command", f.t_last_command);
    nh.setParam(std::string(kFaultParam) + "/t_safe", f.t_safe);
    nh.setParam(std::string(kFaultParam) + "/held_s", f.held_s);
    nh.setParam(std::string(kFaultParam) + "/trunk_height_min_m", f.trunk_height_min);
    nh.setParam(std::string(kFaultParam) + "/tilt_max_rad", f.tilt_max);
    nh.setParam(std::string(kFaultParam) + "/tau_command_max_nm", f.tau_command_max);
    nh.setParam(std::string(kFaultParam) + "/tau_limit_nm", config_.params.torque_limit);
    nh.setParam(std::string(kFaultParam) + "/fell", f.fell);
    NODELET_ERROR("safe stand from t=%.3f (last controller command t=%.3f) for %.3f s: trunk height min %.3f m, "
                  "tilt max %.3f rad, |tau| asked max %.1f N m (limit %.1f)%s", f.t_safe, f.t_last_command, f.held_s,
                  f.trunk_height_min, f.tilt_max, f.tau_command_max, config_.params.torque_limit,
                  f.fell ? ", fell" : "");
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
  static constexpr const char* kFaultParam = "graph/sim_fault";

  GraphConfig config_;
  Frames frames_;  // the robot's tf prefix applied (loadFrames)
  double real_time_factor_ = 0.0, command_timeout_ = 0.0, startup_timeout_ = 0.0, resend_period_ = 0.0;
  double spin_wait_ = 0.0, fault_hold_ = 0.0;
  double last_command_t_ = 0.0;  // s, sim time of the last step driven by the controller's command
  std::unique_ptr<MujocoSim> sim_;
  RobotIo* robot_ = nullptr;  // the sim as the controllers' side sees it (state, command, one step)
  ros::Publisher imu_pub_, joint_pub_, feet_pub_, truth_pub_, object_pub_, contact_pub_, cmd_vel_pub_, status_pub_, clock_pub_;
  ros::NodeHandle cb_nh_;
  ros::CallbackQueue queue_;
  ros::Subscriber low_cmd_sub_, ack_sub_, metrics_ready_sub_;
  bool wait_for_metrics_ = true;
  bool metrics_ready_ = false;
  ros::Time expected_;
  bool have_cmd_ = false;
  LowCmd received_;
  geometry_msgs::Twist ack_;
  bool have_ack_ = false;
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
