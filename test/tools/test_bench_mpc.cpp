// scripts/bench_mpc as CONTRACT.md describes it: run on a few recorded problems, its --json line carries
// both paths' statistics and the force difference; bad options end with exit 2 and one line naming the
// option. Nothing here times anything: the numbers are checked for shape and consistency only.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "../common/RunCommand.h"
#include "../common/TestPaths.h"

using namespace adaptive_locomanip;

namespace {

struct RunResult {
  int exit_code = -1;
  std::vector<std::string> lines;  // stdout and stderr, in order
};

RunResult runBench(const std::string& args) {
  const test::CommandResult c = test::runCommand(test::toolPath("bench_mpc").string() + " " + args + " 2>&1");
  RunResult r;
  r.exit_code = c.exit_code;
  std::istringstream is(c.output);
  for (std::string line; std::getline(is, line);) r.lines.push_back(line);
  return r;
}

const std::string kProblems = test::sourcePath("bench/push_5kg_h10.txt");

void expectStats(const YAML::Node& s, const char* name) {
  SCOPED_TRACE(name);
  ASSERT_TRUE(s.IsMap());
  const double p50 = s["p50_ms"].as<double>(), p90 = s["p90_ms"].as<double>();
  const double p99 = s["p99_ms"].as<double>(), max = s["max_ms"].as<double>();
  EXPECT_GT(p50, 0.0);
  EXPECT_LE(p50, p90);
  EXPECT_LE(p90, p99);
  EXPECT_LE(p99, max);
  EXPECT_GE(s["iters_mean"].as<double>(), 1.0);
}

}  // namespace

TEST(BenchMpcTest, JsonLineHasBothPathsAndAgreeingForces) {
  ASSERT_TRUE(std::filesystem::exists(test::toolPath("bench_mpc"))) << test::toolPath("bench_mpc");
  const RunResult r = runBench("--problems " + kProblems + " --solves 12 --json");
  ASSERT_EQ(r.exit_code, 0) << (r.lines.empty() ? "" : r.lines.back());
  ASSERT_FALSE(r.lines.empty());
  const YAML::Node j = YAML::Load(r.lines.back());
  expectStats(j["production"], "production");
  expectStats(j["ipopt_default"], "ipopt_default");
  // The production path is warm-started and tuned: fewer interior-point iterations than the defaults.
  EXPECT_LT(j["production"]["iters_mean"].as<double>(), j["ipopt_default"]["iters_mean"].as<double>());
  // The same problems: the forces agree to well under a newton (stance forces here are 50-270 N).
  const double diff = j["max_force_diff_N"].as<double>();
  EXPECT_GE(diff, 0.0);
  EXPECT_LT(diff, 1.0);
}

TEST(BenchMpcTest, BadOptionsAreOneLineErrorsWithExitTwo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--horizon 0", "--horizon"},
      {"--solves x", "--solves"},
      {"--problems " + kProblems + " --solves 100000", "--solves"},
      {"--problems /nonexistent/problems.txt", "--problems"},
      {"--frobnicate", "--frobnicate"},
  };
  for (const auto& [args, field] : cases) {
    SCOPED_TRACE(args);
    const RunResult r = runBench(args);
    EXPECT_EQ(r.exit_code, 2);
    ASSERT_EQ(r.lines.size(), 1u);
    EXPECT_NE(r.lines[0].find(field), std::string::npos) << r.lines[0];
  }
}
