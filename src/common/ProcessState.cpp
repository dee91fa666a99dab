#include "adaptive_locomanip/common/ProcessState.h"

#include <fstream>
#include <string>

namespace adaptive_locomanip {

ProcessState processState(int pid) {
  if (pid <= 0) return ProcessState::Gone;
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(f, line)) return ProcessState::Gone;
  // "pid (comm) S ...": comm may hold spaces and parentheses, the state follows the last ')'.
  const std::size_t close = line.rfind(')');
  if (close == std::string::npos || close + 2 >= line.size()) return ProcessState::Gone;
  const char state = line[close + 2];
  if (state == 'Z' || state == 'X' || state == 'x') return ProcessState::Gone;
  if (state == 'T' || state == 't') return ProcessState::Stopped;
  return ProcessState::Running;
}

const char* processStateName(ProcessState s) {
  switch (s) {
    case ProcessState::Gone: return "gone";
    case ProcessState::Stopped: return "stopped";
    case ProcessState::Running: return "running";
  }
  return "unknown";
}

}  // namespace adaptive_locomanip
