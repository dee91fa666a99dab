#pragma once
#include <string>

namespace adaptive_locomanip {
namespace test {
inline std::string sourcePath(const std::string& relative) {
  return std::string(ADAPTIVE_LOCOMANIP_SOURCE_DIR) + "/" + relative;
}
}  // namespace test
}  // namespace adaptive_locomanip
