#pragma once
// The MPC off the 1 kHz loop (real-time mode). The leg loop hands the newest observation over with
// setObservation() (a copy under a short lock) and never waits; the MPC thread takes the newest one,
// runs MpcStage on it (which solves when control.mpc_period of robot time has passed or the contact
// changed) and hands every solve to a sink as a time-stamped plan over the whole horizon. Observations
// that arrive while it solves are replaced by newer ones, never queued.
//
// MpcPlanner is the same work without the thread (one observation in, a plan out when it solved): the
// deterministic path for tests and for a caller that runs the MPC inline.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "adaptive_locomanip/common/Mailbox.h"
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/MpcStage.h"
#include "adaptive_locomanip/control/PlanBuffer.h"
#include "adaptive_locomanip/control/StageTypes.h"
#include "adaptive_locomanip/estimation/TractionEstimator.h"
#include "adaptive_locomanip/model/RobotParams.h"

namespace adaptive_locomanip {

// What the MPC needs of one tick: the estimator's, gait stage's and adaptive stage's outputs.
struct MpcObservation {
  double t = 0.0;  // s, robot time of the tick (the plan's t0)
  EstimationOutput estimation;
  DesiredSample desired;
  GaitOutput gait;
  Vec3 F_b_world = Vec3::Zero();
  bool traction_enabled = false;  // false: the MPC's configured mu
  TractionEstimate traction;      // the traction stage's output of the tick
};

class MpcPlanner {
 public:
  MpcPlanner(const RobotParams& params, const ControllerSettings& settings);
  // Runs the MPC stage on the observation; returns true when it solved (successfully or not: see
  // plan->status) and then fills *plan (rows = horizon; forces of a failed solve are all zero).
  bool plan(const MpcObservation& obs, MpcPlan* plan);
  const MpcStage& stage() const { return stage_; }
  // MpcStage::setWeights (throws ConfigError, keeping the previous weights).
  void setWeights(const MpcWeights& weights) { stage_.setWeights(weights); }

 private:
  RobotParams params_;
  MpcStage stage_;
  double horizon_dt_;
  int horizon_;
  long solves_ = 0, failures_ = 0;
};

class MpcThread {
 public:
  // Called on the MPC thread after every solve, failed ones included (plan.status).
  using PlanSink = std::function<void(const MpcPlan& plan)>;

  // How the MPC thread schedules itself. fifo_priority > 0: SCHED_FIFO at that priority where the system
  // allows it (below the 1 kHz loop's, so it cannot starve it, and not preempted by other programs while
  // it holds a lock the loop needs, e.g. ROS's when publishing); else, or when refused, its nice value
  // raised by nice_increment (no privilege needed), so that it gives way to the 1 kHz loop.
  struct Scheduling {
    int fifo_priority = 0;
    int nice_increment = 0;
  };

  MpcThread(const RobotParams& params, const ControllerSettings& settings, PlanSink sink, Scheduling scheduling);
  ~MpcThread();  // stops and joins
  MpcThread(const MpcThread&) = delete;
  MpcThread& operator=(const MpcThread&) = delete;

  // Leg-loop side: replaces the pending observation (a copy; no allocation after the first call).
  void setObservation(const MpcObservation& obs);
  // Any thread: new cost weights, validated here (throws ConfigError, nothing changes) and applied by the
  // MPC thread before its next plan.
  void setWeights(const MpcWeights& weights);
  // What the thread got ("" until it has started): "SCHED_FIFO <p>", "nice +<n>" or "normal (<why>)".
  std::string schedulingApplied() const;

 private:
  void run(Scheduling scheduling);
  void applyScheduling(const Scheduling& scheduling);

  MpcPlanner planner_;
  PlanSink sink_;
  std::mutex mutex_;
  std::condition_variable wake_;
  MpcObservation pending_;  // guarded by mutex_
  bool have_pending_ = false;  // guarded by mutex_
  bool stop_ = false;          // guarded by mutex_
  MpcObservation working_;     // the MPC thread's own
  MpcPlan plan_;               // the MPC thread's own
  Mailbox<MpcWeights> weights_;
  MpcWeights new_weights_;     // the MPC thread's own
  mutable std::mutex scheduling_mutex_;
  std::string scheduling_applied_;  // guarded by scheduling_mutex_
  std::thread thread_;
};

}  // namespace adaptive_locomanip
