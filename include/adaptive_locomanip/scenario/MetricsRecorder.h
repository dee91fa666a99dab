#pragma once
// Accumulates one run's ground truth, estimate and desired trajectory, and computes metrics.json
// (CONTRACT.md): tracking along the commanded direction (along the slope on a slope) with a 0.5 s
// moving mean of the forward velocity, position error, estimator error, fall detection.
// Every figure is a streaming computation (running sums, a fixed ring for the moving mean, EventMetrics'
// per-event state): memory is fixed at construction and record() does not allocate (test_metrics_streaming).
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/scenario/EventMetrics.h"
#include "adaptive_locomanip/scenario/ScenarioTypes.h"

namespace adaptive_locomanip {

struct Metrics {
  std::string scenario, controller;
  bool completed = false;
  bool fell = false;
  double fell_time = -1.0;
  double sim_time_s = 0.0, wall_time_s = 0.0, realtime_factor = 0.0;
  double vx_des = 0.0, vx_rmse = 0.0, vx_mean = 0.0, pos_err_rmse = 0.0, est_vx_rmse = 0.0;
  double lateral_vel_rmse = 0.0;  // velocity across the commanded direction (moving mean), m/s
  double yaw_rate_rmse = 0.0;     // yaw rate (0.5 s moving mean) against the command, rad/s
  double window_start = 0.0, window_end = 0.0;
  double object_displacement_m = 0.0;
  bool has_object = false;
  // Share of the window's ticks with the object in play (not taken away by a `remove` event, until the next
  // `place_ahead`) during which the trunk's geoms touch it; the whole window when it is never removed.
  double object_contact_fraction = 0.0;
  // Mean force the robot exerts on the object along the commanded direction over the window, N (the
  // simulator's contacts, measured by the in-process runner only). Not in metrics.json: the runner and the
  // graph write the same keys (rostest push_graph compares them).
  bool has_push_force = false;
  double object_push_force_n = 0.0;
  double mass_hat_final = 0.0;
  std::vector<double> theta_hat_final;
  std::vector<EventMetric> events;  // velocity dip and recovery per scenario event (EventMetrics.h)
  int mpc_solves = 0, mpc_failures = 0;
  double mpc_solve_ms_p50 = 0.0, mpc_solve_ms_p99 = 0.0, mpc_solve_ms_max = 0.0, mpc_iters_mean = 0.0;
  double robot_mass_sim_kg = 0.0;
  std::string error;  // why the run did not complete, if it did not
  // Further figures of one kind of run (real time: control_period_p99_ms ...), written after the others.
  std::vector<std::pair<std::string, double>> extra;
  std::string robot;            // the robot's name (the key of its entry under "robots")
  // With `robots:` in the scenario: every robot's metrics (the first one's are also the top level's);
  // toJson writes them as "robots": {name: {...same keys...}}.
  std::vector<Metrics> robots;

  std::string toJson() const;

 private:
  void writeJson(std::ostream& os, const std::string& indent) const;
};

// Linear-interpolated p-quantile (p in [0, 1]) of the values; 0 for none.
double percentile(std::vector<double> values, double p);

struct MetricsSample {
  double t = 0.0;
  GroundTruth truth;
  BodyState estimate;
  Vec3 desired_pos = Vec3::Zero();  // world, z = trunk height target above flat ground (unused)
  double desired_yaw = 0.0;
  VelocityCommand command;          // the user's command, heading frame
};

class MetricsRecorder {
 public:
  // object: its events (and whether it slides with the ground's friction) become `events` entries.
  MetricsRecorder(const TerrainSpec& terrain, double window_start, double window_end, double dt,
                  const ObjectSpec& object = ObjectSpec());
  void record(const MetricsSample& s);
  // Fills the tracking / estimation / fall fields of `m`.
  void finish(Metrics* m) const;
  // Terrain changes beyond EventMetrics::kMaxTerrainEvents (not in `events`; finish() adds the count to
  // `extra` as events_dropped when there were any).
  long droppedEvents() const { return events_.droppedEvents(); }
  double forwardVelocityMean() const { return fwd_mean_; }

  // Along-ground unit vector of the commanded direction at (x, y): the heading-frame x axis when the
  // command has no vy (so backwards walking keeps a negative speed), the y axis when it has no vx,
  // else the direction of (vx, vy). *speed gets the commanded speed along it.
  Vec3 forwardDirection(double yaw, const VelocityCommand& cmd, double x, double y, double* speed) const;
  // True when the trunk is below 0.15 m above the ground under it or tilted over 0.8 rad relative to it.
  bool isFallen(const GroundTruth& truth) const;
  // Centre of the object's face ahead along d (the box's local axis most aligned with d).
  Vec3 objectFront(const GroundTruth& truth, const Vec3& d) const;

 private:
  TerrainSpec terrain_;
  double window_start_, window_end_, dt_;
  // The mean of the last `len` values, in a ring allocated once: the same sums, in the same order, as
  // the deque it replaced (add v, then subtract the value that leaves), so the same bits.
  struct MovingMean {
    explicit MovingMean(std::size_t len) : values(len) {}
    std::vector<double> values;
    std::size_t next = 0, count = 0;
    double sum = 0.0;
    double add(double v);
  };
  std::size_t window_len_;
  MovingMean fwd_, lat_, yaw_rate_;
  EventMetrics events_;
  Vec3 object_size_;
  // [t_remove, t_put_back) of each `remove` event (put back: the next place_ahead, else never).
  std::vector<std::pair<double, double>> object_away_;
  bool objectAway(double t) const;
  double fwd_mean_ = 0.0;
  // Accumulators over the metrics window.
  double sum_lat2_ = 0, sum_yaw_rate_err2_ = 0;
  double n_contact_ = 0, n_object_in_play_ = 0;
  double n_push_ = 0, sum_push_ = 0;
  double n_ = 0, sum_v_err2_ = 0, sum_v_ = 0, sum_v_des_ = 0, sum_pos_err2_ = 0, sum_est_err2_ = 0;
  bool fell_ = false;
  double fell_time_ = -1.0;
  bool have_prev_object_ = false;
  Vec3 prev_object_ = Vec3::Zero();
  double object_path_ = 0.0;
};

}  // namespace adaptive_locomanip
