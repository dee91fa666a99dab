#include "adaptive_locomanip/hardware/HardwareSettings.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace {

constexpr double kMaxTimeout = 1.0;        // s; a watchdog slower than this is no watchdog
constexpr double kMaxStandUpTime = 30.0;   // s
constexpr double kMaxGain = 500.0;         // N m/rad; far above any A1 stand gain (unitree_guide: 80)
constexpr double kMaxPower = 20000.0;      // W; 12 motors x 33.5 N m x 21 rad/s is ~8.4 kW
constexpr double kMinRawSpan = 1e-6;       // raw units between the air and stand readings of a foot
constexpr int kMaxPort = 65535;

using yaml::checkKeys;

Vec3 vec3(const std::vector<double>& v) { return Vec3(v[0], v[1], v[2]); }

PerLeg<double> perLeg(const std::vector<double>& v) { return {v[0], v[1], v[2], v[3]}; }

}  // namespace

double FootForceCalibration::toNewtons(int leg, double raw) const {
  return std::max(0.0, scale[leg] * (raw - offset[leg]));
}

FootForceCalibration FootForceCalibration::fromReadings(const PerLeg<double>& raw_air,
                                                        const PerLeg<double>& raw_stand, double load) {
  FootForceCalibration c;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double span = raw_stand[leg] - raw_air[leg];
    if (!(std::abs(span) > kMinRawSpan)) {
      throw ConfigError(std::string("foot_force.") + legName(leg), "standing and in-air readings do not differ");
    }
    c.offset[leg] = raw_air[leg];
    c.scale[leg] = load / span;
  }
  return c;
}

HardwareSettings HardwareSettings::load(const YAML::Node& root, const RobotParams& params) {
  const std::string p = "hardware";
  const YAML::Node hw = yaml::child(root, "", p);
  checkKeys(hw, p, {"watchdog", "limits", "passive", "damping", "stand_up", "foot_force", "sdk"});
  HardwareSettings s;

  const std::string wp = p + ".watchdog";
  const YAML::Node wd = yaml::child(hw, p, "watchdog");
  checkKeys(wd, wp, {"command_timeout", "state_timeout", "max_tilt"});
  s.watchdog.command_timeout = yaml::getDouble(wd, wp, "command_timeout", 1e-4, kMaxTimeout);
  s.watchdog.state_timeout = yaml::getDouble(wd, wp, "state_timeout", 1e-4, kMaxTimeout);
  s.watchdog.max_tilt = yaml::getDouble(wd, wp, "max_tilt", 0.0, M_PI);

  const std::string lp = p + ".limits";
  const YAML::Node lim = yaml::child(hw, p, "limits");
  checkKeys(lim, lp, {"joint_margin", "joint_overrun", "power_limit", "power_trip_time"});
  double narrowest = yaml::kInf;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    s.limits.joint_min.segment<3>(3 * leg) = params.joint_min;
    s.limits.joint_max.segment<3>(3 * leg) = params.joint_max;
  }
  for (int j = 0; j < kJointsPerLeg; ++j) narrowest = std::min(narrowest, params.joint_max[j] - params.joint_min[j]);
  s.limits.joint_margin = yaml::getDouble(lim, lp, "joint_margin", 0.0, 0.25 * narrowest);
  s.limits.joint_overrun = yaml::getDouble(lim, lp, "joint_overrun", 0.0, 0.25 * narrowest);
  s.limits.torque_limit = params.torque_limit;
  s.limits.power_limit = yaml::getDouble(lim, lp, "power_limit", 1.0, kMaxPower);
  s.limits.power_trip_time = yaml::getDouble(lim, lp, "power_trip_time", 0.0, kMaxTimeout);

  const YAML::Node passive = yaml::child(hw, p, "passive");
  checkKeys(passive, p + ".passive", {"kd"});
  s.passive_kd = yaml::getDouble(passive, p + ".passive", "kd", 0.0, kMaxGain);
  const YAML::Node damping = yaml::child(hw, p, "damping");
  checkKeys(damping, p + ".damping", {"kd"});
  s.damping_kd = yaml::getDouble(damping, p + ".damping", "kd", 0.0, kMaxGain);

  const std::string sp = p + ".stand_up";
  const YAML::Node su = yaml::child(hw, p, "stand_up");
  checkKeys(su, sp, {"duration", "kp", "kd"});
  s.stand_up.duration = yaml::getDouble(su, sp, "duration", 0.01, kMaxStandUpTime);
  s.stand_up.kp = vec3(yaml::getVector(su, sp, "kp", 3, 0.0, kMaxGain));
  s.stand_up.kd = vec3(yaml::getVector(su, sp, "kd", 3, 0.0, kMaxGain));
  for (int leg = 0; leg < kNumLegs; ++leg) s.stand_up.pose.segment<3>(3 * leg) = params.stand_pose;
  for (int i = 0; i < kNumJoints; ++i) {
    if (s.stand_up.pose[i] < s.limits.joint_min[i] + s.limits.joint_margin ||
        s.stand_up.pose[i] > s.limits.joint_max[i] - s.limits.joint_margin) {
      throw ConfigError(lp + ".joint_margin", "puts a1.joints.stand_pose outside the allowed joint range");
    }
  }

  const std::string fp = p + ".foot_force";
  const YAML::Node ff = yaml::child(hw, p, "foot_force");
  checkKeys(ff, fp, {"offset", "scale"});
  s.foot_force.offset = perLeg(yaml::getVector(ff, fp, "offset", kNumLegs));
  s.foot_force.scale = perLeg(yaml::getVector(ff, fp, "scale", kNumLegs, 0.0, yaml::kInf));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!(s.foot_force.scale[leg] > 0.0)) throw ConfigError(fp + ".scale", "must be > 0 for every foot");
  }

  const std::string dp = p + ".sdk";
  const YAML::Node sdk = yaml::child(hw, p, "sdk");
  checkKeys(sdk, dp, {"local_port", "robot_port"});
  s.sdk.local_port = yaml::getInt(sdk, dp, "local_port", 1, kMaxPort);
  s.sdk.robot_port = yaml::getInt(sdk, dp, "robot_port", 1, kMaxPort);
  return s;
}

HardwareSettings HardwareSettings::loadFile(const std::string& path, const RobotParams& params) {
  return load(yaml::loadFile(path), params);
}

}  // namespace adaptive_locomanip
