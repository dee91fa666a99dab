// scripts/bench_mpc [--horizon N] [--solves K] [--json] [--problems FILE] [--save FILE] [--config FILE]
//                   [--production-only]
// Records the MPC problems of a closed-loop push_5kg run (or reads a recorded set), then solves each
// of the first K, in order, with the production QP path (the MPC's own solver: production Ipopt
// options, warm starts from the shifted previous solution) and, side by side, the same QP with Ipopt's
// default options from a cold start. Prints wall-clock p50/p90/p99/max and mean iterations of both
// and the largest difference of the forces; with --json the last line is one JSON object.
// Exit status: 0 done, 1 a run or solve failed, 2 a bad option or file.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/PackagePaths.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/mpc/UnifiedMpc.h"
#include "adaptive_locomanip/qp/IpoptQpSolver.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"

using namespace adaptive_locomanip;

namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kFileMagic = "adaptive_locomanip-bench_mpc-problems-v1";
constexpr int kMaxHorizon = 50;

int fail(const std::string& msg, int code = 2) {
  std::cerr << "bench_mpc: " << msg << "\n";
  return code;
}

bool parseInt(const std::string& s, int* v) {
  if (s.empty()) return false;
  std::size_t used = 0;
  try {
    const long x = std::stol(s, &used);
    if (used != s.size() || x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()) return false;
    *v = static_cast<int>(x);
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The production solver, timed: wall clock of each init()/hotstart() call.
class TimedSolver : public QpSolver {
 public:
  explicit TimedSolver(const IpoptQpSettings& s) : inner_(s) {}
  QpStatus init(const QpProblem& p) override {
    const auto t0 = Clock::now();
    const QpStatus s = inner_.init(p);
    last_ms_ = msSince(t0);
    called_ = true;
    return s;
  }
  QpStatus hotstart(const QpProblem& p, const VecX& w) override {
    const auto t0 = Clock::now();
    const QpStatus s = inner_.hotstart(p, w);
    last_ms_ = msSince(t0);
    called_ = true;
    return s;
  }
  QpStatus hotstart(const QpProblem& p, const VecX& w, const QpDuals& d) override {
    const auto t0 = Clock::now();
    const QpStatus s = inner_.hotstart(p, w, d);
    last_ms_ = msSince(t0);
    called_ = true;
    return s;
  }
  const QpDuals& duals() const override { return inner_.duals(); }
  const VecX& solution() const override { return inner_.solution(); }
  int iterations() const override { return inner_.iterations(); }
  double objective() const override { return inner_.objective(); }
  void reset() { called_ = false; }
  bool called() const { return called_; }
  double lastMs() const { return last_ms_; }

 private:
  IpoptQpSolver inner_;
  bool called_ = false;
  double last_ms_ = 0.0;
};

struct Recorded {
  int horizon = 0;
  std::vector<MpcInput> inputs;
};

void writeProblems(const Recorded& r, const std::string& path) {
  std::ofstream os(path);
  if (!os) throw ConfigError("--save", "cannot write '" + path + "'");
  os << kFileMagic << "\nhorizon " << r.horizon << "\nproblems " << r.inputs.size() << "\n";
  char buf[32];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, " %.17g", v);
    os << buf;
  };
  for (const MpcInput& in : r.inputs) {
    for (int i = 0; i < kSrbStates; ++i) put(in.x0[i]);
    for (int i = 0; i < 3; ++i) put(in.F_b[i]);
    for (const Vec3& f : in.foot_rel_world) {
      for (int i = 0; i < 3; ++i) put(f[i]);
    }
    for (int k = 0; k < r.horizon; ++k) {
      for (int i = 0; i < kSrbStates; ++i) put(in.x_des[k][i]);
      for (int leg = 0; leg < kNumLegs; ++leg) os << ' ' << (in.contact[k][leg] ? 1 : 0);
    }
    os << '\n';
  }
  if (!os) throw ConfigError("--save", "write to '" + path + "' failed");
}

Recorded readProblems(const std::string& path) {
  std::ifstream is(path);
  if (!is) throw ConfigError("--problems", "cannot read '" + path + "'");
  std::string magic, key;
  Recorded r;
  std::size_t count = 0;
  if (!(is >> magic) || magic != kFileMagic) {
    throw ConfigError("--problems", "'" + path + "' is not a bench_mpc problem file");
  }
  if (!(is >> key >> r.horizon) || key != "horizon" || r.horizon < 1 || r.horizon > kMaxHorizon) {
    throw ConfigError("--problems", "'" + path + "': bad horizon line");
  }
  if (!(is >> key >> count) || key != "problems") throw ConfigError("--problems", "'" + path + "': bad problems line");
  r.inputs.resize(count);
  for (std::size_t p = 0; p < count; ++p) {
    MpcInput& in = r.inputs[p];
    in.x_des.resize(r.horizon);
    in.contact.resize(r.horizon);
    bool ok = true;
    for (int i = 0; i < kSrbStates; ++i) ok = ok && static_cast<bool>(is >> in.x0[i]);
    for (int i = 0; i < 3; ++i) ok = ok && static_cast<bool>(is >> in.F_b[i]);
    for (Vec3& f : in.foot_rel_world) {
      for (int i = 0; i < 3; ++i) ok = ok && static_cast<bool>(is >> f[i]);
    }
    for (int k = 0; k < r.horizon; ++k) {
      for (int i = 0; i < kSrbStates; ++i) ok = ok && static_cast<bool>(is >> in.x_des[k][i]);
      for (int leg = 0; leg < kNumLegs; ++leg) {
        int c = 0;
        ok = ok && static_cast<bool>(is >> c) && (c == 0 || c == 1);
        in.contact[k][leg] = c == 1;
      }
    }
    if (!ok) throw ConfigError("--problems", "'" + path + "': problem " + std::to_string(p) + " is malformed");
  }
  return r;
}

