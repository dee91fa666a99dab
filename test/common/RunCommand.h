#pragma once
// Running the package's own command-line tools from a test.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace adaptive_locomanip {
namespace test {

// A tool built by this package: catkin puts the tools and the test binaries in the same folder.
inline std::filesystem::path toolPath(const std::string& name) {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path() / name;
}

struct CommandResult {
  int exit_code = -1;  // -1: not started, or ended by a signal
  std::string output;  // whatever the command wrote where `command` sends it (add 2>&1 for stderr)
};

inline CommandResult runCommand(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof(buf), pipe)) r.output += buf;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace test
}  // namespace adaptive_locomanip
