#include <arpa/inet.h>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/hardware/UnitreeSdkLink.h"

namespace adaptive_locomanip {

SdkLinkSettings SdkLinkSettings::make(const std::string& robot_ip, const SdkPorts& ports) {
  if (robot_ip.empty()) throw ConfigError("robot_ip", "required (no default robot address), e.g. robot_ip:=192.168.123.10");
  in_addr addr{};
  if (inet_pton(AF_INET, robot_ip.c_str(), &addr) != 1) {
    throw ConfigError("robot_ip", "'" + robot_ip + "' is not a dotted IPv4 address");
  }
  SdkLinkSettings s;
  s.robot_ip = robot_ip;
  s.local_port = ports.local_port;
  s.robot_port = ports.robot_port;
  return s;
}

}  // namespace adaptive_locomanip
