#pragma once
// The seam between controllers and a robot (the ros_control RobotHW idea): the MuJoCo sim (stepped in
// lockstep by the runner and sim_node, or at 1 kHz of wall clock by unitree_bridge_node link:=sim) and the
// unitree_legged_sdk link (unitree_bridge_node link:=sdk) implement it; no controller knows which it talks to.
#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

class RobotIo {
 public:
  virtual ~RobotIo() = default;
  virtual LowState read() const = 0;          // the newest state the robot reported
  virtual void write(const LowCmd& cmd) = 0;  // held until the next write
  // One control period passes: the sim takes one physics step; a hardware link sends the held command and
  // receives the next state (the robot itself does not wait). Throws std::runtime_error when the link or
  // the simulation fails.
  virtual void advance() = 0;
  virtual double time() const = 0;  // s, the robot's clock at read()'s state
};

}  // namespace adaptive_locomanip
