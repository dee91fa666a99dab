#include "adaptive_locomanip/control/PlanBuffer.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace adaptive_locomanip {

void MpcPlan::resize(int rows) {
  force_world.assign(rows, PerLeg<Vec3>{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  contact.assign(rows, PerLeg<bool>{});
}

namespace {
// Robot times are ROS stamps (integer nanoseconds): an age within this of the limit has reached it.
constexpr double kStampTolerance = 1e-9;  // s

// A sample with no force (PlanSample's Eigen vectors are not initialised by default): the leg loop publishes
// a stale or missing plan's forces with its stand (ground_forces, safe_stand), where 1.7e-55 N was once logged.
PlanSample forceless() {
  PlanSample s;
  s.force_world.fill(Vec3::Zero());
  return s;
}
}  // namespace

PlanSample evaluatePlan(const MpcPlan& plan, double t, double max_age) {
  PlanSample s = forceless();
  s.age = t - plan.t0;
  const double since = std::max(0.0, s.age);
  if (plan.rows() == 0 || plan.dt <= 0.0 || s.age >= max_age - kStampTolerance || since >= plan.rows() * plan.dt) {
    s.status = PlanStatus::Stale;
    return s;
  }
  s.status = PlanStatus::Fresh;
  s.row = std::min(plan.rows() - 1, static_cast<int>(std::floor(since / plan.dt)));
  s.force_world = plan.force_world[s.row];
  s.contact = plan.contact[s.row];
  return s;
}

PlanBuffer::PlanBuffer(int rows) {
  back_.resize(rows);
  active_.resize(rows);
}

void PlanBuffer::push(const MpcPlan& plan) {
  std::lock_guard<std::mutex> lock(mutex_);
  back_ = plan;
  back_new_ = true;
}

bool PlanBuffer::update() {
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !back_new_) return false;
  std::swap(active_, back_);
  back_new_ = false;
  have_active_ = true;
  return true;
}

PlanSample PlanBuffer::evaluate(double t, double max_age) const {
  if (!have_active_) return forceless();
  return evaluatePlan(active_, t, max_age);
}

}  // namespace adaptive_locomanip
