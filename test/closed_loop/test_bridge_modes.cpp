// The bridge's modes on the simulated A1, with no controller: from standing, passive lets the robot
// sink to the ground (damped), stand_up brings it back from whatever pose it lies in to the stand pose,
// the e-stop folds it again. Sim noise and latency on (config/sim.yaml).
#include <cstdio>

#include "ClosedLoop.h"
#include "adaptive_locomanip/hardware/BridgeCore.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

using namespace adaptive_locomanip;

namespace {

constexpr double kDt = 0.001;       // s, the A1's 1 kHz low-level loop
constexpr double kSinkTime = 3.0;   // s of passive for the robot to come to rest on the ground

class BridgeModes : public ::testing::Test {
 protected:
  RobotParams params_ = RobotParams::load(test::sourcePath("config/a1.yaml"));
  HardwareSettings hw_ = HardwareSettings::loadFile(test::sourcePath("config/hardware.yaml"), params_);
  Scenario scenario_ = test::loadScenario("stand");
  MujocoSim sim_{scenario_.robot_model, scenario_.terrain, scenario_.object, params_,
                 ScenarioRunner::simSettings(scenario_, RunOptions{}, params_)};
  BridgeCore core_{hw_};

  void SetUp() override { sim_.reset(); }
  // Ticks the bridge (no controller command) for `duration`.
  void run(double duration) {
    const long n = std::lround(duration / kDt);
    for (long k = 0; k < n; ++k) {
      sim_.write(core_.tick(sim_.time(), sim_.read(), nullptr, 0.0));
      sim_.step();
    }
  }
  double height() const { return sim_.groundTruth().pos.z(); }
};

}  // namespace

// Measured: after 3 s passive the trunk rests at 0.057 m (calves folded onto their stops, -2.70 rad);
// 2 s of stand_up and 1 s of hold later it is at 0.258 m, tilted 0.018 rad, the worst joint 0.078 rad
// from the stand pose (the thigh's Kp 40 sags under the weight), no torque clamp; 3 s after the e-stop
// it is down again at 0.058 m.
TEST_F(BridgeModes, PassiveSinksStandUpStandsEstopFoldsAgain) {
  run(kSinkTime);
  EXPECT_EQ(core_.mode(), BridgeMode::Passive);
  const double lying = height();
  const Vec12 lying_q = sim_.read().q;
  std::printf("[modes] passive: trunk at %.3f m, q = [%.2f %.2f %.2f ...]\n", lying, lying_q[0], lying_q[1], lying_q[2]);
  EXPECT_LT(lying, 0.15);  // on the ground (the stand is ~0.27 m)

  const Transition t = core_.request(BridgeMode::StandUp, sim_.time());
  ASSERT_TRUE(t.accepted) << t.reason;
  run(hw_.stand_up.duration + 1.0);
  EXPECT_EQ(core_.mode(), BridgeMode::StandUp) << core_.status().last_reason;
  const LowState s = sim_.read();
  const double joint_err = (s.q - hw_.stand_up.pose).cwiseAbs().maxCoeff();
  const double tilt = trunkTilt(sim_.groundTruth().quat);
  std::printf("[modes] stand_up: trunk at %.3f m, tilt %.3f rad, worst joint error %.3f rad, clamps %ld\n",
              height(), tilt, joint_err, core_.status().torque_clamps);
  EXPECT_GT(height(), 0.24);
  EXPECT_LT(tilt, 0.05);
  EXPECT_LT(joint_err, 0.12);

  core_.estop(sim_.time());
  run(kSinkTime);
  EXPECT_EQ(core_.mode(), BridgeMode::Damping);
  std::printf("[modes] e-stop: trunk at %.3f m\n", height());
  EXPECT_LT(height(), 0.15);
}