struct Stats {
  std::vector<double> ms;
  std::vector<int> iters;
  int failures = 0;
};

double mean(const std::vector<int>& v) {
  double s = 0.0;
  for (int x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}

std::string jsonStats(const Stats& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "{\"p50_ms\": %.4f, \"p90_ms\": %.4f, \"p99_ms\": %.4f, \"max_ms\": %.4f, \"iters_mean\": %.3f}",
                percentile(s.ms, 0.5), percentile(s.ms, 0.9), percentile(s.ms, 0.99),
                s.ms.empty() ? 0.0 : *std::max_element(s.ms.begin(), s.ms.end()), mean(s.iters));
  return buf;
}

void printRow(const char* name, const Stats& s) {
  std::printf("%-14s %8.3f %8.3f %8.3f %8.3f %10.2f %8d\n", name, percentile(s.ms, 0.5), percentile(s.ms, 0.9),
              percentile(s.ms, 0.99), s.ms.empty() ? 0.0 : *std::max_element(s.ms.begin(), s.ms.end()),
              mean(s.iters), s.failures);
}

int usage(const std::string& msg) {
  return fail(msg + " (see --help)");
}

}  // namespace

int main(int argc, char** argv) {
  int horizon = -1, solves = -1;
  bool json = false;
  bool production_only = false;  // skips the Ipopt-defaults solves (for profiling the production path)
  std::string problems_path, save_path, config_path;
  const std::string scenario_path = packageFile("config/scenarios/push_5kg.yaml");
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--horizon") {
      if (!has_value || !parseInt(argv[++i], &horizon) || horizon < 1 || horizon > kMaxHorizon) {
        return usage("--horizon needs an integer in [1, " + std::to_string(kMaxHorizon) + "]");
      }
    } else if (a == "--solves") {
      if (!has_value || !parseInt(argv[++i], &solves) || solves < 1) return usage("--solves needs an integer >= 1");
    } else if (a == "--json") {
      json = true;
    } else if (a == "--production-only") {
      production_only = true;
    } else if (a == "--problems") {
      if (!has_value) return usage("--problems needs a file");
      problems_path = argv[++i];
    } else if (a == "--config") {
      if (!has_value) return usage("--config needs a file");
      config_path = argv[++i];
    } else if (a == "--save") {
      if (!has_value) return usage("--save needs a file");
      save_path = argv[++i];
    } else if (a == "-h" || a == "--help") {
      std::cout << "usage: bench_mpc [--horizon N] [--solves K] [--json] [--problems FILE] [--save FILE] "
                   "[--config FILE] [--production-only]\n";
      return 0;
    } else {
      return usage("unknown option '" + a + "'");
    }
  }

  try {
    Scenario scenario = Scenario::load(scenario_path, ScenarioRunner::defaultRobotModelPath());
    Recorded rec;
    if (!problems_path.empty()) {
      rec = readProblems(problems_path);
      if (horizon > 0 && horizon != rec.horizon) {
        return fail("--horizon " + std::to_string(horizon) + " does not match the horizon " +
                    std::to_string(rec.horizon) + " of " + problems_path);
      }
    }
    if (!scenario.controller || !scenario.controller.IsMap()) scenario.controller = YAML::Node(YAML::NodeType::Map);
    if (horizon > 0 || !problems_path.empty()) {
      scenario.controller["mpc"]["horizon"] = problems_path.empty() ? horizon : rec.horizon;
    }
    RunOptions options;
    options.quiet = true;
    options.config_path = config_path;
    const ControllerSettings settings = ScenarioRunner::controllerSettings(scenario, options);
    rec.horizon = settings.mpc.horizon;

    double record_s = 0.0;
    if (problems_path.empty()) {
      options.on_mpc_problem = [&rec](const UnifiedMpc& mpc) { rec.inputs.push_back(mpc.lastInput()); };
      const auto t0 = Clock::now();
      const Metrics m = ScenarioRunner::run(scenario, options);
      record_s = msSince(t0) / 1000.0;
      if (!m.completed) return fail("the recording run failed: " + m.error, 1);
      if (m.fell) return fail("the recording run fell", 1);
    }
    if (!save_path.empty()) writeProblems(rec, save_path);
    const int available = static_cast<int>(rec.inputs.size());
    if (available == 0) return fail("no MPC problems recorded", 1);
    if (solves > available) {
      return usage("--solves " + std::to_string(solves) + " exceeds the " + std::to_string(available) +
                   " recorded problems");
    }
    const int K = solves > 0 ? solves : available;

    const RobotParams params = RobotParams::load(ScenarioRunner::defaultRobotParamsPath());
    SrbModelParams model;
    model.mass = params.srb_mass;
    model.inertia_body = params.srb_inertia.asDiagonal();
    auto timed_owner = std::make_unique<TimedSolver>(settings.qp);
    TimedSolver* timed = timed_owner.get();
    UnifiedMpc mpc(settings.mpc, model, std::move(timed_owner));
    IpoptQpSolver reference(IpoptQpSettings::ipoptDefaults());

    Stats prod, def, def_same;
    std::vector<double> mpc_total_ms;
    std::vector<PerLeg<Vec3>> f_prod(rec.horizon), f_def(rec.horizon);
    double max_diff = 0.0, max_diff_step0 = 0.0, max_force = 0.0;
    int skipped = 0;
    for (int i = 0; i < K; ++i) {
      timed->reset();
      const auto t0 = Clock::now();
      const MpcOutput out = mpc.solve(rec.inputs[i]);
      const double total_ms = msSince(t0);
      if (!timed->called()) {  // nothing to optimise (no stance leg over the horizon)
        ++skipped;
        continue;
      }
      prod.ms.push_back(timed->lastMs());
      prod.iters.push_back(out.iterations);
      mpc_total_ms.push_back(total_ms);
      const bool prod_ok = out.status == QpStatus::Success;
      if (!prod_ok) ++prod.failures;
      if (prod_ok) mpc.horizonForces(timed->solution(), &f_prod);

      if (production_only) continue;
      // The baseline: the same MPC problem in the textbook formulation, Ipopt's defaults, cold.
      const QpProblem naive = mpc.referenceProblem();
      const auto t1 = Clock::now();
      const QpStatus s = reference.init(naive);
      def.ms.push_back(msSince(t1));
      def.iters.push_back(reference.iterations());
      if (s != QpStatus::Success) ++def.failures;
      if (s == QpStatus::Success && prod_ok) {
        mpc.referenceForces(reference.solution(), &f_def);
        for (int k = 0; k < rec.horizon; ++k) {
          for (int leg = 0; leg < kNumLegs; ++leg) {
            const double d = (f_prod[k][leg] - f_def[k][leg]).norm();
            max_diff = std::max(max_diff, d);
            if (k == 0) max_diff_step0 = std::max(max_diff_step0, d);
            max_force = std::max(max_force, f_def[k][leg].norm());
          }
        }
      }
      // For the record: Ipopt's defaults on the production formulation itself.
      const auto t2 = Clock::now();
      if (reference.init(mpc.lastProblem()) != QpStatus::Success) ++def_same.failures;
      def_same.ms.push_back(msSince(t2));
      def_same.iters.push_back(reference.iterations());
    }

    char source[64];
    std::snprintf(source, sizeof source, "recorded on the fly (%.1f s)", record_s);
    std::printf("bench_mpc: push_5kg, horizon %d, %d MPC problems %s, %d solved (%d without stance legs skipped)\n",
                rec.horizon, available, problems_path.empty() ? source : ("from " + problems_path).c_str(),
                static_cast<int>(prod.ms.size()), skipped);
    std::printf("%-14s %8s %8s %8s %8s %10s %8s\n", "QP solve", "p50_ms", "p90_ms", "p99_ms", "max_ms", "iters_mean",
                "failures");
    printRow("production", prod);
    printRow("ipopt_default", def);
    if (!production_only) printRow("(default, rays)", def_same);
    Stats total;
    total.ms = mpc_total_ms;
    total.iters = prod.iters;
    total.failures = prod.failures;
    printRow("mpc_total", total);
    const double p50p = percentile(prod.ms, 0.5);
    std::printf("production: rays formulation, production options, shifted primal-dual warm start; ipopt_default: "
                "textbook formulation (forces, pyramid rows), Ipopt's defaults, cold; (default, rays): Ipopt's "
                "defaults, cold, on the production formulation\n");
    std::printf("speed-up (ipopt_default / production): p50 %.2fx, p99 %.2fx\n",
                p50p > 0 ? percentile(def.ms, 0.5) / p50p : 0.0,
                percentile(prod.ms, 0.99) > 0 ? percentile(def.ms, 0.99) / percentile(prod.ms, 0.99) : 0.0);
    std::printf("max |f_production - f_default|: %.4f N over the horizon, %.4f N at step 0 (largest force %.1f N)\n",
                max_diff, max_diff_step0, max_force);
    if (json) {
      std::printf("{\"production\": %s, \"ipopt_default\": %s, \"max_force_diff_N\": %.6f}\n", jsonStats(prod).c_str(),
                  jsonStats(def).c_str(), max_diff);
    }
    return prod.failures > 0 ? 1 : 0;
  } catch (const ConfigError& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
