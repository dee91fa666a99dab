#pragma once
// Settings of the locomotion tick, loaded from config/controller.yaml (merged with a scenario's
// `controller:` overrides). Every key is required; a bad one throws ConfigError naming it.
#include <string>

#include <yaml-cpp/yaml.h>

#include "adaptive_locomanip/adaptive/AdaptiveForceEstimator.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/estimation/StateEstimator.h"
#include "adaptive_locomanip/estimation/TractionEstimator.h"
#include "adaptive_locomanip/estimation/WeightEstimator.h"
#include "adaptive_locomanip/gait/GaitScheduler.h"
#include "adaptive_locomanip/mpc/UnifiedMpc.h"
#include "adaptive_locomanip/qp/IpoptQpSolver.h"

namespace adaptive_locomanip {

struct SwingSettings {
  double height = 0.08;
  double raibert_gain = 0.5;
  double velocity_feedback = 0.03;
  double max_step = 0.2;
  Vec3 kp = Vec3::Constant(40.0);
  Vec3 kd = Vec3::Constant(1.5);
};

// The cmd_vel limits (a command outside is refused), which a user may change while the robot runs.
struct VelocityLimits {
  double max_abs_vx = 1.5;        // m/s
  double max_abs_vy = 1.0;        // m/s
  double max_abs_yaw_rate = 2.0;  // rad/s
  // The loader's bounds on each limit (a sanity range, not a measured capability: see controller.yaml).
  static constexpr double kMaxSpeedLimit = 10.0;    // m/s
  static constexpr double kMaxYawRateLimit = 20.0;  // rad/s
  // Throws ConfigError naming the first bad limit (`prefix`.max_abs_vx, ...): NaN, infinite or outside
  // [0, kMaxSpeedLimit] ([0, kMaxYawRateLimit] for the yaw rate). The loader's rule too.
  void validate(const std::string& prefix) const;
};

struct SafetySettings {
  double max_abs_vx = 1.5;
  double max_abs_vy = 1.0;
  double max_abs_yaw_rate = 2.0;
  VelocityLimits velocityLimits() const { return {max_abs_vx, max_abs_vy, max_abs_yaw_rate}; }
  void setVelocityLimits(const VelocityLimits& limits);  // no validation: VelocityLimits::validate
  double max_tilt = 0.8;
  double damping_kd = 3.0;
  double stand_kp = 60.0;  // N m/rad: the joint-PD stand of the real-time mode's stale plan
  double stand_kd = 3.0;   // N m s/rad
};

// The largest control.max_failed_solves accepted (a sanity bound: the shifted solution ends with its horizon anyway).
constexpr int kMaxFailedSolvesLimit = 1000;

struct ControllerSettings {
  double dt = 0.001;
  double mpc_period = 0.03;
  double startup_time = 0.5;
  double max_position_error = 0.1;  // m, the MPC reference anchor's largest distance from the robot
  double max_plan_age = 0.02;        // s; real-time mode: a plan this old is not applied (joint-PD stand)
  int max_failed_solves = 3;         // failed MPC solves in a row (each: the previous solution, shifted) before the stand
  TrajectorySettings trajectory;
  GaitSettings gait;
  SwingSettings swing;
  Vec3 stance_kd = Vec3::Constant(0.5);
  MpcSettings mpc;
  IpoptQpSettings qp;
  EstimatorSettings estimator;
  double contact_force_threshold = 20.0;  // N of foot force for full estimator trust in a stance foot
  double contact_trust_window = 0.2;      // fraction of a stance at touchdown and at lift-off where trust ramps
  bool adaptive_enabled = true;
  AdaptiveSettings adaptive;
  TractionSettings traction;  // the adaptive controller's traction estimate
  WeightSettings weight;      // the robot's weight estimate for the MPC's gravity (both controllers)
  SafetySettings safety;

  // `gait_name` selects one entry of `gaits:`.
  static ControllerSettings load(const YAML::Node& root, const std::string& gait_name);
};

// config/controller.yaml (config_path) with `overrides` (same nesting; may be null), gait `gait` from its
// `gaits:`, controller "adaptive" or "baseline" (F_b = 0, 13-state MPC). Throws ConfigError naming a bad field.
ControllerSettings loadControllerSettings(const std::string& config_path, const YAML::Node& overrides,
                                          const std::string& gait, const std::string& controller);
// The same from an already parsed controller.yaml tree (`base`; e.g. the parameter server's), named
// `base_name` in the error of an unknown override key.
ControllerSettings loadControllerSettings(const YAML::Node& base, const std::string& base_name,
                                          const YAML::Node& overrides, const std::string& gait,
                                          const std::string& controller);

// Recursively overlays `overrides` on `base`; a key absent from `base` is an error naming its path and
// `base_file` (the file `base` came from).
YAML::Node mergeConfig(const YAML::Node& base, const YAML::Node& overrides, const std::string& prefix,
                       const std::string& base_file = "config/controller.yaml");

}  // namespace adaptive_locomanip
