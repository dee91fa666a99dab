// Core LowCmd/LowState <-> the unitree_legged_sdk 3.3.x low-level layout, on two types with that layout:
// a plain struct shaped as the SDK's comm.h (arrays, float32, int16 feet) and our generated
// UnitreeLowCmd/UnitreeLowState messages. Motor order, foot-force calibration, tick unwrapping, the
// SDK link's settings (no default robot address).
#include <gtest/gtest.h>

#include <cstdint>

#include "adaptive_locomanip/UnitreeLowCmd.h"
#include "adaptive_locomanip/UnitreeLowState.h"
#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/hardware/UnitreeLayout.h"
#include "adaptive_locomanip/hardware/UnitreeSdkLink.h"

using namespace adaptive_locomanip;

namespace {

// The fields of comm.h's LowCmd/LowState (3.3.x) that the conversions touch, with the SDK's types.
struct SdkMotorCmd {
  std::uint8_t mode;
  float q, dq, tau, Kp, Kd;
};
struct SdkMotorState {
  std::uint8_t mode;
  float q, dq, ddq, tauEst;
};
struct SdkImu {
  float quaternion[4], gyroscope[3], accelerometer[3], rpy[3];
};
struct SdkLowCmd {
  std::uint8_t levelFlag;
  SdkMotorCmd motorCmd[20];
};
struct SdkLowState {
  std::uint8_t levelFlag;
  SdkImu imu;
  SdkMotorState motorState[20];
  std::int16_t footForce[4];
  std::uint32_t tick;
};

// Values exact in float32, distinct per motor and field.
LowCmd sampleCommand() {
  LowCmd c;
  for (int i = 0; i < kNumJoints; ++i) {
    c.motor[i] = {0.125 * i - 1.0, 0.5 * i, 2.0 * i, 0.25 * i, -0.75 * i};
  }
  return c;
}

LowState sampleState() {
  LowState s;
  s.time = 12.345678;
  s.imu_quat = Quat(0.5, 0.5, -0.5, 0.5);
  s.gyro = Vec3(0.25, -0.5, 1.0);
  s.accel = Vec3(0.125, 0.0, 9.75);
  for (int i = 0; i < kNumJoints; ++i) {
    s.q[i] = 0.0625 * i;
    s.dq[i] = -0.5 * i;
    s.tau[i] = 0.25 * i;
  }
  s.foot_force = {0.0, 20.0, 40.0, 60.0};
  return s;
}

void expectSameCommand(const LowCmd& a, const LowCmd& b) {
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(a.motor[i].q, b.motor[i].q) << i;
    EXPECT_EQ(a.motor[i].dq, b.motor[i].dq) << i;
    EXPECT_EQ(a.motor[i].kp, b.motor[i].kp) << i;
    EXPECT_EQ(a.motor[i].kd, b.motor[i].kd) << i;
    EXPECT_EQ(a.motor[i].tau, b.motor[i].tau) << i;
  }
}

FootForceCalibration calibration() {
  FootForceCalibration c;
  c.offset = {10.0, -20.0, 0.0, 5.0};
  c.scale = {0.5, 2.0, 1.0, 0.25};
  return c;
}

}  // namespace

TEST(UnitreeLayout, MotorOrderIsTheSdksFrFlRrRlHipThighCalf) {
  // unitree_legged_sdk quadruped.h: FR_0 = 0, FR_2 = 2, FL_0 = 3, FL_1 = 4, RR_0 = 6, RL_0 = 9, RL_2 = 11.
  EXPECT_EQ(unitree::sdkIndex(3 * FR + 0), 0);
  EXPECT_EQ(unitree::sdkIndex(3 * FR + 2), 2);
  EXPECT_EQ(unitree::sdkIndex(3 * FL + 0), 3);
  EXPECT_EQ(unitree::sdkIndex(3 * FL + 1), 4);
  EXPECT_EQ(unitree::sdkIndex(3 * RR + 0), 6);
  EXPECT_EQ(unitree::sdkIndex(3 * RL + 0), 9);
  EXPECT_EQ(unitree::sdkIndex(3 * RL + 2), 11);
  // FL's thigh command lands in motorCmd[FL_1] and nowhere else.
  LowCmd c;
  c.motor[3 * FL + 1].tau = 7.0;
  SdkLowCmd sdk{};
  unitree::toLayout(c, &sdk);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(sdk.motorCmd[k].tau, k == 4 ? 7.0f : 0.0f) << k;
}

TEST(UnitreeLayout, CommandFillsServoModeAndLowLevelAndRoundTrips) {
  const LowCmd c = sampleCommand();
  SdkLowCmd sdk{};
  unitree::toLayout(c, &sdk);
  EXPECT_EQ(sdk.levelFlag, 0xff);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(sdk.motorCmd[k].mode, 0x0A);
  for (int k = 12; k < 20; ++k) EXPECT_EQ(sdk.motorCmd[k].mode, 0) << "unused slots stay as they were";
  EXPECT_EQ(sdk.motorCmd[5].Kp, 10.0f);
  expectSameCommand(unitree::lowCmdFrom(sdk), c);

  UnitreeLowCmd msg;
  unitree::toLayout(c, &msg);
  EXPECT_EQ(msg.levelFlag, 0xff);
  EXPECT_EQ(msg.motorCmd[11].Kd, 2.75f);
  expectSameCommand(unitree::lowCmdFrom(msg), c);
}

