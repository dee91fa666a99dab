#include "adaptive_locomanip/control/ControllerSettings.h"

#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

void VelocityLimits::validate(const std::string& prefix) const {
  yaml::checkRange(max_abs_vx, yaml::join(prefix, "max_abs_vx"), 0.0, kMaxSpeedLimit);
  yaml::checkRange(max_abs_vy, yaml::join(prefix, "max_abs_vy"), 0.0, kMaxSpeedLimit);
  yaml::checkRange(max_abs_yaw_rate, yaml::join(prefix, "max_abs_yaw_rate"), 0.0, kMaxYawRateLimit);
}

void SafetySettings::setVelocityLimits(const VelocityLimits& limits) {
  max_abs_vx = limits.max_abs_vx;
  max_abs_vy = limits.max_abs_vy;
  max_abs_yaw_rate = limits.max_abs_yaw_rate;
}

ControllerSettings ControllerSettings::load(const YAML::Node& root, const std::string& gait_name) {
  ControllerSettings s;
  const YAML::Node control = yaml::child(root, "", "control");
  s.dt = yaml::getDouble(control, "control", "dt", 1e-4, 0.01);
  s.mpc_period = yaml::getDouble(control, "control", "mpc_period", s.dt, 1.0);
  s.startup_time = yaml::getDouble(control, "control", "startup_time", 0.0, 10.0);
  s.max_position_error = yaml::getDouble(control, "control", "max_position_error", 0.0, 10.0);
  s.trajectory.body_height = yaml::getDouble(control, "control", "body_height", 0.1, 0.5);
  s.trajectory.max_accel = yaml::getDouble(control, "control", "max_accel", 1e-3, 20.0);
  s.trajectory.max_yaw_accel = yaml::getDouble(control, "control", "max_yaw_accel", 1e-3, 50.0);

  s.gait = GaitSettings::load(yaml::child(root, "", "gaits"), "gaits", gait_name);

  const YAML::Node swing = yaml::child(root, "", "swing");
  s.swing.height = yaml::getDouble(swing, "swing", "height", 0.0, 0.3);
  s.swing.raibert_gain = yaml::getDouble(swing, "swing", "raibert_gain", 0.0, 2.0);
  s.swing.velocity_feedback = yaml::getDouble(swing, "swing", "velocity_feedback", 0.0, 1.0);
  s.swing.max_step = yaml::getDouble(swing, "swing", "max_step", 0.0, 0.5);
  s.swing.kp = yaml::getVec3(swing, "swing", "kp", 0.0, 500.0);
  s.swing.kd = yaml::getVec3(swing, "swing", "kd", 0.0, 50.0);
  const YAML::Node stance = yaml::child(root, "", "stance");
  s.stance_kd = yaml::getVec3(stance, "stance", "kd", 0.0, 50.0);

  s.mpc = MpcSettings::load(yaml::child(root, "", "mpc"), "mpc");
  // A plan is only good within its horizon, and any plan is at least one MPC period old before the next.
  s.max_plan_age = yaml::getDouble(control, "control", "max_plan_age", s.mpc_period, s.mpc.horizon * s.mpc.dt);
  s.max_failed_solves = yaml::getInt(control, "control", "max_failed_solves", 1, kMaxFailedSolvesLimit);
  s.qp = IpoptQpSettings::load(yaml::child(root, "", "qp"), "qp");
  s.estimator = EstimatorSettings::load(yaml::child(root, "", "estimator"), "estimator");
  s.contact_force_threshold =
      yaml::getDouble(yaml::child(root, "", "estimator"), "estimator", "contact_force_threshold", 1e-3, 1e3);
  s.contact_trust_window =
      yaml::getDouble(yaml::child(root, "", "estimator"), "estimator", "contact_trust_window", 0.0, 0.5);

  const YAML::Node adaptive = yaml::child(root, "", "adaptive");
  s.adaptive_enabled = yaml::getBool(adaptive, "adaptive", "enabled");
  s.adaptive = AdaptiveSettings::load(adaptive, "adaptive");
  s.mpc.manipulation_states = s.adaptive_enabled;
  s.traction = TractionSettings::load(yaml::child(root, "", "traction"), "traction");
  if (s.traction.mu_min > s.mpc.mu) throw ConfigError("traction.mu_min", "must not exceed mpc.mu");
  if (s.traction.mu_max < s.mpc.mu) throw ConfigError("traction.mu_max", "must not be below mpc.mu");
  s.weight = WeightSettings::load(yaml::child(root, "", "weight"), "weight");

  const YAML::Node safety = yaml::child(root, "", "safety");
  VelocityLimits limits;
  limits.max_abs_vx = yaml::getDouble(safety, "safety", "max_abs_vx");
  limits.max_abs_vy = yaml::getDouble(safety, "safety", "max_abs_vy");
  limits.max_abs_yaw_rate = yaml::getDouble(safety, "safety", "max_abs_yaw_rate");
  limits.validate("safety");
  s.safety.setVelocityLimits(limits);
  s.safety.max_tilt = yaml::getDouble(safety, "safety", "max_tilt", 0.1, 3.2);
  s.safety.damping_kd = yaml::getDouble(safety, "safety", "damping_kd", 0.0, 50.0);
  s.safety.stand_kp = yaml::getDouble(safety, "safety", "stand_kp", 0.0, 500.0);
  s.safety.stand_kd = yaml::getDouble(safety, "safety", "stand_kd", 0.0, 50.0);
  return s;
}

ControllerSettings loadControllerSettings(const std::string& config_path, const YAML::Node& overrides,
                                          const std::string& gait, const std::string& controller) {
  if (controller != "adaptive" && controller != "baseline") {
    throw ConfigError("--controller", "must be adaptive or baseline, got '" + controller + "'");
  }
  return loadControllerSettings(yaml::loadFile(config_path), "config/controller.yaml", overrides, gait, controller);
}

ControllerSettings loadControllerSettings(const YAML::Node& base, const std::string& base_name,
                                          const YAML::Node& overrides, const std::string& gait,
                                          const std::string& controller) {
  if (controller != "adaptive" && controller != "baseline") {
    throw ConfigError("--controller", "must be adaptive or baseline, got '" + controller + "'");
  }
  YAML::Node root = mergeConfig(base, overrides, "controller", base_name);
  if (!root["gaits"] || !root["gaits"][gait]) throw ConfigError("gait", "unknown gait '" + gait + "'");
  ControllerSettings s = ControllerSettings::load(root, gait);
  if (controller == "baseline") s.adaptive_enabled = false;
  s.mpc.manipulation_states = s.adaptive_enabled;
  return s;
}

YAML::Node mergeConfig(const YAML::Node& base, const YAML::Node& overrides, const std::string& prefix,
                       const std::string& base_file) {
  YAML::Node out = YAML::Clone(base);
  if (!overrides || overrides.IsNull()) return out;
  if (!overrides.IsMap()) throw ConfigError(prefix, "expected a mapping");
  for (const auto& kv : overrides) {
    const std::string key = kv.first.as<std::string>();
    const std::string name = yaml::join(prefix, key);
    if (!out[key]) throw ConfigError(name, "unknown key (not in " + base_file + ")");
    if (kv.second.IsMap() && out[key].IsMap()) {
      out[key] = mergeConfig(out[key], kv.second, name, base_file);
    } else {
      out[key] = YAML::Clone(kv.second);
    }
  }
  return out;
}

}  // namespace adaptive_locomanip
