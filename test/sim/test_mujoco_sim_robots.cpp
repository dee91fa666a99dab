// Several robots in one MujocoSim scene: each stands where it is placed with its own parts (names prefixed
// `<name>/`), moves as the one-robot scene's robot does, carries its own mass and reports its own push on the
// object; a one-robot placement list is the one-robot scene bit for bit; bad robot lists and indices are refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/Rotation.h"
#include "adaptive_locomanip/model/LegKinematics.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

using namespace adaptive_locomanip;

namespace {

class MujocoSimRobotsTest : public ::testing::Test {
 protected:
  std::string model_ = test::sourcePath("mjcf/a1.xml");
  RobotParams params_ = RobotParams::load(test::sourcePath("config/a1.yaml"));
  SimSettings settings_ = makeSettings();
  TerrainSpec flat_;
  ObjectSpec none_;

  SimSettings makeSettings() const {
    SimSettings s;  // an ideal robot: no sensor noise
    s.torque_limit = params_.torque_limit;
    return s;
  }
  LowCmd standCmd() const {
    LowCmd c;
    for (int i = 0; i < kNumJoints; ++i) {
      c.motor[i].q = params_.stand_pose[i % 3];
      c.motor[i].kp = 60.0;
      c.motor[i].kd = 2.0;
    }
    return c;
  }
  static void writeAll(MujocoSim& sim, const LowCmd& c) {
    for (int r = 0; r < sim.robotCount(); ++r) sim.write(r, c);
  }
  static void run(MujocoSim& sim, double seconds) {
    for (long i = 0; i < std::lround(seconds / 0.001); ++i) sim.step();
  }
  // Lowest foot sphere bottom above the ground, from the ground truth and the joint angles.
  double lowestFoot(const MujocoSim& sim, int r) const {
    const LegKinematics kin(params_);
    const GroundTruth gt = sim.groundTruth(r);
    const LowState st = sim.read(r);
    double lowest = 1e9;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 f = gt.pos + gt.quat.toRotationMatrix() * kin.footPosition(leg, LegKinematics::legJoints(st.q, leg));
      lowest = std::min(lowest, f.z() - params_.foot_radius);
    }
    return lowest;
  }
};

const std::vector<RobotPlacement> kTwo = {RobotPlacement{"a1_left", 0.0, 0.3, 0.0},
                                          RobotPlacement{"a1_right", 0.5, -0.4, M_PI / 2}};

}  // namespace

