// Compiled only against an unitree_legged_sdk 3.3.x checkout (CMake: UNITREE_SDK_DIR).
#include "adaptive_locomanip/hardware/UnitreeSdkLink.h"

#include <mutex>

#include "adaptive_locomanip/hardware/UnitreeLayout.h"
#include "unitree_legged_sdk/unitree_legged_sdk.h"

namespace adaptive_locomanip {

namespace sdk = UNITREE_LEGGED_SDK;

struct UnitreeSdkLink::Impl {
  Impl(const SdkLinkSettings& s, const FootForceCalibration& f)
      // The constructor that takes an address; UDP(LOWLEVEL) would use the SDK's built-in 192.168.123.10.
      : udp(static_cast<uint16_t>(s.local_port), s.robot_ip.c_str(), static_cast<uint16_t>(s.robot_port),
            sizeof(sdk::LowCmd), sizeof(sdk::LowState)),
        feet(f) {
    // The address-taking constructor knows no level: SwitchLevel(LOWLEVEL) gives it the SDK's own
    // low-level datagram sizes, as UDP(LOWLEVEL) has them (the library's wire format is not comm.h's
    // structs: with their sizeof, GetRecv overflows; test/sdk/sdk_link_loopback.cpp). It sleeps 1 s.
    udp.SwitchLevel(sdk::LOWLEVEL);
    udp.InitCmdData(cmd);
    // InitCmdData copies the UDP object's level, which this constructor leaves at HIGHLEVEL: set the low
    // level explicitly (unitree::toLayout does it on every write as well).
    cmd.levelFlag = sdk::LOWLEVEL;
  }

  sdk::UDP udp;
  FootForceCalibration feet;
  sdk::LowCmd cmd = {};
  sdk::LowState state = {};
  unitree::TickClock clock;
  std::mutex mutex;
};

UnitreeSdkLink::UnitreeSdkLink(const SdkLinkSettings& settings, const FootForceCalibration& feet)
    : impl_(std::make_unique<Impl>(settings, feet)) {}

UnitreeSdkLink::~UnitreeSdkLink() = default;

LowState UnitreeSdkLink::read() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->udp.Recv();
  impl_->udp.GetRecv(impl_->state);
  return unitree::lowStateFrom(impl_->state, impl_->feet, impl_->clock.seconds(impl_->state.tick));
}

void UnitreeSdkLink::write(const LowCmd& cmd) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  unitree::toLayout(cmd, &impl_->cmd);
  impl_->udp.SetSend(impl_->cmd);
  impl_->udp.Send();
}

void UnitreeSdkLink::advance() {}

double UnitreeSdkLink::time() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->clock.seconds(impl_->state.tick);
}

}  // namespace adaptive_locomanip
