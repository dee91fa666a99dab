#pragma once
// MuJoCo 2.2 stand-in for the A1 and its low-level bridge. Loads any MJCF that follows the Unitree
// naming (joints FR_hip_joint ... RL_calf_joint, floating base body `trunk`, a sphere foot geom in each
// calf body), adds the scenario's ground (friction, friction patches, slope) and box object, applies
// LowCmd with the motor PD law at every physics step, and reports LowState. Ground truth is for
// metrics and visualisation only.
//
// Contact model: terrain geoms (ground, patches, slope) have priority 1 and the object priority 2, so a
// foot sees the terrain's friction and the object (on the ground or against the robot) its own. Friction
// patches are boxes whose top face is 0.5 mm above z = 0. LowState::accel is the finite difference of the
// trunk-origin velocity over the last physics step minus gravity, in the body frame (+g up at rest).
#include <memory>
#include <string>
#include <vector>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/scenario/ScenarioTypes.h"
#include "adaptive_locomanip/sim/RobotIo.h"

namespace adaptive_locomanip {

struct SimSettings {
  double timestep = 0.001;        // s, physics step (1 kHz)
  double torque_limit = 33.5;     // N m, applied to the motor PD law output
  double initial_height = 0.0;    // m above ground of the trunk at reset; 0 = from the standing pose
  // Contact model (as MuJoCo Menagerie's A1): elliptic friction cones with a high impedance ratio, so
  // that a foot or box below its friction limit stays put instead of creeping (soft-contact slip).
  bool elliptic_cones = true;
  double impratio = 100.0;
};

class MujocoSim : public RobotIo {
 public:
  // Throws std::runtime_error with a one-line reason if the model cannot be loaded or lacks a named part.
  MujocoSim(const std::string& mjcf_path, const TerrainSpec& terrain, const ObjectSpec& object,
            const RobotParams& params, const SimSettings& settings);
  ~MujocoSim() override;
  MujocoSim(const MujocoSim&) = delete;
  MujocoSim& operator=(const MujocoSim&) = delete;

  // Standing pose (params.stand_pose), trunk level at initial height, at rest, t = 0.
  void reset();

  LowState read() const override;
  void write(const LowCmd& cmd) override;  // held until the next write
  // One physics step: applies scenario object events due at the new time, the motor PD law, mj_step.
  // Throws std::runtime_error if the simulation diverges (MuJoCo warning / NaN).
  void step();

  double time() const;
  GroundTruth groundTruth() const;
  double totalRobotMass() const;  // from the loaded model (for reports, never for control)
  const TerrainSpec& terrain() const;

  // Mass of the scenario object now (after AddMass events), kg; 0 when the scenario has no object.
  double objectMass() const;
  // Sliding friction coefficient of every active contact of `leg`'s foot, as MuJoCo mixed it.
  std::vector<double> footContactFrictions(int leg) const;
  // Physics steps taken since the last reset.
  long stepCount() const;

  // TEST / EXPERIMENT HOOK, never used by controllers: an external force (world frame, N) applied at the
  // object's centre of mass at every step until changed; Vec3::Zero() removes it. Ignored without object.
  void applyObjectForce(const Vec3& force);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adaptive_locomanip
