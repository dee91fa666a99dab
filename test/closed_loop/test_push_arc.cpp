// Beyond the paper (its future work): 2-D manipulation, a box pushed while turning (push_arc: 5 kg at
// 0.3 m/s, then a yaw rate after a straight start). Variations of the turn's sign, rate and start and of
// the box's mass.
//
// Why the box used to leave the head (object_contact_fraction 0.11-0.22 in every variation; push_arc
// through the runner, seed 1, log.csv with the box's pose relative to the trunk):
//  1. Nothing holds the box's sideways offset b on the head: pushing at 60 N the MPC puts every stance
//     foot on a corner of its friction pyramid (|fx| = |fy| = mu fz, the rear foot of the diagonal
//     carrying 80-180 N) to balance the yaw moment of the rear foot's push, so the trunk sways +-0.2 m/s
//     sideways at the gait frequency and the head slips on the box face. Straight pushing drifts b by
//     ~0.4 cm/s (-0.06 m in 16 s; the 60 s push loses the box this way), a turn by 1-3 cm/s outwards.
//  2. Once |b| nears the head's half width (0.09 m) every push point is on one side of the box's centre
//     and the box rotates off (relative yaw -0.2 rad at 7.5 s, -1.0 at 8.5 s).
// Not the cause, measured: the yaw lag (an integral on the MPC's yaw reference held yaw within 0.01 rad:
// contact 0.24), the friction budget (mpc.mu 0.6: 0.21; box friction 0.3: 0.15), the lateral law (off:
// 0.13). Turning about the box's centre with that yaw integral kept the box aligned but b still drifted
// 1 cm/s (0.68). With b from the sim's ground truth, moving sideways at 3 b m/s kept it (contact 1.0):
// the box needs a restoring steer, and b shows in what the robot measures: an offset box pushes on the
// head off the centre line and its moment turns the robot towards it, so yaw - yaw_d has b's sign.
// The fix (AdaptiveStage, adaptive.heading_steer_gain): while pushing, the law's desired position moves
// sideways at 4 m/s per rad of heading error. The robot then leaves the commanded arc towards the outside
// of the turn (lateral_vel_rmse 0.11 m/s, pos_err_rmse 0.59 m on push_arc): it follows the box.
#include "ClosedLoop.h"

using namespace adaptive_locomanip;
using adaptive_locomanip::test::loadScenario;
using adaptive_locomanip::test::runScenario;

namespace {

struct ArcCase {
  const char* name;
  double yaw_rate, mass;
  double turn_start;  // s; push_arc's own is 5.0
  int seed = 0;       // sim.seed; 0: the sim's default
};

Scenario arc(const ArcCase& c) {
  Scenario s = loadScenario("push_arc");
  s.name = c.name;
  s.object.mass = c.mass;
  if (c.seed > 0) s.sim["seed"] = c.seed;
  for (auto& seg : s.command) {
    if (seg.cmd.yaw_rate != 0.0) {
      seg.cmd.yaw_rate = c.yaw_rate;
      seg.t = c.turn_start;
    }
  }
  return s;
}

}  // namespace

class PushArc : public ::testing::TestWithParam<ArcCase> {};

