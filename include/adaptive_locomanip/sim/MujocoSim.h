#pragma once
// MuJoCo 2.2 stand-in for the A1 and its low-level bridge. Loads any MJCF that follows the Unitree
// naming (joints FR_hip_joint ... RL_calf_joint, floating base body `trunk`, a sphere foot geom in each
// calf body), adds the scenario's ground (friction, friction patches, slope) and box object, applies
// LowCmd with the motor PD law at every physics step, and reports LowState. Ground truth is for
// metrics and visualisation only.
#include <memory>
#include <string>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/scenario/ScenarioTypes.h"
#include "adaptive_locomanip/sim/RobotIo.h"

namespace adaptive_locomanip {

struct SimSettings {
  double timestep = 0.001;        // s, physics step (1 kHz)
  double torque_limit = 33.5;     // N m, applied to the motor PD law output
  double initial_height = 0.0;    // m above ground of the trunk at reset; 0 = from the standing pose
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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adaptive_locomanip
