// Two controllers in one process share nothing that changes what they compute (docs/ARCHITECTURE.md,
// "Process-wide state"): replaying recorded robot states, two LocomotionControllers (each its own adaptive
// layer, MPC on Ipopt and estimator) give bit for bit the commands each gives alone, whether they run
// interleaved on one thread (the runner's robots, tick by tick) or at the same time on two threads (two
// controllers' MPCs solving at once: KktLdlt in Ipopt's MA27 slot has no process-wide lock). The two run
// different gaits (trot, stand), so their QPs have different sparsity patterns and KktLdlt's per-thread
// analysis cache (Ma27Interface.cpp) is invalidated at every interleaved solve: it may cost time, never a
// different answer.
#include <gtest/gtest.h>

#include <cstdio>
#include <thread>
#include <vector>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"

using namespace adaptive_locomanip;

namespace {

struct Recorded {
  ControllerSettings settings;
  std::vector<CommandSegment> command;
  std::vector<LowState> states;  // what the controller saw, tick by tick, in a closed-loop run
};

constexpr double kSeconds = 1.5;  // a trot's start: stand-up, the first steps, the MPC solving ~150 times

Recorded record(const std::string& scenario_name) {
  Scenario s = Scenario::load(test::sourcePath("config/scenarios/" + scenario_name + ".yaml"),
                              ScenarioRunner::defaultRobotModelPath());
  s.duration = kSeconds;
  s.window_start = 0.0;
  s.window_end = kSeconds;
  for (auto& seg : s.command) seg.t = std::min(seg.t, 0.5);  // walking within the recorded time
  RunOptions options;
  options.quiet = true;
  Recorded r;
  r.settings = ScenarioRunner::controllerSettings(s, options);
  r.command = s.command;
  options.command_filter = [&r](double, const LowState& state, const LowCmd& cmd) {
    r.states.push_back(state);
    return cmd;
  };
  const Metrics m = ScenarioRunner::run(s, options);
  EXPECT_TRUE(m.completed) << m.error;
  return r;
}

// One controller over a recorded run (its own commands are not fed back: the states are the recording's).
struct Replay {
  Replay(const RobotParams& params, const Recorded& rec) : controller(params, rec.settings), rec(rec) {}
  void tick(std::size_t k) {
    if (k == 0) controller.reset(rec.states[0]);
    controller.setCommand(commandAt(rec.command, k * rec.settings.dt));  // as the runner: the scenario's
    cmds.push_back(controller.update(rec.states[k]));
  }
  void all() {
    for (std::size_t k = 0; k < rec.states.size(); ++k) tick(k);
  }
  LocomotionController controller;
  const Recorded& rec;
  std::vector<LowCmd> cmds;
};

void expectSameCommands(const std::vector<LowCmd>& a, const std::vector<LowCmd>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (int i = 0; i < kNumJoints; ++i) {
      const MotorCmd &x = a[k].motor[i], &y = b[k].motor[i];
      ASSERT_TRUE(x.q == y.q && x.dq == y.dq && x.kp == y.kp && x.kd == y.kd && x.tau == y.tau)
          << what << ": tick " << k << " motor " << i << " tau " << x.tau << " vs " << y.tau;
    }
  }
}

}  // namespace

TEST(TwoControllers, InterleavedOrConcurrentTheyComputeWhatEachComputesAlone) {
  const RobotParams params = RobotParams::load(ScenarioRunner::defaultRobotParamsPath());
  const Recorded trot = record("trot");
  const Recorded stand = record("stand");
  ASSERT_EQ(trot.states.size(), stand.states.size());

  Replay trot_alone(params, trot), stand_alone(params, stand);
  trot_alone.all();
  stand_alone.all();
  std::printf("[two_controllers] MPC solves: trot %ld, stand %ld\n", trot_alone.controller.mpcStats().solves,
              stand_alone.controller.mpcStats().solves);
  // Both solved their MPC throughout (measured 150 solves each over 1.5 s).
  EXPECT_GE(trot_alone.controller.mpcStats().solves, 100);
  EXPECT_GE(stand_alone.controller.mpcStats().solves, 100);
  EXPECT_EQ(trot_alone.controller.mpcStats().failures, 0);

  Replay trot_inter(params, trot), stand_inter(params, stand);
  for (std::size_t k = 0; k < trot.states.size(); ++k) {
    trot_inter.tick(k);
    stand_inter.tick(k);
  }
  expectSameCommands(trot_alone.cmds, trot_inter.cmds, "trot interleaved");
  expectSameCommands(stand_alone.cmds, stand_inter.cmds, "stand interleaved");

  Replay trot_thread(params, trot), stand_thread(params, stand);
  std::thread a([&] { trot_thread.all(); });
  std::thread b([&] { stand_thread.all(); });
  a.join();
  b.join();
  expectSameCommands(trot_alone.cmds, trot_thread.cmds, "trot on its own thread");
  expectSameCommands(stand_alone.cmds, stand_thread.cmds, "stand on its own thread");

  // The check can fail: the two controllers' commands do differ.
  bool differ = false;
  for (std::size_t k = 0; k < trot_alone.cmds.size() && !differ; ++k)
    differ = trot_alone.cmds[k].motor[0].tau != stand_alone.cmds[k].motor[0].tau;
  EXPECT_TRUE(differ);
}
