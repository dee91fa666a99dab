// Beyond the paper (issue 13): two A1s in one MuJoCo scene push one wide box side by side, decentralised.
// Each robot runs its own LocomotionController (adaptive layer, MPC, estimator) on its own LowState and
// knows nothing of the other; each estimates its own share of the load. Checked on the shipped scenario
// (9 kg, 1.1 m wide, 0.25 m/s) and on a variation (7 kg, 1.0 m wide, 0.2 m/s, trunks 0.5 m apart instead
// of 0.6, the right robot starting 0.3 s after the left with its own command list). About 19 s of CPU for
// both on this machine (two controllers per tick).
//
// What theta_hat is: the load's friction-equivalent mass in kg (F = Y_f theta, Y_f = g) as this robot's
// controller needs it. Beyond the force it puts on the box it also covers what the MPC's model does not
// explain of the robot's own walking under load (joint losses the controller does not model; config/a1.yaml's
// damping and friction loss are the sim's only): one robot pushing half the box (4.5 kg, 0.55 m wide, 0.25
// m/s) alone measured theta_hat 4.35 kg with a push force of 28.2 N (2.87 kg-equivalent), so 1.47 kg of its
// estimate was its own; push_5kg (0.3 m/s): 5.76 kg against 30.6 N (3.12 kg), 2.64 kg its own; walking
// without a box, 0.35 kg. The push force is the simulator's contact force of the robot on the box
// (object_push_force_n, ground truth, never seen by the controllers). One robot alone with the whole 9 kg
// box stalls: vx_mean 0.086 m/s of 0.25, vx_rmse 0.175, the box moved 1.80 m in 20 s.
#include <cmath>

#include "ClosedLoop.h"

using namespace adaptive_locomanip;
using adaptive_locomanip::test::loadScenario;

