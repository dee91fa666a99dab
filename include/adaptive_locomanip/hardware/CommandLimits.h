#pragma once
// Limits every command to the robot gets in StandUp and Walk (in the spirit of the SDK's
// Safety::PositionLimit and PowerProtect, whose implementations are not public):
//  - position targets kept joint_margin inside a1.joints' ranges;
//  - the torque the motor would produce at the measured state, kp (q - q_m) + kd (dq - dq_m) + tau, at
//    most torque_limit: tau is clamped to the limit, then, if the predicted total still exceeds it,
//    kp, kd and tau are scaled by the same factor so that it equals the limit (the direction is kept and
//    the torque falls as the error does; shifting tau alone could reverse it once the error shrinks);
//  - the mechanical power sum_i |tau_i dq_m,i| of the limited command (PowerGuard).
#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/hardware/HardwareSettings.h"

namespace adaptive_locomanip {

struct LimitReport {
  int position_clamps = 0;  // motors whose position target was moved into the range
  int torque_clamps = 0;    // motors whose torque was limited
  double power = 0.0;       // W, sum_i |tau_i dq_m,i| after the limits
};

// The torque a motor produces for command `m` at measured position q and velocity dq (SDK LowCmd
// semantics, before the motor's own saturation).
double predictedTorque(const MotorCmd& m, double q, double dq);

// The reason naming the first non-finite field of `cmd` (motor index, field), or "" when all are finite.
std::string nonFiniteField(const LowCmd& cmd);
// The same for the parts of the robot state the bridge reads (q, dq, imu_quat).
std::string nonFiniteField(const LowState& state);

class CommandLimiter {
 public:
  explicit CommandLimiter(const LimitSettings& settings);
  // `cmd` and `state` must be finite (check with nonFiniteField first).
  LowCmd apply(const LowCmd& cmd, const LowState& state, LimitReport* report) const;

 private:
  LimitSettings settings_;
};

// Trips when the power has stayed above power_limit for power_trip_time (time on the caller's clock).
class PowerGuard {
 public:
  explicit PowerGuard(const LimitSettings& settings);
  // True at the first call where the power has been over the limit since at least power_trip_time ago.
  bool update(double now, double power);
  void reset() { over_ = false; }

 private:
  LimitSettings settings_;
  bool over_ = false;
  double over_since_ = 0.0;
};

}  // namespace adaptive_locomanip
