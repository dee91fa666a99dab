#pragma once
// MuJoCo 2.2 stand-in for the A1 and its low-level bridge. Loads any MJCF that follows the Unitree
// naming (joints FR_hip_joint ... RL_calf_joint, floating base body `trunk`, a sphere foot geom in each
// calf body), adds the scenario's ground (friction, friction patches, slope) and box object, applies
// LowCmd with the motor PD law at every physics step, and reports LowState. Ground truth is for
// metrics and visualisation only.
//
// Contact model: terrain geoms (ground, slope) have priority 1 and the object priority 2, so a foot sees
// the terrain's friction and the object (on the ground or against the robot) its own. An object without
// its own friction (ObjectSpec::friction_given false) has priority 0: it slides with the ground's friction.
// Friction patches have no geometry: the ground is flat (or the slope) and a contact whose friction is
// the ground's takes the patch's under the contact point (GroundFriction.h).
//
// The robot's side (SimSettings): LowState comes from MuJoCo's own sensors on the trunk's `imu` site
// (added at the trunk origin when the robot file has none): accelerometer, gyro and framequat, passed
// through SensorModel (noise, biases, encoder quantisation, loosely calibrated foot forces; off: exact).
// A write() reaches the motors command_latency later (a FIFO of whole physics steps); the motor PD law
// runs at every step on the true q, dq and MotorModel limits its torque by the joint speed.
//
// Stepping follows MuJoCo's mj_step1 / set controls / mj_step2 idiom (for the Euler integrator the same
// physics as mj_step; mj_step1 and mj_forward are MuJoCo's own stages run by GroundFriction.h, with the
// patches' friction set between collision detection and the constraints): after a step, mj_step1 has computed the new state's positions, velocities and
// contacts, so gyro and quaternion are of the state read() reports. The accelerometer and the foot
// forces are those of the step that led to it (MuJoCo computes accelerations in mj_step2, for the state
// before integration): the specific force and the contact normal forces the robot felt on its way there.
// After reset the robot is at rest and the accelerometer reads gravity reversed (+g up when level).
//
// Several robots (RobotPlacement list): the robot file's parts once per robot in one scene, every body,
// joint, geom, site, actuator and sensor name prefixed `<name>/` (`a1_left/trunk`, `a1_left/FR_hip_joint`);
// default classes and assets are shared. With one robot the names are the file's own and the scene is the
// single-robot scene exactly. Each robot has its own command FIFO, motors and sensor model (seed, seed + 1,
// ...); robots' geoms collide with the ground and the object but not with each other (the A1 files'
// contype/conaffinity). The accessors without a robot index are robot 0's (RobotIo: the first robot);
// object events that place the object (remove, place_ahead) act relative to the first robot.
#include <memory>
#include <string>
#include <vector>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/scenario/ScenarioTypes.h"
#include "adaptive_locomanip/sim/RobotIo.h"
#include "adaptive_locomanip/sim/SensorModel.h"
#include "adaptive_locomanip/sim/SimSettings.h"

namespace adaptive_locomanip {

class MujocoSim : public RobotIo {
 public:
  // Throws std::runtime_error with a one-line reason if the model cannot be loaded or lacks a named part.
  // One robot, `a1` at the origin.
  MujocoSim(const std::string& mjcf_path, const TerrainSpec& terrain, const ObjectSpec& object,
            const RobotParams& params, const SimSettings& settings);
  // One robot per placement (at least one, names unique, without '/'), each standing at its (x, y, yaw).
  MujocoSim(const std::string& mjcf_path, const TerrainSpec& terrain, const ObjectSpec& object,
            const RobotParams& params, const SimSettings& settings, const std::vector<RobotPlacement>& robots);
  ~MujocoSim() override;
  MujocoSim(const MujocoSim&) = delete;
  MujocoSim& operator=(const MujocoSim&) = delete;

  // Every robot in the standing pose (params.stand_pose) at its placement, trunk level at initial height,
  // at rest, t = 0; the command FIFOs hold zero commands, the sensor models are re-seeded (same seed: the
  // same run again).
  void reset();

  int robotCount() const;
  const RobotPlacement& placement(int robot) const;
  const std::string& namePrefix(int robot) const;  // of its MuJoCo names: "" with one robot, else "<name>/"

  // Robot `robot` (0 .. robotCount() - 1; std::out_of_range otherwise).
  LowState read(int robot) const;              // what its sensors measured at the current state
  void write(int robot, const LowCmd& cmd);    // held until its next write; applied command_latency later
  LowState read() const override { return read(0); }
  void write(const LowCmd& cmd) override { write(0, cmd); }
  // One physics step of the whole scene: applies scenario object events due at the new time, takes each
  // robot's command due from its FIFO, the motor PD law, mj_step2, mj_step1, and each sensor model's
  // measurement of the new state. Throws std::runtime_error if the simulation diverges (MuJoCo warning / NaN).
  void step();
  void advance() override { step(); }

  double time() const override;
  // object_contact: a geom welded to that robot's trunk is within 2 mm of the object in the current state
  // (the object's contact margin, outside the solver: the physics is that of touching only).
  GroundTruth groundTruth(int robot) const;
  GroundTruth groundTruth() const { return groundTruth(0); }
  // The bodies of that robot's tree, from the loaded model (for reports, never for control).
  double totalRobotMass(int robot) const;
  double totalRobotMass() const { return totalRobotMass(0); }
  const TerrainSpec& terrain() const;

  // Mass of the scenario object now (after AddMass events), kg; 0 when the scenario has no object.
  double objectMass() const;
  // Sliding friction coefficient of every active contact of `leg`'s foot, as MuJoCo mixed it.
  std::vector<double> footContactFrictions(int leg, int robot = 0) const;
  // Sliding friction coefficient of every contact between the object and the terrain in the solver, as
  // MuJoCo mixed it.
  std::vector<double> objectGroundFrictions() const;
  // Ground truth for diagnostics, never for control: the ground's contact force on each foot over the last
  // step (world, N; zero in the air), and the velocity of a foot sphere's lowest point (world, m/s; what
  // GroundTruth::foot_slip_speed takes the horizontal norm of, meaningful while the foot touches).
  const PerLeg<Vec3>& footContactForces(int robot = 0) const;
  Vec3 footSlipVelocity(int leg, int robot = 0) const;
  // Physics steps taken since the last reset.
  long stepCount() const;
  // The sensor model (its biases, offsets and scale errors; for tests and reports, never for control).
  const SensorModel& sensorModel(int robot = 0) const;

  // TEST / EXPERIMENT HOOK, never used by controllers: an external force (world frame, N) applied at the
  // object's centre of mass at every step until changed; Vec3::Zero() removes it. Ignored without object.
  void applyObjectForce(const Vec3& force);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adaptive_locomanip