namespace {

constexpr double kG = 9.81;

Metrics runTwo(const Scenario& s) {
  RunOptions options;
  options.quiet = true;
  const Metrics m = ScenarioRunner::run(s, options);
  for (const Metrics& r : m.robots) {
    std::printf("[metrics] %s/%s: fell=%d vx_rmse=%.4f vx_mean=%.4f pos_err_rmse=%.4f est_vx_rmse=%.4f m_hat=%.3f "
                "theta=[%.3f, %.3f] push=%.2f N contact=%.3f obj=%.3f m rtf=%.2f\n",
                s.name.c_str(), r.robot.c_str(), r.fell, r.vx_rmse, r.vx_mean, r.pos_err_rmse, r.est_vx_rmse,
                r.mass_hat_final, r.theta_hat_final.size() > 0 ? r.theta_hat_final[0] : 0.0,
                r.theta_hat_final.size() > 1 ? r.theta_hat_final[1] : 0.0, r.object_push_force_n,
                r.object_contact_fraction, r.object_displacement_m, r.realtime_factor);
  }
  return m;
}

struct Expected {
  double moving_time;  // s of the run with the command at speed (the later robot's start)
  double speed;        // m/s
};

void expectBothPushTheBoxTogether(const Scenario& s, const Metrics& m, const Expected& e) {
  ASSERT_TRUE(m.completed) << m.error;
  ASSERT_EQ(m.robots.size(), 2u);
  // The top level is the first robot's (CONTRACT.md).
  EXPECT_EQ(m.robots[0].robot, s.robots[0].placement.name);
  EXPECT_EQ(m.vx_rmse, m.robots[0].vx_rmse);

  const double friction_equivalent = s.object.friction * s.object.mass;  // kg: mu m, what sliding the box takes
  double push_sum = 0.0, theta_sum = 0.0;
  for (const Metrics& r : m.robots) {
    SCOPED_TRACE(r.robot);
    EXPECT_FALSE(r.fell);
    EXPECT_LE(r.vx_rmse, 0.06);        // measured left / right: 0.0033 / 0.0038 (shipped), 0.0025 / 0.0033 (variation)
    EXPECT_LE(r.pos_err_rmse, 0.10);   // 0.036 / 0.024, 0.042 / 0.031
    EXPECT_EQ(r.mpc_failures, 0);
    EXPECT_GE(r.object_contact_fraction, 0.9);  // 1.0 everywhere
    EXPECT_GE(r.mass_hat_final, 0.0);
    EXPECT_LE(r.mass_hat_final, 50.0);  // 0.09 / 0.14, 0.06 / 0.06: no persistent excitation at constant speed
    ASSERT_EQ(r.theta_hat_final.size(), 2u);  // x (push) and y (lateral) active
    // Lateral: 0.01 / 1.23 kg, -0.36 / -0.62 before the heading steer (adaptive.heading_steer_gain); with it
    // the variation reads 3.05 / 3.52 kg (main 984bb4f, seed 1; steer gain 0: within 3): each robot pushes
    // the wide box off its own centre, the box's moment turns it, and the steer pushes sideways against the
    // other robot's share. A known interaction (the steer assumes one robot centred behind the box), bounded.
    EXPECT_LE(std::abs(r.theta_hat_final[1]), 5.0);
    ASSERT_TRUE(r.has_push_force);
    EXPECT_GT(r.object_push_force_n, 0.0);
    // Each estimate is its own share of the box plus a bounded part of its own (above: 1.47-2.64 kg for
    // one robot alone). Measured 5.06 kg vs 27.7 N (2.82 kg), 2.23 kg its own; 5.60 kg vs 30.1 N (3.07 kg),
    // 2.53 kg its own; variation 4.29 kg vs 23.7 N, 1.87 kg; 3.53 kg vs 22.4 N, 1.25 kg.
    const double own = r.theta_hat_final[0] - r.object_push_force_n / kG;
    EXPECT_GE(own, 0.0) << "theta_hat " << r.theta_hat_final[0] << " below the robot's push";
    EXPECT_LE(own, 3.5) << "theta_hat " << r.theta_hat_final[0] << " vs push " << r.object_push_force_n << " N";
    push_sum += r.object_push_force_n;
    theta_sum += r.theta_hat_final[0];
  }
  // Both push: neither carries the box alone (measured shares 0.48 / 0.52 of the push force, 0.51 / 0.49).
  // Since the heading steer's gate reads the law's whole F_b (c7458cb) the variation's split leans to the
  // robot that starts first: push share 0.70 / 0.30 at seed 1 (theta_hat shares over seeds 2-5, runner:
  // 0.58-0.75 for a1_left, 0.42-0.58 with the old gate; vx_rmse 0.009-0.010 with it, and seed 3 no longer
  // stalls, 0.139 before). The steer's known interaction with a second robot (above); kMinPushShare still
  // fails a robot that only walks along (share ~0) or carries the box alone. With the learnt force gating
  // the steer too (wip/probe5, seed 1): push 18.8 / 23.9 N, shares 0.44 / 0.56, vx_rmse 0.0095 / 0.0092.
  constexpr double kMinPushShare = 0.25;
  for (const Metrics& r : m.robots) {
    const double push_share = r.object_push_force_n / push_sum;
    const double theta_share = r.theta_hat_final[0] / theta_sum;
    EXPECT_GE(push_share, kMinPushShare) << r.robot;
    EXPECT_LE(push_share, 1.0 - kMinPushShare) << r.robot;
    // Each robot's estimate follows its own share of the load (a1_left: theta share 0.475 vs push share
    // 0.480; variation 0.549 vs 0.514).
    EXPECT_NEAR(theta_share, push_share, 0.1) << r.robot;
  }
  // The simulated box takes its Coulomb friction (mu m g = 53.0 N; measured 57.8 N at constant speed: the
  // heads' contact friction presses it down a little; variation 41.2 N, 46.1 N), and the estimates together
  // cover at least that (sum 10.66 kg vs mu m 5.4 kg, variation 7.82 vs 4.2; the rest is each robot's own
  // part above).
  EXPECT_GE(push_sum, 0.9 * friction_equivalent * kG);
  EXPECT_LE(push_sum, 1.3 * friction_equivalent * kG);
  EXPECT_GE(theta_sum, friction_equivalent);
  EXPECT_LE(theta_sum, friction_equivalent + 2 * 3.5);
  // The box moves with the robots: 4.66 m of 0.25 m/s x 19 s = 4.75 (0.98); variation 2.39 m of 2.54 (0.94).
  EXPECT_GE(m.object_displacement_m, 0.85 * e.speed * e.moving_time);
  EXPECT_LE(m.object_displacement_m, 1.1 * e.speed * e.moving_time);
}

}  // namespace

