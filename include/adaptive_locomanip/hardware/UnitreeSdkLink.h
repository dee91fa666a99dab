#pragma once
// RobotIo over unitree_legged_sdk 3.3.x, LOWLEVEL UDP (the A1's SDK). SdkLinkSettings is SDK-free and
// always built; UnitreeSdkLink itself is compiled only when CMake finds the SDK (UNITREE_SDK_DIR), into
// the library adaptive_locomanip_unitree_sdk, which defines ADAPTIVE_LOCOMANIP_HAVE_UNITREE_SDK.
#include <memory>
#include <string>

#include "adaptive_locomanip/hardware/HardwareSettings.h"
#include "adaptive_locomanip/sim/RobotIo.h"

namespace adaptive_locomanip {

struct SdkLinkSettings {
  std::string robot_ip;  // required: there is no default robot address (not even the SDK's 192.168.123.10)
  int local_port = 8080;
  int robot_port = 8007;

  // Throws ConfigError("robot_ip", ...) when `robot_ip` is empty or not a dotted IPv4 address.
  static SdkLinkSettings make(const std::string& robot_ip, const SdkPorts& ports);
};

class UnitreeSdkLink : public RobotIo {
 public:
  UnitreeSdkLink(const SdkLinkSettings& settings, const FootForceCalibration& feet);
  ~UnitreeSdkLink() override;

  // The robot's latest LowState (UDP::Recv + GetRecv, as unitree_guide's IOSDK does after each send);
  // `time` is LowState.tick unwrapped (unitree::TickClock), so it stops advancing when the robot goes
  // silent and the bridge's state watchdog fires.
  LowState read() const override;
  // Sends `cmd` (UDP::SetSend + Send), motors in servo mode, levelFlag LOWLEVEL.
  void write(const LowCmd& cmd) override;
  // Nothing to do: write() has sent the command and the robot runs on its own clock; the next read()
  // receives its answer.
  void advance() override;
  double time() const override;  // the last read() state's time

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adaptive_locomanip
