// config/hardware.yaml through the strict loader: the shipped file loads; an unknown, missing or
// out-of-range key is refused naming it.
#include <gtest/gtest.h>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/hardware/HardwareSettings.h"

using namespace adaptive_locomanip;

namespace {

class HardwareSettingsTest : public ::testing::Test {
 protected:
  RobotParams params_ = RobotParams::load(test::sourcePath("config/a1.yaml"));
  YAML::Node shipped() const { return yaml::loadFile(test::sourcePath("config/hardware.yaml")); }

  void expectRefused(const YAML::Node& root, const std::string& field) const {
    try {
      HardwareSettings::load(root, params_);
      ADD_FAILURE() << "accepted a bad hardware config, expected an error naming " << field;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  }
};

}  // namespace

TEST_F(HardwareSettingsTest, ShippedFileLoadsWithTheRobotsJointData) {
  const HardwareSettings s = HardwareSettings::load(shipped(), params_);
  EXPECT_DOUBLE_EQ(s.watchdog.command_timeout, 0.010);
  EXPECT_DOUBLE_EQ(s.watchdog.state_timeout, 0.010);
  EXPECT_DOUBLE_EQ(s.limits.torque_limit, params_.torque_limit);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(s.limits.joint_min[3 * leg + j], params_.joint_min[j]);
      EXPECT_EQ(s.limits.joint_max[3 * leg + j], params_.joint_max[j]);
      EXPECT_EQ(s.stand_up.pose[3 * leg + j], params_.stand_pose[j]);
    }
  }
  EXPECT_EQ(s.sdk.local_port, 8080);
  EXPECT_EQ(s.sdk.robot_port, 8007);
}

TEST_F(HardwareSettingsTest, BadKeysAreRefusedNamingThem) {
  YAML::Node n = shipped();
  n["hardware"]["watchdog"]["command_timout"] = 0.01;  // a typo
  expectRefused(n, "hardware.watchdog.command_timout");

  n = shipped();
  n["hardware"]["watchdog"].remove("state_timeout");
  expectRefused(n, "hardware.watchdog.state_timeout");

  n = shipped();
  n["hardware"]["limits"]["power_limit"] = -5.0;
  expectRefused(n, "hardware.limits.power_limit");

  n = shipped();
  n["hardware"]["stand_up"]["kp"] = std::vector<double>{60.0, 40.0};
  expectRefused(n, "hardware.stand_up.kp");

  n = shipped();
  n["hardware"]["foot_force"]["scale"] = std::vector<double>{1.0, 0.0, 1.0, 1.0};
  expectRefused(n, "hardware.foot_force.scale");

  n = shipped();
  n["hardware"]["sdk"]["robot_ip"] = "192.168.123.10";  // the address is a launch argument, never config
  expectRefused(n, "hardware.sdk.robot_ip");

  n = shipped();
  n["hardware"]["watchdog"]["command_timeout"] = ".nan";
  expectRefused(n, "hardware.watchdog.command_timeout");
}

TEST_F(HardwareSettingsTest, AMarginBeyondAQuarterOfTheHipRangeIsRefused) {
  // At most a quarter of the narrowest range (the hip's 1.61 rad).
  YAML::Node n = shipped();
  n["hardware"]["limits"]["joint_margin"] = 0.45;
  expectRefused(n, "hardware.limits.joint_margin");
}