TEST(UnitreeLayout, StateRoundTripsThroughTheMessage) {
  const FootForceCalibration cal = calibration();
  const LowState s = sampleState();
  UnitreeLowState msg;
  unitree::toLayout(s, cal, &msg);
  EXPECT_EQ(msg.tick, 12345678u);
  EXPECT_EQ(msg.imu.quaternion[0], 0.5f);  // w first (comm.h: "(w,x,y,z)")
  EXPECT_EQ(msg.imu.quaternion[2], -0.5f);
  // Raw = offset + N / scale: 10, -10, 40, 245.
  EXPECT_EQ(msg.footForce[0], 10);
  EXPECT_EQ(msg.footForce[1], -10);
  EXPECT_EQ(msg.footForce[2], 40);
  EXPECT_EQ(msg.footForce[3], 245);
  const LowState back = unitree::lowStateFrom(msg, cal, s.time);
  EXPECT_EQ(back.time, s.time);
  EXPECT_EQ(back.imu_quat.coeffs(), s.imu_quat.coeffs());
  EXPECT_EQ(back.gyro, s.gyro);
  EXPECT_EQ(back.accel, s.accel);
  EXPECT_EQ(back.q, s.q);
  EXPECT_EQ(back.dq, s.dq);
  EXPECT_EQ(back.tau, s.tau);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_DOUBLE_EQ(back.foot_force[leg], s.foot_force[leg]) << leg;
}

TEST(UnitreeLayout, SdkStateMapsMotorsAndCalibratesTheFeet) {
  SdkLowState sdk{};
  sdk.imu.quaternion[0] = 1.0f;
  sdk.motorState[4].q = 0.75f;   // FL_1
  sdk.motorState[11].dq = -2.0f;  // RL_2
  sdk.motorState[6].tauEst = 3.5f;  // RR_0
  sdk.footForce[0] = 110;   // FR: 0.5 (110 - 10) = 50 N
  sdk.footForce[1] = -30;   // FL: 2 (-30 + 20) = -20 -> 0 N (a contact force is not negative)
  sdk.footForce[2] = 0;     // RR: 0 N
  sdk.footForce[3] = 405;   // RL: 0.25 (405 - 5) = 100 N
  const LowState s = unitree::lowStateFrom(sdk, calibration(), 1.0);
  EXPECT_EQ(s.q[3 * FL + 1], 0.75);
  EXPECT_EQ(s.dq[3 * RL + 2], -2.0);
  EXPECT_EQ(s.tau[3 * RR + 0], 3.5);
  EXPECT_EQ(s.q.cwiseAbs().sum(), 0.75);
  EXPECT_DOUBLE_EQ(s.foot_force[FR], 50.0);
  EXPECT_DOUBLE_EQ(s.foot_force[FL], 0.0);
  EXPECT_DOUBLE_EQ(s.foot_force[RR], 0.0);
  EXPECT_DOUBLE_EQ(s.foot_force[RL], 100.0);
}

TEST(UnitreeLayout, CalibrationFromInAirAndStandingReadings) {
  // A 12.45 kg robot standing level: 30.5 N per foot. FR reads 20 in the air and 81 standing: 61 raw
  // units for 30.5 N, 0.5 N per unit.
  const double load = 30.5;
  const FootForceCalibration c = FootForceCalibration::fromReadings({20, 0, -10, 5}, {81, 30.5, 51, 127}, load);
  EXPECT_DOUBLE_EQ(c.offset[FR], 20.0);
  EXPECT_DOUBLE_EQ(c.scale[FR], 0.5);
  EXPECT_DOUBLE_EQ(c.scale[FL], 1.0);
  EXPECT_DOUBLE_EQ(c.toNewtons(RL, 127), load);
  EXPECT_DOUBLE_EQ(c.toNewtons(RR, -10), 0.0);
  try {
    FootForceCalibration::fromReadings({0, 0, 7, 0}, {10, 10, 7, 10}, load);
    ADD_FAILURE() << "accepted a foot that reads the same in the air and standing";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "foot_force.RR");
  }
}

TEST(UnitreeLayout, TickClockUnwrapsTheMicrosecondCounter) {
  unitree::TickClock clock;
  EXPECT_DOUBLE_EQ(clock.seconds(4294967000u), 4294.967);
  EXPECT_DOUBLE_EQ(clock.seconds(4294967000u), 4294.967);  // no new packet: the time stands still
  EXPECT_DOUBLE_EQ(clock.seconds(704u), 4294.968);          // 2^32 + 704 us: wrapped
  EXPECT_DOUBLE_EQ(clock.seconds(1704u), 4294.969);
}

TEST(UnitreeLayout, SdkLinkNeedsAnExplicitRobotAddress) {
  const SdkPorts ports;
  for (const char* bad : {"", "robot", "192.168.123", "192.168.123.300"}) {
    try {
      SdkLinkSettings::make(bad, ports);
      ADD_FAILURE() << "accepted robot_ip '" << bad << "'";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), "robot_ip");
    }
  }
  const SdkLinkSettings s = SdkLinkSettings::make("127.0.0.1", ports);
  EXPECT_EQ(s.robot_ip, "127.0.0.1");
  EXPECT_EQ(s.local_port, 8080);
  EXPECT_EQ(s.robot_port, 8007);
}
