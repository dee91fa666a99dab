// Beyond the paper (its future work): 2-D manipulation, a 5 kg box pushed while turning (push_arc:
// 0.3 m/s, then a yaw rate after a straight start). Variations of the turn's sign and rate and of the
// box's mass.
//
// KNOWN LIMIT (issue 12 asks object_contact_fraction >= 0.9; measured 0.11-0.21): the box is lost off the
// head in every variation, 3-4 s into the turn. Why, from log.csv (box pose relative to the trunk):
//  1. The robot turns about its trunk, so its head (0.27 m ahead) sweeps sideways across the box face at
//     yaw_rate x 0.27 m/s, and the box's centre would need yaw_rate x 0.42 m/s of sideways motion to stay
//     on the head; only the head's contact friction can give it, through a contact whose normal force
//     pulses with the trot.
//  2. The box resists the turn: the robot's yaw lags the desired yaw by 0.08 rad at 0.15 rad/s (the MPC
//     models F_b's force but not its moment), so the robot also moves sideways relative to its own head.
//  3. Once the box is offset by more than the head's half width (0.09 m), every push point is on one side
//     of the box's centre and the box rotates off (relative yaw -0.2 rad at 7.6 s, -1.0 at 8.6 s).
// Tried and measured (push_arc, 0.15 rad/s, 5 kg; 0.128 contact as shipped): turning about the head's
// face (heading-frame vy = -yaw_rate x 0.27) alone lost the box at ~11 s instead of ~8 s; the desired
// velocity along the measured heading (Cheetah's v_des_world = R_body v_des) 0.20; both together 0.46;
// that with the turn about the box's centre (0.42 m ahead, which the controller cannot know) 0.75, the
// lateral F_b growing to 60 N; adding F_b's moment at the head to the MPC made the yaw lag worse
// (0.2 rad). None of these is in the controller. What holds, asserted: no fall, the robot tracks its own
// commanded speed and yaw rate.
#include "ClosedLoop.h"

using namespace adaptive_locomanip;
using adaptive_locomanip::test::loadScenario;
using adaptive_locomanip::test::runScenario;

namespace {

struct ArcCase {
  const char* name;
  double yaw_rate, mass;
};

Scenario arc(const ArcCase& c) {
  Scenario s = loadScenario("push_arc");
  s.name = c.name;
  s.object.mass = c.mass;
  for (auto& seg : s.command) {
    if (seg.cmd.yaw_rate != 0.0) seg.cmd.yaw_rate = c.yaw_rate;
  }
  return s;
}

}  // namespace

class PushArc : public ::testing::TestWithParam<ArcCase> {};

TEST_P(PushArc, NoFallAndTracksItsOwnCommand) {
  const Scenario s = arc(GetParam());
  const Metrics a = runScenario(s, "adaptive");
  std::printf("[arc] %s: object_contact_fraction %.3f (known limit, see the file's comment)\n", s.name.c_str(),
              a.object_contact_fraction);
  EXPECT_TRUE(a.completed) << a.error;
  EXPECT_FALSE(a.fell);
  // Measured vx_rmse 0.012-0.027, yaw_rate_rmse 0.031-0.055 (0.15 rad/s 5 kg: 0.014, 0.042).
  EXPECT_LE(a.vx_rmse, 0.06);
  EXPECT_LE(a.yaw_rate_rmse, 0.1);
  EXPECT_EQ(a.mpc_failures, 0);
  ASSERT_GE(a.theta_hat_final.size(), 2u);
  EXPECT_LT(std::abs(a.theta_hat_final[1]), 10.0);  // the lateral estimate stays bounded
}

INSTANTIATE_TEST_SUITE_P(YawRateMass, PushArc,
                         ::testing::Values(ArcCase{"push_arc_left_0_15_5kg", 0.15, 5.0},
                                           ArcCase{"arc_right_0_15_5kg", -0.15, 5.0},
                                           ArcCase{"arc_left_0_1_3kg", 0.1, 3.0},
                                           ArcCase{"arc_right_0_2_6kg", -0.2, 6.0}),
                         [](const ::testing::TestParamInfo<ArcCase>& info) { return std::string(info.param.name); });
