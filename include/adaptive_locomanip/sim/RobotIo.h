#pragma once
// The seam between controllers and a robot (the ros_control RobotHW idea): the MuJoCo sim and the
// unitree_legged_sdk bridge both implement it, and no controller knows which one it talks to.
#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

class RobotIo {
 public:
  virtual ~RobotIo() = default;
  virtual LowState read() const = 0;
  virtual void write(const LowCmd& cmd) = 0;
};

}  // namespace adaptive_locomanip
