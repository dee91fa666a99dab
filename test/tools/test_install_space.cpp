// `catkin_make install` (part of `make build`) yields a package that runs without the source tree: no
// file under the install space names the source folder, the installed runner runs a scenario from the
// installed share folder, and the installed launch files run a scenario through the ROS graph with only
// the install space on the ROS paths.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../common/RunCommand.h"

using namespace adaptive_locomanip;
namespace fs = std::filesystem;

namespace {

const fs::path kInstall = ADAPTIVE_LOCOMANIP_INSTALL_DIR;
const fs::path kShare = kInstall / "share" / "adaptive_locomanip";

bool fileContains(const fs::path& p, const std::string& needle) {
  std::ifstream in(p, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return data.find(needle) != std::string::npos;
}

// A short standing scenario outside both trees: the robot model and every config come from the
// installed share folder (the runner's defaults).
fs::path shortScenario(const std::string& name, double duration) {
  const fs::path dir = fs::temp_directory_path() / ("al_install_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / (name + ".yaml");
  std::ofstream(p) << "name: " << name << "\nduration: " << duration << "\ngait: stand\n";
  return p;
}

// A shell that sees only the install space: a fresh environment with the install space's setup sourced.
std::string inInstallSpace(const std::string& command) {
  return "env -i HOME=/tmp PATH=/usr/bin:/bin bash -c 'source " + (kInstall / "setup.bash").string() + " && " +
         command + "' 2>&1";
}

}  // namespace

TEST(InstallSpace, HasTheToolsNodesAndData) {
  ASSERT_TRUE(fs::exists(kInstall / "setup.bash")) << "no install space at " << kInstall << ": run make build";
  for (const char* exe : {"run_scenario", "bench_mpc", "graph_manager_node", "sim_node", "mpc_node"}) {
    EXPECT_TRUE(fs::exists(kInstall / "lib" / "adaptive_locomanip" / exe)) << exe;
  }
  for (const char* f : {"config/controller.yaml", "config/a1.yaml", "config/sim.yaml", "mjcf/a1.xml", "urdf/a1.urdf",
                        "launch/scenario.launch", "package.xml", "nodelet_plugins.xml"}) {
    EXPECT_TRUE(fs::exists(kShare / f)) << f;
  }
}

TEST(InstallSpace, NoInstalledFileNamesTheSourceTree) {
  // The package's own source folders, by both the names CMake and the file system give them. (Here the
  // catkin workspace lives inside the source folder, so its own paths, which catkin writes into setup
  // files and .pyc files, share the prefix: only the package's folders are looked for.)
  const std::string real = fs::weakly_canonical(ADAPTIVE_LOCOMANIP_SOURCE_DIR).string();
  const std::string link = ADAPTIVE_LOCOMANIP_SOURCE_DIR;
  std::vector<std::string> needles;
  for (const std::string& root : {real, link}) {
    for (const char* dir : {"config", "mjcf", "urdf", "launch", "src", "include", "scripts", "test", "rviz"}) {
      needles.push_back(root + "/" + dir + "/");
    }
  }
  int scanned = 0;
  for (const auto& e : fs::recursive_directory_iterator(kInstall)) {
    if (!e.is_regular_file()) continue;
    ++scanned;
    for (const auto& n : needles) EXPECT_FALSE(fileContains(e.path(), n)) << e.path() << " names " << n;
  }
  EXPECT_GT(scanned, 20);
}

TEST(InstallSpace, TheInstalledRunnerRunsAnInstalledScenario) {
  const fs::path scenario = shortScenario("stand", 1.0);
  const fs::path out = scenario.parent_path() / "out";
  const test::CommandResult r =
      test::runCommand(inInstallSpace((kInstall / "lib/adaptive_locomanip/run_scenario").string() + " " +
                                      scenario.string() + " --out " + out.string() + " --quiet"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fileContains(out / "metrics.json", "\"completed\": true")) << r.output;
}

TEST(InstallSpace, TheInstalledLaunchRunsTheGraph) {
  const fs::path scenario = shortScenario("stand", 1.0);
  const fs::path out = scenario.parent_path() / "graph_out";
  const int port = 12000 + getpid() % 2000;  // a master of its own, away from rostest's
  const test::CommandResult r = test::runCommand(inInstallSpace(
      "export ROS_HOME=" + (scenario.parent_path() / "ros_home").string() +
      " ROS_MASTER_URI=http://localhost:" + std::to_string(port) +
      " && echo ROS_PACKAGE_PATH=$ROS_PACKAGE_PATH && rospack find adaptive_locomanip"
      " && timeout 120 roslaunch -p " + std::to_string(port) + " adaptive_locomanip scenario.launch scenario:=" +
      scenario.string() + " out:=" + out.string()));
  EXPECT_NE(r.output.find(kShare.string()), std::string::npos) << "rospack did not find the installed package:\n"
                                                               << r.output;
  EXPECT_TRUE(fileContains(out / "metrics.json", "\"completed\": true")) << r.output.substr(0, 4000);
}
