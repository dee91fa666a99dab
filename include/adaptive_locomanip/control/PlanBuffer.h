#pragma once
// The MPC's plan handed from a slow solver thread to the 1 kHz leg loop (the idea of OCS2's
// MPC_MRT_Interface): the solver writes each new plan into a back buffer under a short lock, the leg loop
// swaps it in when one is there and evaluates its own copy at the current time without any lock.
//
// A plan is time-stamped with the robot time t0 of the observation it was solved from; row k of its forces
// and contact table holds over [t0 + k dt, t0 + (k + 1) dt) (zero-order hold, as the MPC models it).
#include <mutex>
#include <vector>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/qp/QpSolver.h"

namespace adaptive_locomanip {

struct MpcPlan {
  double t0 = 0.0;  // s, robot time of the observation the plan was solved from
  double dt = 0.0;  // s per row
  std::vector<PerLeg<Vec3>> force_world;  // ground reaction forces on the robot, world frame, 0 in swing
  std::vector<PerLeg<bool>> contact;      // the contact table the forces were solved for
  QpStatus status = QpStatus::Success;
  double solve_ms = 0.0;  // wall-clock time of the solve
  int iterations = 0;
  long solves = 0;    // solves of the MPC that made it, this one included
  long failures = 0;  // failed solves among them

  // Sizes both tables (an assignment between plans of one size then never allocates).
  void resize(int rows);
  int rows() const { return static_cast<int>(force_world.size()); }
  double end() const { return t0 + rows() * dt; }
};

enum class PlanStatus {
  None,   // no plan yet
  Fresh,  // a plan younger than the allowed age covers t
  Stale,  // the newest plan has reached the allowed age (or t is past its end)
};

struct PlanSample {
  PlanStatus status = PlanStatus::None;
  int row = -1;      // the row evaluated (-1 unless Fresh)
  double age = 0.0;  // s, t - t0 of the newest plan (0 without a plan)
  PerLeg<Vec3> force_world{};
  PerLeg<bool> contact{};
};

// The plan at time t: Fresh with row floor((t - t0) / dt) when t - t0 < max_age and t is before the plan's
// end; a t slightly before t0 (a plan solved from a newer observation than the caller's) evaluates row 0.
// Stale otherwise: from the tick at which the newest plan's observation is max_age old. Since no plan can be
// solved from an observation made after the MPC (or an input it waits for) stopped, t0 is never later than
// that fault, and a leg loop on robot time stands at most max_age after it, whether the process was killed,
// stopped or only its thread stalled (they look alike to the leg loop: no new plan).
PlanSample evaluatePlan(const MpcPlan& plan, double t, double max_age);

class PlanBuffer {
 public:
  // rows: the MPC horizon (the size of every plan pushed).
  explicit PlanBuffer(int rows);

  // Solver side: copies the plan into the back buffer (no allocation for a plan of `rows` rows).
  void push(const MpcPlan& plan);
  // Leg-loop side: takes the newest pushed plan, if there is one and the solver is not writing it right
  // now (then next tick). Returns true when the active plan changed.
  bool update();
  // Leg-loop side: the active plan at t.
  PlanSample evaluate(double t, double max_age) const;
  bool hasPlan() const { return have_active_; }
  const MpcPlan& active() const { return active_; }

 private:
  std::mutex mutex_;
  MpcPlan back_;          // guarded by mutex_
  bool back_new_ = false; // guarded by mutex_
  MpcPlan active_;        // the leg loop's own
  bool have_active_ = false;
};

}  // namespace adaptive_locomanip
