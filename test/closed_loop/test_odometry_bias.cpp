// Where the 120 s trot's velocity bias comes from (docs/ARCHITECTURE.md, "Known limits"). The runner's
// command filter sees the LowState the controller saw at every tick; from it this test recomputes each
// stance foot's leg odometry (the estimator's model: -R (omega x r + J dq) + the rolling foot) and compares
// its mean with the sim's true trunk velocity (log.csv, 100 Hz). Diagnostic: DISABLED_, run on request with
// --gtest_also_run_disabled_tests; writes $ODOMETRY_BIAS_OUT (default /tmp/odometry_bias) /odometry.csv and the
// run's log.csv; $ODOMETRY_BIAS_SCENARIO (default trot_120s) and $ODOMETRY_BIAS_CONTROLLER (baseline) choose the run.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "ClosedLoop.h"
#include "adaptive_locomanip/model/LegKinematics.h"
#include "adaptive_locomanip/model/RobotParams.h"

using namespace adaptive_locomanip;

namespace {
// The calf's angular velocity relative to the trunk, trunk frame (as StateEstimator's).
Vec3 calfRate(const LowState& state, int leg) {
  const Vec3 q = LegKinematics::legJoints(state.q, leg);
  const Vec3 dq = LegKinematics::legJoints(state.dq, leg);
  const Vec3 y_axis = Eigen::AngleAxisd(q[0], Vec3::UnitX()) * Vec3::UnitY();
  return dq[0] * Vec3::UnitX() + (dq[1] + dq[2]) * y_axis;
}
}  // namespace

TEST(OdometryBias, DISABLED_RecordsStanceOdometryOfATrot) {
  const char* env = std::getenv("ODOMETRY_BIAS_OUT");
  const std::string out = env ? env : "/tmp/odometry_bias";
  const char* scen = std::getenv("ODOMETRY_BIAS_SCENARIO");
  Scenario s = test::loadScenario(scen ? scen : "trot_120s");
  const RobotParams params = RobotParams::load(ScenarioRunner::defaultRobotParamsPath());
  const LegKinematics kin(params);
  std::ofstream csv(out + "/odometry.csv");
  ASSERT_TRUE(csv.good()) << out;
  csv << "t";
  for (const char* leg : {"FR", "FL", "RR", "RL"}) {
    csv << ",force_" << leg << ",vx_" << leg << ",vy_" << leg << ",vz_" << leg << ",roll_x_" << leg;
  }
  csv << "\n";
  RunOptions options;
  const char* controller = std::getenv("ODOMETRY_BIAS_CONTROLLER");
  options.controller = controller ? controller : "baseline";
  options.quiet = true;
  options.out_dir = out;
  options.command_filter = [&](double t, const LowState& state, const LowCmd& cmd) {
    const Mat3 R = state.imu_quat.normalized().toRotationMatrix();
    PerLeg<Vec3> p, v;
    kin.footStates(state.q, state.dq, &p, &v);
    csv << t;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 w_calf = R * (state.gyro + calfRate(state, leg));
      const Vec3 rolling = w_calf.cross(Vec3(0.0, 0.0, params.foot_radius));
      const Vec3 odo = -R * (state.gyro.cross(p[leg]) + v[leg]) + rolling;
      csv << ',' << state.foot_force[leg] << ',' << odo.x() << ',' << odo.y() << ',' << odo.z() << ',' << rolling.x();
    }
    csv << "\n";
    return cmd;
  };
  const Metrics m = ScenarioRunner::run(s, options);
  EXPECT_TRUE(m.completed) << m.error;
}