TEST_F(MujocoSimRobotsTest, EachRobotStandsAtItsPlacementWithItsOwnPrefixedParts) {
  MujocoSim sim(model_, flat_, none_, params_, settings_, kTwo);
  ASSERT_EQ(sim.robotCount(), 2);
  EXPECT_EQ(sim.namePrefix(0), "a1_left/");
  EXPECT_EQ(sim.namePrefix(1), "a1_right/");
  EXPECT_EQ(sim.placement(1).name, "a1_right");
  for (int r = 0; r < 2; ++r) {
    SCOPED_TRACE(kTwo[r].name);
    const GroundTruth gt = sim.groundTruth(r);
    EXPECT_NEAR(gt.pos.x(), kTwo[r].x, 1e-12);
    EXPECT_NEAR(gt.pos.y(), kTwo[r].y, 1e-12);
    EXPECT_NEAR(rpyFromRotation(gt.quat.toRotationMatrix()).z(), kTwo[r].yaw, 1e-12);
    EXPECT_NEAR(lowestFoot(sim, r), 0.0, 1e-9);
    // Its IMU is its own: the heading it reports is its trunk's.
    EXPECT_NEAR(rpyFromRotation(sim.read(r).imu_quat.toRotationMatrix()).z(), kTwo[r].yaw, 1e-9);
    EXPECT_NEAR((sim.read(r).accel - Vec3(0, 0, params_.gravity)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(sim.totalRobotMass(r), params_.totalMass(), 1e-9);  // its own tree, not both
  }
}

TEST_F(MujocoSimRobotsTest, EachRobotMovesAsTheOneRobotScenesRobot) {
  // The same commands to a robot alone and to each of two robots elsewhere on flat ground, facing
  // elsewhere: the physics does not depend on where a robot stands, so the joints agree to rounding.
  MujocoSim one(model_, flat_, none_, params_, settings_);
  MujocoSim two(model_, flat_, none_, params_, settings_, kTwo);
  for (int i = 0; i < 1000; ++i) {
    LowCmd c = standCmd();
    for (int j = 0; j < kNumJoints; ++j) c.motor[j].q += 0.2 * std::sin(0.01 * i + j);
    one.write(c);
    writeAll(two, c);
    one.step();
    two.step();
  }
  const LowState ref = one.read();
  const double h = one.groundTruth().pos.z();
  for (int r = 0; r < 2; ++r) {
    SCOPED_TRACE(kTwo[r].name);
    EXPECT_LT((two.read(r).q - ref.q).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((two.read(r).dq - ref.dq).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_NEAR(two.groundTruth(r).pos.z(), h, 1e-6);
  }
  // They did move: the commands are not a stand-still.
  EXPECT_GT((ref.q - standCmd().motor[0].q * Vec12::Ones()).norm(), 0.1);
}

TEST_F(MujocoSimRobotsTest, OneRobotPlacementIsTheOneRobotSceneBitForBit) {
  ObjectSpec box;
  box.enabled = true;
  SimSettings noisy = SimSettings::load(YAML::LoadFile(test::sourcePath("config/sim.yaml"))["sim"], "sim");
  noisy.torque_limit = params_.torque_limit;
  MujocoSim a(model_, flat_, box, params_, noisy);
  MujocoSim b(model_, flat_, box, params_, noisy, {RobotPlacement{"a1_left", 0.0, 0.0, 0.0}});
  ASSERT_GT(a.sensorModel().gyroBias().norm(), 0.0);
  EXPECT_EQ(b.namePrefix(0), "");  // one robot keeps the file's own names
  for (int i = 0; i < 500; ++i) {
    LowCmd c = standCmd();
    for (int j = 0; j < kNumJoints; ++j) c.motor[j].q += 0.2 * std::sin(0.01 * i + j);
    a.write(c);
    b.write(0, c);
    a.step();
    b.step();
  }
  EXPECT_TRUE(a.read().q == b.read(0).q);
  EXPECT_TRUE(a.read().gyro == b.read(0).gyro);
  EXPECT_TRUE(a.read().accel == b.read(0).accel);
  EXPECT_TRUE(a.read().foot_force == b.read(0).foot_force);
  EXPECT_TRUE(a.groundTruth().pos == b.groundTruth(0).pos);
  EXPECT_TRUE(a.groundTruth().object_pos == b.groundTruth(0).object_pos);
}

TEST_F(MujocoSimRobotsTest, EachRobotHasItsOwnSensorNoise) {
  SimSettings noisy = SimSettings::load(YAML::LoadFile(test::sourcePath("config/sim.yaml"))["sim"], "sim");
  noisy.torque_limit = params_.torque_limit;
  ASSERT_TRUE(noisy.sensor_noise);
  MujocoSim sim(model_, flat_, none_, params_, noisy, kTwo);
  MujocoSim alone(model_, flat_, none_, params_, noisy);
  EXPECT_TRUE(sim.sensorModel(0).gyroBias() == alone.sensorModel().gyroBias());  // the first robot: `seed`
  EXPECT_FALSE(sim.sensorModel(1).gyroBias() == sim.sensorModel(0).gyroBias());  // the second: seed + 1
}

TEST_F(MujocoSimRobotsTest, PushForceOnTheObjectIsTheTouchingRobots) {
  // A 1 kg box against robot a1_right's head, pushed onto it with 30 N: that robot holds it (its push on
  // the box along +x is the 30 N less what the ground's friction, at most mu m g = 5.9 N, takes), the other
  // robot, 0.7 m away, exerts nothing.
  ObjectSpec box;
  box.enabled = true;
  box.mass = 1.0;
  box.friction = 0.6;
  box.x = kTwo[0].x + params_.head_offset_x + params_.head_half_size.x() + 0.5 * box.size.x() + 0.005;
  box.y = -0.4;
  const std::vector<RobotPlacement> robots = {RobotPlacement{"far", 0.0, 0.3, 0.0}, RobotPlacement{"near", 0.0, -0.4, 0.0}};
  MujocoSim sim(model_, flat_, box, params_, settings_, robots);
  writeAll(sim, standCmd());
  const double push = 30.0;
  sim.applyObjectForce(Vec3(-push, 0, 0));
  run(sim, 0.5);
  const GroundTruth near = sim.groundTruth(1), far = sim.groundTruth(0);
  std::printf("[sim] push of the touching robot %.3f %.3f %.3f N\n", near.object_push_force.x(),
              near.object_push_force.y(), near.object_push_force.z());
  ASSERT_TRUE(near.has_push_force);
  EXPECT_TRUE(near.object_contact);
  EXPECT_FALSE(far.object_contact);
  // Measured (29.0, -0.04, 4.5) N: the z part is the head's contact friction on the box.
  EXPECT_GE(near.object_push_force.x(), push - box.friction * box.mass * params_.gravity - 0.5);
  EXPECT_LE(near.object_push_force.x(), push + 0.5);
  EXPECT_EQ(far.object_push_force.norm(), 0.0);
}

TEST_F(MujocoSimRobotsTest, BadRobotListsAndIndicesAreRefused) {
  EXPECT_THROW(MujocoSim(model_, flat_, none_, params_, settings_, {}), std::runtime_error);
  EXPECT_THROW(MujocoSim(model_, flat_, none_, params_, settings_, {RobotPlacement{"a"}, RobotPlacement{"a"}}),
               std::runtime_error);
  EXPECT_THROW(MujocoSim(model_, flat_, none_, params_, settings_, {RobotPlacement{"a/b"}, RobotPlacement{"c"}}),
               std::runtime_error);
  MujocoSim sim(model_, flat_, none_, params_, settings_, kTwo);
  EXPECT_THROW(sim.read(2), std::out_of_range);
  EXPECT_THROW(sim.write(-1, LowCmd{}), std::out_of_range);
  EXPECT_THROW(sim.groundTruth(2), std::out_of_range);
  EXPECT_TRUE(sim.read().q == sim.read(0).q);  // RobotIo's read() is the first robot's
}

TEST_F(MujocoSimRobotsTest, OtherRobotFilesReplicateToo) {
  // The vendor model (separate foot bodies, full inertia tensors) and a perturbed corner with a payload
  // body: two copies load, stand and weigh one robot each.
  for (const std::string file : {"test/models/a1_vendor.xml", "test/models/corners/payload_front.xml"}) {
    SCOPED_TRACE(file);
    const std::string path = test::sourcePath(file);
    MujocoSim one(path, flat_, none_, params_, settings_);
    MujocoSim two(path, flat_, none_, params_, settings_, kTwo);
    EXPECT_NEAR(two.totalRobotMass(0), one.totalRobotMass(), 1e-9);
    EXPECT_NEAR(two.totalRobotMass(1), one.totalRobotMass(), 1e-9);
    writeAll(two, standCmd());
    run(two, 0.5);
    for (int r = 0; r < 2; ++r) EXPECT_GT(two.groundTruth(r).pos.z(), 0.2);
  }
}

TEST_F(MujocoSimRobotsTest, ARobotFileWithDefaultsSensorsExclusionsAndAKeyframeReplicates) {
  // What Menagerie-style files hold beyond mjcf/a1.xml: default classes (shared, not prefixed), its own
  // floor (repeated, and disabled like the one-robot scene's), a contact exclusion and a sensor naming its
  // parts (prefixed with them), a keyframe (one robot's: dropped).
  std::ifstream in(model_);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto insertAfter = [&](const std::string& anchor, const std::string& what) {
    const auto at = text.find(anchor);
    ASSERT_NE(at, std::string::npos) << anchor;
    text.insert(at + anchor.size(), what);
  };
  insertAfter("<size nconmax=\"200\" njmax=\"1000\"/>",
              "\n  <default><default class=\"leg\"><joint armature=\"0.01\"/></default></default>");
  insertAfter("<worldbody>", "\n    <geom name=\"floor\" type=\"plane\" size=\"5 5 0.1\"/>");
  insertAfter("</actuator>",
              "\n  <contact><exclude body1=\"trunk\" body2=\"FR_hip\"/></contact>"
              "\n  <sensor><jointpos name=\"fr_hip_pos\" joint=\"FR_hip_joint\"/></sensor>"
              "\n  <keyframe><key name=\"home\" time=\"0\"/></keyframe>");
  const auto joint = text.find("name=\"FR_hip_joint\"");
  ASSERT_NE(joint, std::string::npos);
  text.insert(joint, "class=\"leg\" ");
  const std::string path = "/tmp/mujoco_sim_robots_rich_" + std::to_string(::getpid()) + ".xml";
  std::ofstream(path) << text;
  {
    MujocoSim one(path, flat_, none_, params_, settings_);
    MujocoSim two(path, flat_, none_, params_, settings_, kTwo);
    writeAll(two, standCmd());
    one.write(standCmd());
    run(two, 0.5);
    run(one, 0.5);
    for (int r = 0; r < 2; ++r) {
      SCOPED_TRACE(kTwo[r].name);
      EXPECT_NEAR(two.groundTruth(r).pos.z(), one.groundTruth().pos.z(), 1e-6);  // stands on our ground only
      EXPECT_NEAR(two.totalRobotMass(r), one.totalRobotMass(), 1e-9);
    }
  }
  std::remove(path.c_str());
}
