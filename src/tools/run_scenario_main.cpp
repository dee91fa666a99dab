// scripts/run_scenario SCENARIO.yaml [--controller adaptive|baseline] [--out DIR] [--quiet]
// Exit status: 0 the run completed (fallen or not), 1 the simulation failed, 2 a bad scenario or option.
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"

using namespace adaptive_locomanip;

namespace {
int usage(const std::string& msg) {
  std::cerr << "run_scenario: " << msg << "\n"
            << "usage: run_scenario SCENARIO.yaml [--controller adaptive|baseline] [--out DIR] [--quiet]\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, out_dir;
  RunOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) return nullptr;
      (void)name;
      return argv[++i];
    };
    if (a == "--controller") {
      const char* v = value("--controller");
      if (!v) return usage("--controller needs a value");
      options.controller = v;
    } else if (a == "--out") {
      const char* v = value("--out");
      if (!v) return usage("--out needs a value");
      out_dir = v;
    } else if (a == "--state-source") {
      const char* v = value("--state-source");
      if (!v) return usage("--state-source needs a value");
      options.state_source = v;
    } else if (a == "--quiet") {
      options.quiet = true;
    } else if (a == "--config") {
      const char* v = value("--config");
      if (!v) return usage("--config needs a value");
      options.config_path = v;
    } else if (a == "--sim-config") {
      const char* v = value("--sim-config");
      if (!v) return usage("--sim-config needs a value");
      options.sim_config_path = v;
    } else if (a == "-h" || a == "--help") {
      usage("run one scenario in-process");
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else if (scenario_path.empty()) {
      scenario_path = a;
    } else {
      return usage("more than one scenario file given");
    }
  }
  if (scenario_path.empty()) return usage("no scenario file given");
  if (options.controller != "adaptive" && options.controller != "baseline") {
    return usage("--controller: must be adaptive or baseline, got '" + options.controller + "'");
  }
  try {
    const Scenario scenario = Scenario::load(scenario_path, ScenarioRunner::defaultRobotModelPath());
    for (const auto& w : scenario.warnings) std::cerr << "run_scenario: " << scenario_path << ": warning: " << w << "\n";
    options.out_dir = out_dir.empty() ? "results/" + scenario.name : out_dir;
    const Metrics m = ScenarioRunner::run(scenario, options);
    if (!options.quiet) std::cout << m.toJson();
    if (!m.completed) {
      std::cerr << "run_scenario: simulation failed: " << m.error << "\n";
      return 1;
    }
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "run_scenario: " << scenario_path << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "run_scenario: " << scenario_path << ": " << e.what() << "\n";
    return 2;
  }
}
