#include "adaptive_locomanip/sim/SimSettings.h"

#include <cmath>
#include <set>
#include <sstream>

#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace {

// A latency within this fraction of a step of a whole number of steps counts as that number.
constexpr double kLatencyStepTolerance = 1e-6;
constexpr double kMaxLatency = 1.0;  // s; far beyond any real bus, and a FIFO of 1000 commands
constexpr int kMaxSeed = std::numeric_limits<int>::max();

using yaml::checkKeys;

double nonNegative(const YAML::Node& node, const std::string& prefix, const std::string& key) {
  return yaml::getDouble(node, prefix, key, 0.0, yaml::kInf);
}

std::string str(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

int SimSettings::latencySteps() const { return static_cast<int>(std::lround(command_latency / timestep)); }

SimSettings SimSettings::load(const YAML::Node& node, const std::string& prefix, double timestep) {
  SimSettings s;
  s.timestep = timestep;
  checkKeys(node, prefix, {"sensor_noise", "seed", "command_latency", "motor", "imu", "encoder", "foot_force"});
  s.sensor_noise = yaml::getBool(node, prefix, "sensor_noise");
  s.seed = static_cast<std::uint64_t>(yaml::getInt(node, prefix, "seed", 0, kMaxSeed));

  const std::string latencyName = yaml::join(prefix, "command_latency");
  s.command_latency = yaml::getDouble(node, prefix, "command_latency");
  const double steps = s.command_latency / timestep;
  if (!(s.command_latency > 0.0) || std::lround(steps) < 1 ||
      std::abs(steps - std::lround(steps)) > kLatencyStepTolerance) {
    throw ConfigError(latencyName, "must be a positive multiple of the " + str(timestep) + " s timestep, got " +
                                       str(s.command_latency));
  }
  if (s.command_latency > kMaxLatency) throw ConfigError(latencyName, "must be at most " + str(kMaxLatency) + " s");

  const std::string motorName = yaml::join(prefix, "motor");
  const YAML::Node motor = yaml::child(node, prefix, "motor");
  checkKeys(motor, motorName, {"knee_speed", "no_load_speed"});
  s.motor.knee_speed = nonNegative(motor, motorName, "knee_speed");
  s.motor.no_load_speed = nonNegative(motor, motorName, "no_load_speed");
  if (!(s.motor.no_load_speed > s.motor.knee_speed))
    throw ConfigError(yaml::join(motorName, "no_load_speed"), "must be greater than knee_speed");

  const std::string imuName = yaml::join(prefix, "imu");
  const YAML::Node imu = yaml::child(node, prefix, "imu");
  checkKeys(imu, imuName, {"gyro_noise_density", "gyro_bias_initial", "gyro_bias_walk", "accel_noise_density",
                           "accel_bias_initial", "accel_bias_walk", "orientation_noise", "yaw_drift_walk"});
  ImuNoiseSettings& i = s.noise.imu;
  i.gyro_noise_density = nonNegative(imu, imuName, "gyro_noise_density");
  i.gyro_bias_initial = nonNegative(imu, imuName, "gyro_bias_initial");
  i.gyro_bias_walk = nonNegative(imu, imuName, "gyro_bias_walk");
  i.accel_noise_density = nonNegative(imu, imuName, "accel_noise_density");
  i.accel_bias_initial = nonNegative(imu, imuName, "accel_bias_initial");
  i.accel_bias_walk = nonNegative(imu, imuName, "accel_bias_walk");
  i.orientation_noise = nonNegative(imu, imuName, "orientation_noise");
  i.yaw_drift_walk = nonNegative(imu, imuName, "yaw_drift_walk");

  const std::string encName = yaml::join(prefix, "encoder");
  const YAML::Node enc = yaml::child(node, prefix, "encoder");
  checkKeys(enc, encName, {"position_noise", "resolution"});
  s.noise.encoder.position_noise = nonNegative(enc, encName, "position_noise");
  s.noise.encoder.resolution = nonNegative(enc, encName, "resolution");

  const std::string ffName = yaml::join(prefix, "foot_force");
  const YAML::Node ff = yaml::child(node, prefix, "foot_force");
  checkKeys(ff, ffName, {"noise", "offset", "scale_error"});
  s.noise.foot_force.noise = nonNegative(ff, ffName, "noise");
  s.noise.foot_force.offset = nonNegative(ff, ffName, "offset");
  s.noise.foot_force.scale_error = nonNegative(ff, ffName, "scale_error");
  return s;
}

}  // namespace adaptive_locomanip
