#pragma once
// Friction patches as friction regions of a flat (or sloped) ground, with no geometry of their own: the
// ground's sliding friction at a contact is TerrainSpec::frictionAt(contact point). MuJoCo 2.2 mixes a
// contact's friction from the two geoms' `friction` and `priority` when it detects the contact
// (mj_collision); GroundFriction redoes that mix for the contacts of the ground geoms with the ground's
// friction taken at the contact point, before MuJoCo builds the constraints from the contacts:
//   - the other geom has the higher priority (an object with its own friction): its friction, unchanged;
//   - the ground has the higher priority (robot feet, an object without friction): the ground's at the point;
//   - equal priorities: the larger of the two (MuJoCo's rule for equal priorities).
// Only the sliding coefficients (friction[0], friction[1]) change; torsional and rolling friction, condim,
// solref and solimp stay MuJoCo's. Explicit <pair> contacts are not told apart: the scene has none with the
// ground.
//
// No global MuJoCo callback (mjcb_contactfilter etc. are process-wide, shared by every sim in the process):
// the sim runs MuJoCo 2.2.2's position stage itself (step1WithGroundFriction, forwardWithGroundFriction)
// with the friction applied between mj_collision and mj_makeConstraint. Without patches nothing is touched
// and these two are mj_step1 / mj_forward call for call (test_mujoco_sim_ground_friction checks that they
// are bit-identical).
#include <vector>

#include <mujoco/mujoco.h>

#include "adaptive_locomanip/scenario/ScenarioTypes.h"

namespace adaptive_locomanip {

class GroundFriction {
 public:
  GroundFriction() = default;
  // ground_geoms: the terrain geoms (ground plane, slope) whose friction is the terrain's.
  GroundFriction(const TerrainSpec& terrain, std::vector<int> ground_geoms);

  // False without patches: the contacts keep MuJoCo's own mix (which is the same: the ground geoms'
  // friction is terrain.friction).
  bool active() const { return !terrain_.patches.empty() && !ground_geoms_.empty(); }
  // Re-mixes the sliding friction of d's current contacts with a ground geom (no-op when !active()).
  void apply(const mjModel* m, mjData* d) const;

 private:
  bool isGround(int geom) const;

  TerrainSpec terrain_;
  std::vector<int> ground_geoms_;
};

// mj_step1 (MuJoCo 2.2.2) with the ground's friction applied to the contacts before the constraints are
// made: checks, the position stage of mj_fwdPosition split at mj_collision, position sensors and energy,
// the velocity stage and its sensors and energy.
void step1WithGroundFriction(const mjModel* m, mjData* d, const GroundFriction& friction);
// mj_forward (MuJoCo 2.2.2) likewise: position and velocity stages as in step1 (without the checks),
// then actuation, acceleration, constraint solver and acceleration sensors.
void forwardWithGroundFriction(const mjModel* m, mjData* d, const GroundFriction& friction);

}  // namespace adaptive_locomanip