TEST(TwoRobots, PushOneWideBoxTogetherDecentralised) {
  const Scenario s = loadScenario("two_robot_push");
  ASSERT_TRUE(s.robots_given);
  ASSERT_EQ(s.robots.size(), 2u);
  const Metrics m = runTwo(s);
  expectBothPushTheBoxTogether(s, m, Expected{s.duration - 1.0, 0.25});
}

TEST(TwoRobots, AnotherBoxSpeedSpacingAndStart) {
  Scenario s = loadScenario("two_robot_push");
  s.name = "two_robot_push_7kg_v0.2_y0.25";
  s.duration = 14.0;  // the test's cost: 14 s of two robots
  s.window_start = 6.0;
  s.window_end = 14.0;
  s.object.mass = 7.0;
  s.object.size.y() = 1.0;
  for (auto& seg : s.command) {
    if (seg.cmd.vx != 0.0) seg.cmd.vx = 0.2;
  }
  s.robots[0].placement.y = 0.25;
  s.robots[1].placement.y = -0.25;
  // The right robot has its own command: it starts walking 0.3 s after the left one.
  s.robots[1].own_command = true;
  s.robots[1].command = {CommandSegment{0.0, VelocityCommand{}}, CommandSegment{1.3, VelocityCommand{0.2, 0.0, 0.0}}};
  const Metrics m = runTwo(s);
  expectBothPushTheBoxTogether(s, m, Expected{s.duration - 1.3, 0.2});
}

TEST(TwoRobots, APlacedAndTurnedRobotTracksAsAtTheOrigin) {
  // One robot given by robots: away from the origin and facing +y walks as the default robot does: its
  // controller's odometry starts where it stands, the metrics are in the world frame. Measured the same to
  // the printed digits: vx_rmse 0.0066, vx_mean 0.3052, pos_err_rmse 0.0179, est_vx_rmse 0.0023, lateral
  // 0.0020 at both places (a frame mix-up, e.g. the desired position not shifted, gives pos_err_rmse ~2 m).
  Scenario s = loadScenario("trot");
  s.duration = 6.0;
  s.window_start = 3.0;
  s.window_end = 6.0;
  const Metrics origin = test::runScenario(s, "adaptive");
  s.robots_given = true;
  s.robots[0].placement = RobotPlacement{"a1_placed", 1.0, -2.0, M_PI / 2};
  const Metrics placed = test::runScenario(s, "adaptive");
  ASSERT_TRUE(placed.completed) << placed.error;
  ASSERT_EQ(placed.robots.size(), 1u);
  EXPECT_EQ(placed.robots[0].robot, "a1_placed");
  EXPECT_FALSE(placed.fell);
  EXPECT_NEAR(placed.vx_mean, origin.vx_mean, 0.005);
  EXPECT_NEAR(placed.vx_rmse, origin.vx_rmse, 0.003);
  EXPECT_NEAR(placed.pos_err_rmse, origin.pos_err_rmse, 0.01);
  EXPECT_NEAR(placed.est_vx_rmse, origin.est_vx_rmse, 0.003);
  EXPECT_NEAR(placed.lateral_vel_rmse, origin.lateral_vel_rmse, 0.005);
}
