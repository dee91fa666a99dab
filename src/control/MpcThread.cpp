#include "adaptive_locomanip/control/MpcThread.h"

#include "adaptive_locomanip/common/ThreadPriority.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <utility>

namespace adaptive_locomanip {

MpcPlanner::MpcPlanner(const RobotParams& params, const ControllerSettings& settings)
    : params_(params), stage_(params, settings), horizon_dt_(settings.mpc.dt), horizon_(settings.mpc.horizon) {}

bool MpcPlanner::plan(const MpcObservation& obs, MpcPlan* plan) {
  const EstimationOutput& est = obs.estimation;
  const TerrainEstimator terrain = terrainFromFootholds(params_.foot_radius, est.terrain_footholds);
  const MpcStageOutput& out =
      stage_.update(est, terrain, obs.desired, obs.gait, obs.F_b_world, obs.traction_enabled ? &obs.traction : nullptr);
  if (!out.fresh) return false;
  ++solves_;
  if (out.status != QpStatus::Success) ++failures_;
  if (plan->rows() != horizon_) plan->resize(horizon_);
  plan->t0 = obs.t;
  plan->dt = horizon_dt_;
  const int rows = plan->rows();
  for (int k = 0; k < rows; ++k) {
    plan->contact[k] = k < static_cast<int>(obs.gait.contact_table.size()) ? obs.gait.contact_table[k] : obs.gait.contact;
  }
  stage_.mpc().lastSolutionForces(&plan->force_world);
  if (out.status != QpStatus::Success) {
    for (auto& row : plan->force_world) {
      for (Vec3& f : row) f.setZero();
    }
  }
  plan->status = out.status;
  plan->solve_ms = out.solve_ms;
  plan->iterations = out.iterations;
  plan->solves = solves_;
  plan->failures = failures_;
  return true;
}

MpcThread::MpcThread(const RobotParams& params, const ControllerSettings& settings, PlanSink sink,
                     Scheduling scheduling)
    : planner_(params, settings), sink_(std::move(sink)) {
  plan_.resize(settings.mpc.horizon);
  pending_.gait.contact_table.resize(settings.mpc.horizon);
  working_.gait.contact_table.resize(settings.mpc.horizon);
  thread_ = std::thread([this, scheduling] { run(scheduling); });
}

MpcThread::~MpcThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void MpcThread::setObservation(const MpcObservation& obs) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = obs;
    have_pending_ = true;
  }
  wake_.notify_one();
}

std::string MpcThread::schedulingApplied() const {
  std::lock_guard<std::mutex> lock(scheduling_mutex_);
  return scheduling_applied_;
}

void MpcThread::applyScheduling(const Scheduling& scheduling) {
  std::string applied = "normal";
  std::string why;
  if (scheduling.fifo_priority > 0 && setRealtimePriority(scheduling.fifo_priority, &why)) {
    applied = "SCHED_FIFO " + std::to_string(scheduling.fifo_priority);
  } else if (scheduling.nice_increment > 0) {
    // Linux: a thread's nice value is per thread (setpriority on its tid); raising it needs no privilege.
    const id_t tid = static_cast<id_t>(syscall(SYS_gettid));
    errno = 0;
    const int current = getpriority(PRIO_PROCESS, tid);
    if (errno == 0 && setpriority(PRIO_PROCESS, tid, current + scheduling.nice_increment) == 0) {
      applied = "nice +" + std::to_string(scheduling.nice_increment);
    }
    if (!why.empty()) applied += " (SCHED_FIFO refused: " + why + ")";
  }
  std::lock_guard<std::mutex> lock(scheduling_mutex_);
  scheduling_applied_ = applied;
}

void MpcThread::run(Scheduling scheduling) {
  applyScheduling(scheduling);
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || have_pending_; });
      if (stop_) return;
      std::swap(pending_, working_);
      have_pending_ = false;
    }
    if (weights_.take(&new_weights_)) planner_.setWeights(new_weights_);
    if (planner_.plan(working_, &plan_)) sink_(plan_);
  }
}

void MpcThread::setWeights(const MpcWeights& weights) {
  weights.validate("mpc");
  weights_.post(weights);
}

}  // namespace adaptive_locomanip
