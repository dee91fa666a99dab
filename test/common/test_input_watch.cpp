// InputWatch: the input where a lockstep tick's flow broke (hand-built stamps of the graph's inputs as a
// node downstream of everything sees them), and the stall report's timing.
#include <gtest/gtest.h>

#include "adaptive_locomanip/common/InputWatch.h"

using namespace adaptive_locomanip;

namespace {
// The metrics node's inputs, by the stage that publishes them (sim 0 ... leg 5).
struct GraphInputs {
  InputWatch w;
  int truth = w.add("/ground_truth/odom", 0);
  int schedule = w.add("/gait/schedule", 1);
  int desired = w.add("/desired/state", 1);
  int body = w.add("/state_estimator/body", 2);
  int force = w.add("/adaptive/force", 3);
  int ground = w.add("/mpc/ground_forces", 4);
  int low_cmd = w.add("/a1/low_cmd", 5);
  // Every input up to and including tick `k` (ms), at wall time 0.
  void all(int k) {
    for (int i = 0; i < static_cast<int>(w.inputs().size()); ++i) w.feed(i, k * 1e-3, 0.0);
  }
};
}  // namespace

TEST(InputWatch, LostMpcIsBlamedNotTheLegControllerWaitingForIt) {
  // The MPC dies after tick 1003: the sim (state 1004 after the leg's command 1003), gait, estimator and
  // adaptive answer tick 1004; ground_forces and low_cmd stop at 1003.
  GraphInputs g;
  g.all(1003);
  for (int i : {g.truth, g.schedule, g.desired, g.body, g.force}) g.w.feed(i, 1.004, 0.0);
  const InputWatch::Culprit c = g.w.culprit();
  EXPECT_EQ(c.index, g.ground);
  EXPECT_DOUBLE_EQ(c.last, 1.003);
  EXPECT_DOUBLE_EQ(c.others, 1.004);
  EXPECT_EQ(g.w.describe(c), "/mpc/ground_forces (newest t=1.003, the others reached t=1.004)");
}

TEST(InputWatch, LostLegControllerIsBlamed) {
  GraphInputs g;
  g.all(1003);
  for (int i : {g.truth, g.schedule, g.desired, g.body, g.force, g.ground}) g.w.feed(i, 1.004, 0.0);
  EXPECT_EQ(g.w.culprit().index, g.low_cmd);
}

TEST(InputWatch, GaitNodeLostBetweenItsTwoOutputsIsBlamed) {
  // gait_schedule 1004 went out, desired_state 1004 did not: the estimator (schedule only) answered 1004,
  // adaptive, MPC and leg (desired) stopped at 1003 with it. The earliest stage among them: the gait's.
  GraphInputs g;
  g.all(1003);
  for (int i : {g.truth, g.schedule, g.body}) g.w.feed(i, 1.004, 0.0);
  EXPECT_EQ(g.w.culprit().index, g.desired);
}

TEST(InputWatch, StalledSimIsBlamedWhenEveryoneAnsweredItsLastState) {
  GraphInputs g;
  g.all(1004);
  const InputWatch::Culprit c = g.w.culprit();
  EXPECT_EQ(c.index, g.truth);
  EXPECT_EQ(g.w.describe(c), "/ground_truth/odom (newest t=1.004, as every input: the stall is here or upstream)");
}

TEST(InputWatch, AnInputThatNeverCameIsBlamed) {
  InputWatch w;
  const int a = w.add("a", 0);
  const int b = w.add("b", 3);
  w.feed(a, 0.5, 0.0);
  EXPECT_EQ(w.culprit().index, b);
  EXPECT_EQ(w.describe(w.culprit()), "b (never came; the others reached t=0.500)");
}

TEST(InputWatch, NoInputEverCameSaysSoInsteadOfATime) {
  // A node shut down before any message: the record said "the others reached t=-inf" (issue 11).
  InputWatch w;
  w.add("a", 0);
  w.add("b", 3);
  const std::string d = w.describe(w.culprit());
  EXPECT_EQ(d, "a (never came, nor did any other input of this node: none ever reported a time)");
  EXPECT_EQ(d.find("inf"), std::string::npos);
}

TEST(InputWatch, StallReportedOnceAfterTheTimeoutAndOnlyPastTheFirstStamp) {
  InputWatch w;
  const int a = w.add("a", 0);
  // The first state re-sent while the graph starts: the same stamp, for a long time, is no stall.
  w.feed(a, 0.0, 0.0);
  w.feed(a, 0.0, 5.0);
  EXPECT_FALSE(w.stalled(10.0, 1.0));
  w.feed(a, 0.001, 10.0);
  EXPECT_FALSE(w.stalled(11.0, 1.0));  // exactly the timeout: not yet
  EXPECT_TRUE(w.stalled(11.001, 1.0));
  EXPECT_FALSE(w.stalled(12.0, 1.0));  // once per stall
  w.feed(a, 0.001, 12.5);              // a repeated stamp does not re-arm it
  EXPECT_FALSE(w.stalled(14.0, 1.0));
  w.feed(a, 0.002, 14.0);              // advancing does
  EXPECT_FALSE(w.stalled(14.5, 1.0));
  EXPECT_TRUE(w.stalled(15.5, 1.0));
}
