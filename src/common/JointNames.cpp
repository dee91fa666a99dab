#include "adaptive_locomanip/common/JointNames.h"

#include "adaptive_locomanip/common/ConfigError.h"

namespace adaptive_locomanip {

const std::vector<std::string>& sdkJointNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    const char* parts[kJointsPerLeg] = {"hip", "thigh", "calf"};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (const char* part : parts) n.push_back(std::string(legName(leg)) + "_" + part + "_joint");
    }
    return n;
  }();
  return names;
}

std::array<int, kNumJoints> jointIndicesByName(const std::vector<std::string>& names, const std::string& field) {
  const std::vector<std::string>& wanted = sdkJointNames();
  std::array<int, kNumJoints> index;
  for (int i = 0; i < kNumJoints; ++i) {
    index[i] = -1;
    // Senders in SDK order hit at j == i at once.
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::size_t j = (static_cast<std::size_t>(i) + k) % names.size();
      if (names[j] != wanted[i]) continue;
      if (index[i] >= 0) throw ConfigError(field, "joint " + wanted[i] + " listed twice");
      index[i] = static_cast<int>(j);
    }
    if (index[i] < 0) {
      throw ConfigError(field, "no joint " + wanted[i] + (names.empty() ? " (the message has no joint names)" : ""));
    }
  }
  return index;
}

}  // namespace adaptive_locomanip
