#pragma once
// One control tick of the hierarchical adaptive loco-manipulation controller, ROS-free:
//   read sensors -> state estimator -> gait -> desired trajectory -> adaptive force (F_b)
//   -> MPC (when due) -> leg control (stance J'f, swing PD) -> safety -> LowCmd.
// The in-process scenario runner calls it directly; the ROS nodes call its parts.
#include <memory>
#include <string>
#include <vector>

#include "adaptive_locomanip/adaptive/AdaptiveForceEstimator.h"
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/FootSwingTrajectory.h"
#include "adaptive_locomanip/control/LegController.h"
#include "adaptive_locomanip/estimation/StateEstimator.h"
#include "adaptive_locomanip/estimation/TerrainEstimator.h"
#include "adaptive_locomanip/gait/GaitScheduler.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/mpc/UnifiedMpc.h"

namespace adaptive_locomanip {

enum class ControlMode { Walking, SafeDamping };

struct MpcStats {
  int solves = 0;
  int failures = 0;
  std::vector<double> solve_ms;  // wall-clock per solve
  std::vector<int> iterations;
};

class LocomotionController {
 public:
  LocomotionController(const RobotParams& params, const ControllerSettings& settings);

  // First reading of the robot standing on the ground: sets the estimator and the desired trajectory.
  void reset(const LowState& state);
  // Validates and takes a new user command; throws ConfigError naming the bad field (NaN, out of range)
  // and keeps the previous command.
  void setCommand(const VelocityCommand& cmd);
  // One tick of settings.dt. `external_state`, when given, replaces the estimator's output (the
  // ground-truth variant of legged_control's StateEstimateBase, for isolating estimator effects in
  // experiments; never used by the scenario runner's reported runs).
  LowCmd update(const LowState& state, const BodyState* external_state = nullptr);

  double time() const { return t_; }
  ControlMode mode() const { return mode_; }
  const BodyState& estimate() const { return *body_; }
  const DesiredTrajectory& desired() const { return desired_; }
  const AdaptiveState& adaptiveState() const { return adaptive_.state(); }
  bool adaptiveEnabled() const { return settings_.adaptive_enabled; }
  const PerLeg<Vec3>& groundForces() const { return forces_; }
  Vec3 manipulationForceWorld() const { return F_b_world_; }
  const MpcStats& mpcStats() const { return mpc_stats_; }
  const PerLeg<bool>& contact() const { return contact_; }
  const TerrainEstimator& terrain() const { return terrain_; }
  const ControllerSettings& settings() const { return settings_; }
  // The QP of the last MPC solve (for recording benchmark problems).
  const UnifiedMpc& mpc() const { return *mpc_; }

 private:
  bool scheduledContact(int leg, double t) const;
  double contactTrust(int leg, const LowState& state) const;
  void updateAdaptive();
  void solveMpc();
  Vec3 foothold(int leg) const;
  bool fallen() const;

  RobotParams params_;
  ControllerSettings settings_;
  GaitScheduler gait_;
  StateEstimator estimator_;
  TerrainEstimator terrain_;
  DesiredTrajectory desired_;
  AdaptiveForceEstimator adaptive_;
  std::unique_ptr<UnifiedMpc> mpc_;
  LegController legs_;

  double t_ = 0.0;
  long tick_ = 0;
  double last_mpc_time_ = -1e9;
  double last_good_mpc_time_ = -1e9;
  ControlMode mode_ = ControlMode::Walking;
  PerLeg<bool> contact_{};
  PerLeg<bool> mpc_contact_{};
  PerLeg<Vec3> forces_{};
  PerLeg<Vec3> liftoff_{};
  Vec3 F_b_world_ = Vec3::Zero();
  MpcStats mpc_stats_;
  MpcInput mpc_input_;
  LowState last_state_;
  BodyState external_body_;
  const BodyState* body_ = nullptr;
};

}  // namespace adaptive_locomanip