// Issue 12's targets. Measured (runner, seed 1, this commit): contact 1.0 in all seven, vx_rmse 0.009-0.049
// (0.049: 5 kg at -0.2 rad/s), lateral_vel_rmse 0.07-0.14 m/s (the robot leaves the arc to follow the box).
// The eighth (3.2 kg, -0.18 rad/s, turn at 4.3 s, seed 5): contact 1.0, vx_rmse 0.0138, lateral 0.133 (0.68
// with steer_release_push_force at the engage level, i.e. without the hysteresis).
TEST_P(PushArc, KeepsTheBoxAndTracksTheSpeed) {
  const Scenario s = arc(GetParam());
  const Metrics a = runScenario(s, "adaptive");
  std::printf("[arc] %s: object_contact_fraction %.3f theta_hat_y %.2f\n", s.name.c_str(), a.object_contact_fraction,
              a.theta_hat_final.size() > 1 ? a.theta_hat_final[1] : 0.0);
  EXPECT_TRUE(a.completed) << a.error;
  EXPECT_FALSE(a.fell);
  EXPECT_GE(a.object_contact_fraction, 0.9);
  EXPECT_LE(a.vx_rmse, 0.06);
  EXPECT_LE(a.yaw_rate_rmse, 0.1);
  EXPECT_EQ(a.mpc_failures, 0);
  ASSERT_GE(a.theta_hat_final.size(), 2u);
  EXPECT_LT(std::abs(a.theta_hat_final[1]), 10.0);  // the lateral estimate stays bounded
}

INSTANTIATE_TEST_SUITE_P(YawRateMass, PushArc,
                         ::testing::Values(ArcCase{"push_arc_left_0_15_5kg", 0.15, 5.0, 5.0},
                                           ArcCase{"arc_right_0_15_5kg", -0.15, 5.0, 5.0},
                                           ArcCase{"arc_left_0_1_3kg", 0.1, 3.0, 5.0},
                                           ArcCase{"arc_right_0_1_3kg", -0.1, 3.0, 5.0},
                                           ArcCase{"arc_left_0_2_5kg", 0.2, 5.0, 5.0},
                                           ArcCase{"arc_right_0_2_5kg", -0.2, 5.0, 5.0},
                                           ArcCase{"arc_left_0_15_5kg_late", 0.15, 5.0, 9.0},
                                           // An outside-style variation (probe sweep): a light box whose
                                           // learnt push force hovers about steer_min_push_force; before
                                           // the steer's release level it switched off mid-turn and the
                                           // box rotated off (contact 0.70, seed 5).
                                           ArcCase{"arc_right_0_18_3_2kg_seed5", -0.18, 3.2, 4.3, 5}),
                         [](const ::testing::TestParamInfo<ArcCase>& info) { return std::string(info.param.name); });

// KNOWN LIMIT: heavier boxes reach the friction budget. 7 kg (41 N of box friction) on this box stalls
// whatever the turn, as before this change: F_b reaches force_max (150 N) already in the straight part and
// the robot settles at 0.18-0.20 m/s (vx_rmse 0.11-0.12; the controller without the steering: vx_rmse
// 0.175 and contact 0.67 at +0.15 rad/s). 6 kg at -0.2 rad/s is at the edge: vx_rmse 0.060 (0.048 with
// heading_steer_gain 2), theta_hat_x 13 kg. What holds, asserted: no fall, and the box stays on the head.
class PushArcHeavy : public ::testing::TestWithParam<ArcCase> {};

TEST_P(PushArcHeavy, KeepsTheBoxWhileStalling) {
  const Scenario s = arc(GetParam());
  const Metrics a = runScenario(s, "adaptive");
  std::printf("[arc] %s: object_contact_fraction %.3f, vx_rmse %.3f (known limit: stalls)\n", s.name.c_str(),
              a.object_contact_fraction, a.vx_rmse);
  EXPECT_TRUE(a.completed) << a.error;
  EXPECT_FALSE(a.fell);
  EXPECT_GE(a.object_contact_fraction, 0.9);
  EXPECT_EQ(a.mpc_failures, 0);
}

INSTANTIATE_TEST_SUITE_P(SixAndSevenKilograms, PushArcHeavy,
                         ::testing::Values(ArcCase{"arc_right_0_2_6kg", -0.2, 6.0, 5.0},
                                           ArcCase{"arc_left_0_2_7kg", 0.2, 7.0, 5.0},
                                           ArcCase{"arc_right_0_2_7kg", -0.2, 7.0, 5.0}),
                         [](const ::testing::TestParamInfo<ArcCase>& info) { return std::string(info.param.name); });
