// UnitreeSdkLink against the real unitree_legged_sdk 3.3.x library, over the loopback interface only
// (127.0.0.1, never a robot): a UDP socket stands in for the robot. Built only with UNITREE_SDK_DIR.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>

#include "adaptive_locomanip/hardware/UnitreeSdkLink.h"
#include "unitree_legged_sdk/unitree_legged_sdk.h"

using namespace adaptive_locomanip;

namespace {

// Not the SDK's 8080/8007, so that nothing else on the machine is in the way.
constexpr int kLinkPort = 18080;
constexpr int kRobotPort = 18007;
constexpr int kWaitMs = 500;

class FakeRobot {
 public:
  FakeRobot() {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a = address(kRobotPort);
    EXPECT_EQ(bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
  }
  ~FakeRobot() { close(fd_); }
  static sockaddr_in address(int port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    return a;
  }
  // One datagram, or -1 after kWaitMs.
  ssize_t receive(void* buf, std::size_t size) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, kWaitMs) != 1) return -1;
    return recv(fd_, buf, size, 0);
  }
  void send(const void* buf, std::size_t size) {
    sockaddr_in a = address(kLinkPort);
    sendto(fd_, buf, size, 0, reinterpret_cast<sockaddr*>(&a), sizeof(a));
  }

 private:
  int fd_ = -1;
};

}  // namespace

// The SDK library encodes its own datagram (not comm.h's structs), so only what comm.h fixes is checked:
// one datagram per write, all of one size, to the given address and port, starting with levelFlag =
// LOWLEVEL.
TEST(UnitreeSdkLinkLoopback, EachWriteSendsOneLowLevelDatagramToTheGivenAddress) {
  FakeRobot robot;
  SdkPorts ports;
  ports.local_port = kLinkPort;
  ports.robot_port = kRobotPort;
  UnitreeSdkLink link(SdkLinkSettings::make("127.0.0.1", ports), FootForceCalibration{});
  LowCmd cmd;
  cmd.motor[4] = {0.9, 0.5, 40.0, 4.0, -2.25};  // FL_1
  unsigned char packet[4096];
  ssize_t first = 0;
  for (int k = 0; k < 3; ++k) {
    link.write(cmd);
    const ssize_t n = robot.receive(packet, sizeof(packet));
    ASSERT_GT(n, 0) << "no datagram for write " << k;
    if (k == 0) first = n;
    EXPECT_EQ(n, first);
    EXPECT_EQ(packet[0], UNITREE_LEGGED_SDK::LOWLEVEL);
  }
  std::printf("[sdk] low-level datagram: %zd bytes (comm.h's LowCmd struct: %zu)\n", first,
              sizeof(UNITREE_LEGGED_SDK::LowCmd));
  EXPECT_EQ(robot.receive(packet, sizeof(packet)), -1) << "more datagrams than writes";
}

TEST(UnitreeSdkLinkLoopback, ReadDoesNotBlockWithoutARobotAndItsTimeStandsStill) {
  // Another local port: the SDK's UDP does not release its port when destroyed (a second bind to the
  // same port in one process fails and the SDK exits).
  SdkPorts ports;
  ports.local_port = kLinkPort + 1;
  ports.robot_port = kRobotPort;
  UnitreeSdkLink link(SdkLinkSettings::make("127.0.0.1", ports), FootForceCalibration{});
  const LowState a = link.read();
  const LowState b = link.read();
  EXPECT_EQ(a.time, b.time);  // nothing received: the bridge's state watchdog fires
}
