#pragma once
// Core LowCmd/LowState <-> the unitree_legged_sdk 3.3.x low-level layout. Templates over the layout
// type, so the same code fills the SDK's own structs (UNITREE_LEGGED_SDK::LowCmd/LowState, plain arrays)
// and our UnitreeLowCmd/UnitreeLowState messages (the same field names): nothing here includes either.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/hardware/HardwareSettings.h"

namespace adaptive_locomanip {
namespace unitree {

constexpr int kMotorSlots = 20;          // motorCmd[20] / motorState[20] (comm.h); the A1 uses 12
constexpr std::uint8_t kLowLevel = 0xff;   // comm.h LOWLEVEL
constexpr std::uint8_t kServoMode = 0x0A;  // MotorCmd.mode set by the SDK's UDP::InitCmdData and
                                           // unitree_guide for every commanded motor
constexpr double kTickPeriod = 1e-6;     // s per LowState.tick ("unit: us", comm.h)

// The SDK's array index of our motor 3 leg + joint. quadruped.h: FR_ 0, FL_ 1, RR_ 2, RL_ 3 and
// FR_0..FR_2 = 0..2, FL_0.. = 3.., RR_0.. = 6.., RL_0..RL_2 = 9..11 (0 hip, 1 thigh, 2 calf): the same
// order as ours (Types.h), so the map is the identity; it is still spelt out and tested once.
constexpr std::array<int, kNumJoints> kSdkIndex = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
constexpr int sdkIndex(int motor) { return kSdkIndex[motor]; }

// LowState.tick (uint32 us, wraps every 2^32 us = 71.6 min) -> seconds that keep increasing: each
// tick's difference to the previous one is taken modulo 2^32 and accumulated.
class TickClock {
 public:
  double seconds(std::uint32_t tick) {
    if (!started_) {
      started_ = true;
      total_ = tick;
    } else {
      total_ += static_cast<std::uint32_t>(tick - last_);
    }
    last_ = tick;
    return static_cast<double>(total_) * kTickPeriod;
  }

 private:
  bool started_ = false;
  std::uint32_t last_ = 0;
  std::uint64_t total_ = 0;
};

template <class SdkLowState>
LowState lowStateFrom(const SdkLowState& in, const FootForceCalibration& feet, double time) {
  LowState s;
  s.time = time;
  s.imu_quat = Quat(in.imu.quaternion[0], in.imu.quaternion[1], in.imu.quaternion[2], in.imu.quaternion[3]);
  for (int k = 0; k < 3; ++k) {
    s.gyro[k] = in.imu.gyroscope[k];
    s.accel[k] = in.imu.accelerometer[k];
  }
  for (int i = 0; i < kNumJoints; ++i) {
    const auto& m = in.motorState[sdkIndex(i)];
    s.q[i] = m.q;
    s.dq[i] = m.dq;
    s.tau[i] = m.tauEst;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) s.foot_force[leg] = feet.toNewtons(leg, in.footForce[leg]);
  return s;
}

// The inverse for a simulated robot that speaks the SDK layout: foot forces back to raw counts
// (rounded, saturated to int16), the time to a wrapped microsecond tick.
template <class SdkLowState>
void toLayout(const LowState& s, const FootForceCalibration& feet, SdkLowState* out) {
  out->levelFlag = kLowLevel;
  out->imu.quaternion[0] = s.imu_quat.w();
  out->imu.quaternion[1] = s.imu_quat.x();
  out->imu.quaternion[2] = s.imu_quat.y();
  out->imu.quaternion[3] = s.imu_quat.z();
  for (int k = 0; k < 3; ++k) {
    out->imu.gyroscope[k] = s.gyro[k];
    out->imu.accelerometer[k] = s.accel[k];
  }
  for (int i = 0; i < kNumJoints; ++i) {
    auto& m = out->motorState[sdkIndex(i)];
    m.mode = kServoMode;
    m.q = s.q[i];
    m.dq = s.dq[i];
    m.tauEst = s.tau[i];
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double raw = feet.offset[leg] + s.foot_force[leg] / feet.scale[leg];
    const double lim = std::numeric_limits<std::int16_t>::max();
    out->footForce[leg] = static_cast<std::int16_t>(std::lround(std::fmax(-lim - 1.0, std::fmin(lim, raw))));
  }
  const double ticks = std::fmod(std::round(s.time / kTickPeriod), 4294967296.0);
  out->tick = static_cast<std::uint32_t>(ticks < 0.0 ? ticks + 4294967296.0 : ticks);
}

// Fills motorCmd[0..11] (servo mode) and levelFlag; leaves every other field as it was (the SDK's
// UDP::InitCmdData fills them once).
template <class SdkLowCmd>
void toLayout(const LowCmd& cmd, SdkLowCmd* out) {
  out->levelFlag = kLowLevel;
  for (int i = 0; i < kNumJoints; ++i) {
    const MotorCmd& c = cmd.motor[i];
    auto& m = out->motorCmd[sdkIndex(i)];
    m.mode = kServoMode;
    m.q = c.q;
    m.dq = c.dq;
    m.Kp = c.kp;
    m.Kd = c.kd;
    m.tau = c.tau;
  }
}

template <class SdkLowCmd>
LowCmd lowCmdFrom(const SdkLowCmd& in) {
  LowCmd cmd;
  for (int i = 0; i < kNumJoints; ++i) {
    const auto& m = in.motorCmd[sdkIndex(i)];
    MotorCmd& c = cmd.motor[i];
    c.q = m.q;
    c.dq = m.dq;
    c.kp = m.Kp;
    c.kd = m.Kd;
    c.tau = m.tau;
  }
  return cmd;
}

}  // namespace unitree
}  // namespace adaptive_locomanip
