// scripts/plot_scenario: a figure from a run's output folder, and a one-line refusal (exit 2) of a folder
// that is not one.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "../common/RunCommand.h"
#include "../common/TestPaths.h"

using namespace adaptive_locomanip;
namespace fs = std::filesystem;

namespace {
fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("al_plot_test_" + std::to_string(getpid())) / name;
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(PlotScenario, DrawsAPngFromARunAndRefusesAFolderWithoutOne) {
  const fs::path runner = test::toolPath("run_scenario");
  if (!fs::exists(runner)) GTEST_SKIP() << "run_scenario not built next to the test";
  const fs::path dir = tempDir("run");
  const fs::path scenario = dir / "short_trot.yaml";
  std::ofstream(scenario) << "name: short_trot\nduration: 1.5\ncommand: [{t: 0.0, vx: 0.0}, {t: 0.6, vx: 0.3}]\n";
  const test::CommandResult run =
      test::runCommand(runner.string() + " " + scenario.string() + " --out " + (dir / "out").string() + " --quiet 2>&1");
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const std::string plot = "/usr/bin/python3 " + test::sourcePath("scripts/plot_scenario") + " ";
  const fs::path png = dir / "plot.png";
  const test::CommandResult ok = test::runCommand(plot + (dir / "out").string() + " --out " + png.string() + " 2>&1");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  ASSERT_TRUE(fs::exists(png)) << ok.output;
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_GT(fs::file_size(png), 10000u);

  const fs::path empty = tempDir("empty");
  const test::CommandResult bad = test::runCommand(plot + empty.string() + " 2>&1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("no metrics.json"), std::string::npos) << bad.output;
  EXPECT_EQ(std::count(bad.output.begin(), bad.output.end(), '\n'), 1) << bad.output;
}
