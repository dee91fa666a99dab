#pragma once
// Plain data handed from one stage of the control tick to the next (gait -> estimation -> adaptive ->
// MPC -> legs). The in-process LocomotionController passes them directly; the ROS nodes carry each one
// in a message stamped with the tick's sim time.
#include <vector>

#include "adaptive_locomanip/adaptive/AdaptiveForceEstimator.h"
#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/estimation/TerrainEstimator.h"
#include "adaptive_locomanip/qp/QpSolver.h"

namespace adaptive_locomanip {

// The contact schedule of one tick.
struct GaitOutput {
  long tick = 0;
  double t = 0.0;                 // s, tick * dt (the controller's clock)
  bool walking = false;           // false during the start-up four-leg stand
  PerLeg<bool> contact{};         // scheduled stance
  PerLeg<bool> firm{};            // in stance away from touchdown and lift-off: trusted by the terrain fit
  PerLeg<double> stance_phase{};  // [0, 1)
  PerLeg<double> swing_phase{};   // [0, 1)
  double stance_duration = 0.0;   // s
  double swing_duration = 0.0;    // s
  double horizon_dt = 0.0;        // s between rows of contact_table
  std::vector<PerLeg<bool>> contact_table;  // scheduled contact at t + k horizon_dt, k = 0..horizon-1
};

struct EstimationOutput {
  BodyState body;
  PerLeg<Vec3> terrain_footholds{};  // last firm stance position of each foot: the terrain fit's data
  PerLeg<Vec3> liftoff{};            // estimated foot position when each foot last left the ground
  bool fallen = false;               // latched once tilted beyond safety.max_tilt: safe damping mode
  // N, the robot's weight estimate (estimation/WeightEstimator.h) from the vertical forces the legs applied
  // up to the previous tick: the MPC's gravity and the traction bound on F_b. 0: none (not an estimate).
  double weight = 0.0;
};

struct AdaptiveOutput {
  Vec3 F_b_world = Vec3::Zero();  // N, force on the object, world frame (0 for the baseline)
  AdaptiveState state;            // heading frame
};

struct MpcStageOutput {
  PerLeg<Vec3> force_world{};  // ground reaction forces on the robot, world frame (0 in swing)
  PerLeg<bool> contact{};      // the contact the forces were solved for
  bool fresh = false;          // solved at this tick (else the last solution is held)
  // control.max_failed_solves failed solves in a row (or the last good solution's horizon is used up):
  // the leg stage stands (joint PD) instead of applying forces, until a solve succeeds.
  bool safe_stand = false;
  QpStatus status = QpStatus::Success;  // of the last solve
  double solve_ms = 0.0;       // wall-clock time of the last solve
  int iterations = 0;
};

// The terrain estimate that a TerrainEstimator fed the same stance feet holds: consumers of an
// EstimationOutput rebuild the terrain from its footholds.
inline TerrainEstimator terrainFromFootholds(double foot_radius, const PerLeg<Vec3>& footholds) {
  TerrainEstimator terrain(foot_radius);
  terrain.reset(footholds);
  return terrain;
}

}  // namespace adaptive_locomanip
