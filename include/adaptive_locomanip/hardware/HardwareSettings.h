#pragma once
// The bridge's parameters: config/hardware.yaml (`hardware:`) plus the robot's joint ranges, torque limit
// and standing pose from config/a1.yaml (RobotParams), so each number has one source.
#include <string>

#include <yaml-cpp/yaml.h>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/model/RobotParams.h"

namespace adaptive_locomanip {

struct WatchdogSettings {
  double command_timeout = 0.010;  // s
  double state_timeout = 0.010;    // s
  double max_tilt = 1.047;         // rad
};

struct LimitSettings {
  Vec12 joint_min = Vec12::Zero();  // rad, a1.joints ranges per motor (SDK order)
  Vec12 joint_max = Vec12::Zero();
  double joint_margin = 0.087;      // rad
  double joint_overrun = 0.05;      // rad
  double torque_limit = 33.5;       // N m, a1.joints.torque_limit
  double power_limit = 1000.0;      // W
  double power_trip_time = 0.005;   // s
};

struct StandUpSettings {
  double duration = 2.0;            // s
  Vec12 pose = Vec12::Zero();       // rad per motor, a1.joints.stand_pose for every leg
  Vec3 kp = Vec3::Zero();           // N m/rad, hip thigh calf
  Vec3 kd = Vec3::Zero();           // N m s/rad
};

// Raw foot sensor value -> newtons: max(0, scale (raw - offset)), per leg FR FL RR RL.
struct FootForceCalibration {
  PerLeg<double> offset{};
  PerLeg<double> scale{1.0, 1.0, 1.0, 1.0};

  double toNewtons(int leg, double raw) const;
  // From two readings per foot: in the air (offset) and with the robot standing still on all four
  // feet, each carrying `load` newtons (m g / 4 for a level stand). Throws ConfigError naming the leg
  // when the two readings are too close to tell apart.
  static FootForceCalibration fromReadings(const PerLeg<double>& raw_air, const PerLeg<double>& raw_stand,
                                           double load);
};

struct SdkPorts {
  int local_port = 8080;
  int robot_port = 8007;
};

struct HardwareSettings {
  WatchdogSettings watchdog;
  LimitSettings limits;
  double passive_kd = 3.0;          // N m s/rad
  double damping_kd = 3.0;          // N m s/rad
  StandUpSettings stand_up;
  FootForceCalibration foot_force;
  SdkPorts sdk;

  // `root` holds the `hardware:` section; an unknown, missing or out-of-range key throws ConfigError
  // naming it (hardware.<section>.<key>).
  static HardwareSettings load(const YAML::Node& root, const RobotParams& params);
  static HardwareSettings loadFile(const std::string& path, const RobotParams& params);
};

}  // namespace adaptive_locomanip
