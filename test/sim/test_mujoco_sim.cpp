// MujocoSim against physically necessary outcomes: contact at reset, gravity in the IMU, weight on the
// feet, torque clamping, the friction MuJoCo actually uses, scenario events, slope height, errors and
// determinism; the robot's side: MuJoCo's IMU sensors against ground truth, the sensor model's noise
// statistics and seeding, command latency, the motor's torque-speed limit.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/Rotation.h"
#include "adaptive_locomanip/model/LegKinematics.h"
#include "adaptive_locomanip/sim/MotorModel.h"
#include "adaptive_locomanip/sim/MujocoSim.h"
#include "adaptive_locomanip/sim/SensorModel.h"

using namespace adaptive_locomanip;

namespace {

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A temporary directory removed with its files at scope exit.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/mujoco_sim_testXXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
    dir_ = tmpl;
  }
  ~TempDir() {
    for (const auto& f : files_) std::remove(f.c_str());
    for (const auto& d : dirs_) rmdir(d.c_str());
    rmdir(dir_.c_str());
  }
  const std::string& path() const { return dir_; }
  void addDir(const std::string& name) { dirs_.push_back(dir_ + "/" + name); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = dir_ + "/" + name;
    std::ofstream(p, std::ios::binary) << text;
    files_.push_back(p);
    return p;
  }

 private:
  std::string dir_;
  std::vector<std::string> files_, dirs_;
};

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size()))
    s.replace(pos, from.size(), to);
  return s;
}

class MujocoSimTest : public ::testing::Test {
 protected:
  std::string model_ = test::sourcePath("mjcf/a1.xml");
  RobotParams params_ = RobotParams::load(test::sourcePath("config/a1.yaml"));
  SimSettings settings_ = makeSettings();
  TerrainSpec flat_;
  ObjectSpec none_;

  SimSettings makeSettings() const {
    SimSettings s;
    s.torque_limit = params_.torque_limit;
    return s;
  }
  LowCmd standCmd(double kp = 60.0, double kd = 2.0) const {
    LowCmd c;
    for (int i = 0; i < kNumJoints; ++i) {
      c.motor[i].q = params_.stand_pose[i % 3];
      c.motor[i].kp = kp;
      c.motor[i].kd = kd;
    }
    return c;
  }
  // World positions of the foot sphere centres from the ground truth and LegKinematics.
  PerLeg<Vec3> feetWorld(const MujocoSim& sim) const {
    const LegKinematics kin(params_);
    const GroundTruth gt = sim.groundTruth();
    const LowState st = sim.read();
    PerLeg<Vec3> out;
    for (int leg = 0; leg < kNumLegs; ++leg)
      out[leg] = gt.pos + gt.quat.toRotationMatrix() * kin.footPosition(leg, LegKinematics::legJoints(st.q, leg));
    return out;
  }
  static void run(MujocoSim& sim, double seconds) {
    const long n = std::lround(seconds / 0.001);
    for (long i = 0; i < n; ++i) sim.step();
  }
};

TEST_F(MujocoSimTest, ResetPutsFeetOnTheGroundAndImuReadsGravityUp) {
  MujocoSim sim(model_, flat_, none_, params_, settings_);
  const auto feet = feetWorld(sim);
  double lowest = 1e9;
  for (const auto& f : feet) lowest = std::min(lowest, f.z() - params_.foot_radius);
  EXPECT_NEAR(lowest, 0.0, 1e-9);
  for (const auto& f : feet) EXPECT_NEAR(f.z() - params_.foot_radius, 0.0, 1e-6);  // symmetric stand pose
  const LowState st = sim.read();
  EXPECT_NEAR((st.accel - Vec3(0, 0, params_.gravity)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(st.imu_quat.isApprox(Quat::Identity()));
  EXPECT_EQ(st.time, 0.0);
  for (int i = 0; i < kNumJoints; ++i) EXPECT_EQ(st.q[i], params_.stand_pose[i % 3]);
  EXPECT_NEAR(sim.totalRobotMass(), params_.totalMass(), 1e-9);
}

TEST_F(MujocoSimTest, StandPdHoldsTheRobotAndFeetCarryItsWeight) {
  MujocoSim sim(model_, flat_, none_, params_, settings_);
  const double h0 = sim.groundTruth().pos.z();
  sim.write(standCmd());
  double minH = 1e9, maxH = -1e9;
  double forceSum = 0.0;
  Vec3 accelErrSum = Vec3::Zero();
  int samples = 0;
  for (int i = 0; i < 2000; ++i) {
    sim.step();
    const double h = sim.groundTruth().pos.z();
    minH = std::min(minH, h);
    maxH = std::max(maxH, h);
    if (i >= 1500) {
      const LowState st = sim.read();
      for (double f : st.foot_force) forceSum += f;
      // At rest the specific force is gravity reversed, seen in the (slightly tilted) body frame.
      accelErrSum += st.accel - st.imu_quat.toRotationMatrix().transpose() * Vec3(0, 0, params_.gravity);
      ++samples;
    }
  }
  const double weight = sim.totalRobotMass() * params_.gravity;
  EXPECT_GT(minH, 0.75 * h0) << "the robot sagged or fell";
  EXPECT_LT(maxH, h0 + 0.01);
  EXPECT_NEAR(forceSum / samples, weight, 0.05 * weight);
  EXPECT_LT((accelErrSum / samples).norm(), 0.05);
  const Vec3 rpy = rpyFromRotation(sim.groundTruth().quat.toRotationMatrix());
  EXPECT_LT(std::abs(rpy.x()), 0.05);
  EXPECT_LT(std::abs(rpy.y()), 0.05);
  std::printf("stand: h0 %.4f m, final %.4f m, mean foot force %.2f N (weight %.2f N)\n", h0,
              sim.groundTruth().pos.z(), forceSum / samples, weight);
}

// The diagnostics' ground truth (test_foot_friction): the ground's force on the feet carries the standing
// robot's weight upwards with no net horizontal part, and the standing feet do not slide.
TEST_F(MujocoSimTest, FootContactForcesCarryTheWeightAndStandingFeetDoNotSlide) {
  MujocoSim sim(model_, flat_, none_, params_, settings_);
  sim.write(standCmd());
  Vec3 sum = Vec3::Zero();
  double slip_max = 0.0;
  int samples = 0;
  for (int i = 0; i < 2000; ++i) {
    sim.step();
    if (i < 1500) continue;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      sum += sim.footContactForces()[leg];
      const Vec3 v = sim.footSlipVelocity(leg);
      slip_max = std::max(slip_max, std::hypot(v.x(), v.y()));
    }
    ++samples;
  }
  const double weight = sim.totalRobotMass() * params_.gravity;
  const Vec3 mean = sum / samples;
  EXPECT_NEAR(mean.z(), weight, 0.05 * weight);
  EXPECT_LT(std::hypot(mean.x(), mean.y()), 0.01 * weight);
  EXPECT_LT(slip_max, 1e-3);  // m/s
  EXPECT_THROW(sim.footSlipVelocity(kNumLegs), std::runtime_error);
}

TEST_F(MujocoSimTest, TorqueIsClampedToTheLimit) {
  MujocoSim sim(model_, flat_, none_, params_, settings_);
  LowCmd c = standCmd(1e6, 0.0);
  for (int i = 0; i < kNumJoints; ++i) c.motor[i].q += (i % 2 ? 0.5 : -0.5);
  sim.write(c);
  for (int k = 0; k < 5; ++k) {
    sim.step();
    const LowState st = sim.read();
    for (int i = 0; i < kNumJoints; ++i) EXPECT_LE(std::abs(st.tau[i]), params_.torque_limit);
    if (k == settings_.latencySteps()) {  // the first step the command is applied in
      for (int i = 0; i < kNumJoints; ++i) EXPECT_EQ(std::abs(st.tau[i]), params_.torque_limit) << i;
    }
  }
}

TEST_F(MujocoSimTest, ObjectGroundFrictionIsTheObjectsAndFootFrictionIsTheTerrains) {
  TerrainSpec sticky;
  sticky.friction = 1.5;  // far above the object's: max-mixing would keep the box still
  ObjectSpec box;
  box.enabled = true;
  box.mass = 5.0;
  box.friction = 0.3;
  box.x = 0.0;
  box.y = 1.5;  // beside the robot
  const double mumg = box.friction * box.mass * params_.gravity;
  {
    MujocoSim sim(model_, sticky, box, params_, settings_);
    sim.write(standCmd());
    run(sim, 0.2);
    const Vec3 p0 = sim.groundTruth().object_pos;
    sim.applyObjectForce(Vec3(0.8 * mumg, 0, 0));
    run(sim, 1.0);
    // MuJoCo's soft friction lets a stuck box creep: 0.05 mm in this second with impratio 100 (0.7 mm at
    // impratio 1); sliding would be metres.
    EXPECT_LT((sim.groundTruth().object_pos - p0).head<2>().norm(), 5e-3) << "below mu m g the box must stay";
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto mus = sim.footContactFrictions(leg);
      ASSERT_FALSE(mus.empty()) << legName(leg) << " not in contact";
      for (double mu : mus) EXPECT_EQ(mu, sticky.friction) << legName(leg);
    }
  }
  {
    MujocoSim sim(model_, sticky, box, params_, settings_);
    run(sim, 0.2);
    const Vec3 p0 = sim.groundTruth().object_pos;
    const double F = 1.2 * mumg, T = 1.0;
    sim.applyObjectForce(Vec3(F, 0, 0));
    run(sim, T);
    const double expected = 0.5 * (F - mumg) / box.mass * T * T;  // Coulomb sliding from rest
    const Vec3 dp = sim.groundTruth().object_pos - p0;
    EXPECT_NEAR(dp.x(), expected, 0.15 * expected);
    EXPECT_LT(std::abs(dp.y()), 0.01);
  }
}

TEST_F(MujocoSimTest, FrictionPatchFrictionIsInEffectForAFootOnIt) {
  TerrainSpec t;
  t.friction = 0.5;
  FrictionPatch p;
  p.x_min = 0.0;
  p.x_max = 0.5;
  p.y_min = -0.5;
  p.y_max = -0.02;  // under the right front foot only
  p.friction = 0.9;
  t.patches.push_back(p);
  MujocoSim sim(model_, t, none_, params_, settings_);
  const auto feet = feetWorld(sim);
  EXPECT_NEAR(feet[FR].z() - params_.foot_radius, 0.0, 1e-9) << "the FR foot starts on the flat ground: patches have no height";
  sim.write(standCmd());
  run(sim, 0.5);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto mus = sim.footContactFrictions(leg);
    ASSERT_FALSE(mus.empty()) << legName(leg);
    for (double mu : mus) EXPECT_EQ(mu, leg == FR ? p.friction : t.friction) << legName(leg);
  }
}

TEST_F(MujocoSimTest, ObjectWithoutItsOwnFrictionSlidesWithTheGroundUnderIt) {
  TerrainSpec t;
  t.friction = 0.3;
  FrictionPatch grass;
  grass.x_min = 1.0;
  grass.x_max = 3.0;
  grass.y_min = -3.0;
  grass.y_max = 3.0;
  grass.friction = 0.8;
  t.patches.push_back(grass);
  ObjectSpec box;
  box.enabled = true;
  box.mass = 5.0;
  box.friction = 1.5;  // ignored when not given: were it used, neither box would slide
  box.friction_given = false;
  box.y = 1.5;  // beside the robot
  const double mg = box.mass * params_.gravity;
  const double F = 0.55 * mg;  // between mu m g on the hardwood (0.3) and on the grass (0.8)
  for (const double x : {0.0, 2.0}) {
    box.x = x;
    const double mu = t.frictionAt(x, box.y);
    MujocoSim sim(model_, t, box, params_, settings_);
    sim.write(standCmd());
    run(sim, 0.2);
    const auto mus = sim.objectGroundFrictions();
    ASSERT_FALSE(mus.empty()) << "box at x = " << x << " not on the ground";
    for (double m : mus) EXPECT_EQ(m, mu) << "box at x = " << x;
    const Vec3 p0 = sim.groundTruth().object_pos;
    sim.applyObjectForce(Vec3(F, 0, 0));
    run(sim, 1.0);
    const double moved = sim.groundTruth().object_pos.x() - p0.x();
    if (mu < 0.55) {
      EXPECT_NEAR(moved, 0.5 * (F - mu * mg) / box.mass, 0.15 * 0.5 * (F - mu * mg) / box.mass);
    } else {
      EXPECT_LT(std::abs(moved), 5e-3) << "on the grass the box must stay";
    }
  }
}

TEST_F(MujocoSimTest, ObjectContactIsTheHeadTouchingTheObject) {
  ObjectSpec box;
  box.enabled = true;
  box.mass = 2.0;
  box.friction = 0.3;
  box.x = params_.head_offset_x + params_.head_half_size.x() + 0.5 * box.size.x() + 0.05;  // 5 cm ahead
  box.events = {{1.5, ObjectEvent::Type::Remove, 0.0}};
  MujocoSim sim(model_, flat_, box, params_, settings_);
  sim.write(standCmd());
  run(sim, 0.3);
  EXPECT_FALSE(sim.groundTruth().object_contact) << "a box 5 cm ahead does not touch";
  sim.applyObjectForce(Vec3(-1.5 * box.friction * box.mass * params_.gravity, 0, 0));  // slides back onto the head
  run(sim, 1.0);
  EXPECT_TRUE(sim.groundTruth().object_contact);
  sim.applyObjectForce(Vec3::Zero());
  run(sim, 0.3);  // past the Remove event
  EXPECT_FALSE(sim.groundTruth().object_contact);
}

TEST_F(MujocoSimTest, EventsChangeMassRemoveAndPlaceTheObject) {
  ObjectSpec box;
  box.enabled = true;
  box.mass = 5.0;
  box.x = 0.6;
  // Deliberately out of order: the sim applies them in time order.
  box.events = {{0.3, ObjectEvent::Type::PlaceAhead, 0.1}, {0.1, ObjectEvent::Type::AddMass, 2.0},
                {0.2, ObjectEvent::Type::Remove, 0.0}};
  MujocoSim sim(model_, flat_, box, params_, settings_);
  sim.write(standCmd());
  while (sim.time() < 0.0985) sim.step();
  EXPECT_EQ(sim.objectMass(), 5.0);
  sim.step();  // new time 0.1: AddMass is due
  EXPECT_NEAR(sim.time(), 0.1, 1e-9);
  EXPECT_EQ(sim.objectMass(), 7.0);
  while (sim.time() < 0.2 - 1e-9) sim.step();
  {
    const GroundTruth gt = sim.groundTruth();
    const Vec3 side = gt.quat.toRotationMatrix().transpose() * (gt.object_pos - gt.pos);
    EXPECT_GT(std::abs(side.y()), 9.0) << "Remove must move the object out of the robot's path";
    EXPECT_LT(std::abs(side.x()), 0.5);
    EXPECT_LT(gt.object_vel.norm(), 0.05);
    EXPECT_NEAR(gt.object_pos.z(), 0.5 * box.size.z(), 0.003);
  }
  while (sim.time() < 0.3 - 1e-9) sim.step();
  {
    const GroundTruth gt = sim.groundTruth();
    const double yaw = rpyFromRotation(gt.quat.toRotationMatrix()).z();
    const Vec3 heading(std::cos(yaw), std::sin(yaw), 0.0);
    const Vec3 headFront = gt.pos + rotationZ(yaw) * Vec3(params_.head_offset_x + params_.head_half_size.x(), 0, 0);
    const double rearGap = (gt.object_pos - headFront).dot(heading) - 0.5 * box.size.x();
    EXPECT_NEAR(rearGap, 0.1, 2e-3);
    EXPECT_NEAR((gt.object_pos - headFront).dot(Vec3(-heading.y(), heading.x(), 0)), 0.0, 2e-3);
    EXPECT_NEAR(gt.object_pos.z(), 0.5 * box.size.z(), 0.003);
  }
  run(sim, 0.5);
  EXPECT_EQ(sim.objectMass(), 7.0) << "each event applies once";
  // reset restores the scenario's object.
  sim.reset();
  EXPECT_EQ(sim.objectMass(), 5.0);
  EXPECT_NEAR(sim.groundTruth().object_pos.x(), box.x, 1e-12);
}

TEST_F(MujocoSimTest, BoxOnTheSlopeRestsAtTheSlopeHeight) {
  TerrainSpec t;
  t.slope.enabled = true;
  t.slope.start_x = 1.0;
  t.slope.angle = 0.15;
  ObjectSpec box;
  box.enabled = true;
  box.friction = 0.8;  // above tan(0.15): it must not slide
  box.x = 2.0;
  MujocoSim sim(model_, t, box, params_, settings_);
  sim.write(standCmd());
  run(sim, 1.0);
  const GroundTruth gt = sim.groundTruth();
  const Mat3 R = gt.object_quat.toRotationMatrix();
  const Vec3 bottom = gt.object_pos - R.col(2) * (0.5 * box.size.z());
  EXPECT_NEAR(bottom.z(), t.heightAt(bottom.x(), bottom.y()), 2e-3);
  EXPECT_GT(bottom.z(), 0.1) << "the box is on the slope, not on the flat ground";
  EXPECT_NEAR(rpyFromRotation(R).y(), -t.slope.angle, 0.01);  // tilted nose-up with the slope
  EXPECT_NEAR(gt.object_pos.x(), box.x - std::sin(t.slope.angle) * 0.5 * box.size.z(), 5e-3);
  EXPECT_LT(gt.object_vel.norm(), 0.01);
  // The robot stands on the flat part, unaffected by the slope plane.
  EXPECT_GT(sim.groundTruth().pos.z(), 0.2);
}

TEST_F(MujocoSimTest, MissingJointOrBadModelGivesAClearError) {
  TempDir tmp;
  const std::string text = readFile(model_);
  const std::string broken = tmp.write("broken.xml", replaceAll(text, "RL_calf_joint", "RL_knee_joint"));
  try {
    MujocoSim sim(broken, flat_, none_, params_, settings_);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("RL_calf_joint"), std::string::npos) << e.what();
  }
  const std::string noFoot = tmp.write("nofoot.xml", replaceAll(text, "name=\"FL_foot\" type=\"sphere\" pos=\"0 0 -0.2\" size=\"0.02\"",
                                                               "name=\"FL_foot\" type=\"box\" pos=\"0 0 -0.2\" size=\"0.02 0.02 0.02\""));
  try {
    MujocoSim sim(noFoot, flat_, none_, params_, settings_);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("FL_calf"), std::string::npos) << e.what();
  }
  const std::string garbage = tmp.write("garbage.xml", "<mujoco><worldbody><body name=\"trunk\"></mujoco>");
  try {
    MujocoSim sim(garbage, flat_, none_, params_, settings_);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo cannot load"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MujocoSim(tmp.write("missing_dir_file.xml", "") + ".nope", flat_, none_, params_, settings_),
               std::runtime_error);
}

// Without plain motors (none, or Menagerie-like position servos) the torque goes through qfrc_applied and
// the servo is neutralised: the motion must be the one with plain motors.
TEST_F(MujocoSimTest, ActuationWithoutPlainMotorsMatchesMotors) {
  TempDir tmp;
  const std::string text = readFile(model_);
  const auto a0 = text.find("  <actuator>"), a1 = text.find("</actuator>") + std::string("</actuator>\n").size();
  const std::string noAct = tmp.write("noact.xml", text.substr(0, a0) + text.substr(a1));
  std::string servoText = text;
  servoText = replaceAll(servoText, "<motor ", "<position kp=\"50\" ");
  servoText = replaceAll(servoText, " gear=\"1\" ctrllimited=\"true\"", " ctrllimited=\"true\"");
  const std::string servo = tmp.write("servo.xml", servoText);
  ObjectSpec box;
  box.enabled = true;
  MujocoSim ref(model_, flat_, box, params_, settings_);
  MujocoSim a(noAct, flat_, box, params_, settings_);
  MujocoSim b(servo, flat_, box, params_, settings_);
  for (int i = 0; i < 300; ++i) {
    LowCmd c = standCmd();
    for (int j = 0; j < kNumJoints; ++j) c.motor[j].tau = 3.0 * std::sin(0.02 * i + j);
    ref.write(c);
    a.write(c);
    b.write(c);
    ref.step();
    a.step();
    b.step();
  }
  const LowState r = ref.read(), sa = a.read(), sb = b.read();
  EXPECT_LT((r.q - sa.q).norm(), 1e-6);
  EXPECT_LT((r.q - sb.q).norm(), 1e-6);
  EXPECT_LT((ref.groundTruth().pos - b.groundTruth().pos).norm(), 1e-6);
}

// A Menagerie-style scene: the robot included from another file, with its own floor plane, which must not
// collide (our ground is the only ground), and its own <option>/<size>, which the scene must accept.
TEST_F(MujocoSimTest, IncludedRobotWithItsOwnFloorUsesOurGround) {
  TempDir tmp;
  tmp.write("robot.xml", readFile(model_));
  const std::string scene = tmp.write(
      "scene.xml",
      "<mujoco model=\"scene\">\n  <include file=\"robot.xml\"/>\n  <option timestep=\"0.005\"/>\n"
      "  <worldbody>\n    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" pos=\"0 0 0.05\"/>\n"
      "  </worldbody>\n</mujoco>\n");
  MujocoSim sim(scene, flat_, none_, params_, settings_);
  sim.write(standCmd());
  run(sim, 0.5);
  EXPECT_NEAR(sim.time(), 0.5, 1e-9) << "settings.timestep wins over the file's";
  const auto feet = feetWorld(sim);
  for (const auto& f : feet) EXPECT_LT(f.z() - params_.foot_radius, 0.01) << "feet must stand on z = 0, not the floor";
  double fsum = 0.0;
  for (double f : sim.read().foot_force) fsum += f;
  EXPECT_GT(fsum, 0.5 * sim.totalRobotMass() * params_.gravity);
}

// Relative asset paths must survive the move of the composed scene to /tmp: a relative meshdir, and a model
// with relative mesh files and no meshdir at all.
TEST_F(MujocoSimTest, RelativeMeshPathsAreResolvedAgainstTheModelFolder) {
  TempDir tmp;
  // A binary STL tetrahedron.
  std::string stl(80, '\0');
  const float tris[4][12] = {{0, 0, -1, 0, 0, 0, 0.05f, 0, 0, 0, 0.05f, 0},
                             {0, -1, 0, 0, 0, 0, 0, 0, 0.05f, 0.05f, 0, 0},
                             {-1, 0, 0, 0, 0, 0, 0, 0.05f, 0, 0, 0, 0.05f},
                             {1, 1, 1, 0.05f, 0, 0, 0, 0.05f, 0, 0, 0, 0.05f}};
  const uint32_t n = 4;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    stl.append(reinterpret_cast<const char*>(t), sizeof(t));
    stl.append(2, '\0');
  }
  mkdir((tmp.path() + "/meshes").c_str(), 0700);
  tmp.write("meshes/tet.stl", stl);
  tmp.write("tet.stl", stl);
  tmp.addDir("meshes");
  const std::string text = readFile(model_);
  const std::string compiler = "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>";
  const std::string trunkGeom = "<freejoint name=\"floating_base\"/>";
  const std::string meshGeom = trunkGeom + "<geom type=\"mesh\" mesh=\"tet\" contype=\"0\" conaffinity=\"0\"/>";
  ASSERT_NE(text.find(compiler), std::string::npos);
  const std::string withDir = replaceAll(
      replaceAll(text, compiler,
                 "<compiler angle=\"radian\" inertiafromgeom=\"false\" meshdir=\"meshes\"/>"
                 "<asset><mesh name=\"tet\" file=\"tet.stl\"/></asset>"),
      trunkGeom, meshGeom);
  const std::string noDir = replaceAll(
      replaceAll(text, compiler, compiler + "<asset><mesh name=\"tet\" file=\"tet.stl\"/></asset>"), trunkGeom,
      meshGeom);
  for (const std::string& f : {tmp.write("with_meshdir.xml", withDir), tmp.write("no_meshdir.xml", noDir)}) {
    EXPECT_NO_THROW({
      MujocoSim sim(f, flat_, none_, params_, settings_);
      sim.step();
    }) << f;
  }
}

TEST_F(MujocoSimTest, SameInputsGiveBitIdenticalStates) {
  ObjectSpec box;
  box.enabled = true;
  box.events = {{0.2, ObjectEvent::Type::AddMass, 1.0}};
  TerrainSpec t;
  t.patches.push_back(FrictionPatch{0.0, 0.5, -0.5, 0.0, 0.9});
  auto runOnce = [&](MujocoSim& sim) {
    for (int i = 0; i < 500; ++i) {
      LowCmd c = standCmd();
      for (int j = 0; j < kNumJoints; ++j) c.motor[j].q += 0.2 * std::sin(0.01 * i + j);
      sim.write(c);
      sim.step();
    }
    return std::make_pair(sim.read(), sim.groundTruth());
  };
  MujocoSim s1(model_, t, box, params_, settings_);
  MujocoSim s2(model_, t, box, params_, settings_);
  const auto r1 = runOnce(s1), r2 = runOnce(s2);
  s1.reset();
  const auto r3 = runOnce(s1);
  for (const auto* r : {&r2, &r3}) {
    EXPECT_TRUE(r1.first.q == r->first.q);
    EXPECT_TRUE(r1.first.dq == r->first.dq);
    EXPECT_TRUE(r1.first.tau == r->first.tau);
    EXPECT_TRUE(r1.first.accel == r->first.accel);
    EXPECT_TRUE(r1.first.foot_force == r->first.foot_force);
    EXPECT_TRUE(r1.second.pos == r->second.pos);
    EXPECT_TRUE(r1.second.vel == r->second.vel);
    EXPECT_TRUE(r1.second.object_pos == r->second.object_pos);
    EXPECT_TRUE(r1.second.quat.coeffs() == r->second.quat.coeffs());
  }
  EXPECT_GT((r1.second.pos - Vec3(0, 0, r1.second.pos.z())).norm() + std::abs(r1.first.dq.norm()), 0.0);
}

TEST_F(MujocoSimTest, DivergenceThrowsNamingTheTime) {
  SimSettings wild = settings_;
  wild.torque_limit = 1e12;  // above the MJCF ctrlrange: the torque goes through qfrc_applied unclamped
  MujocoSim sim(model_, flat_, none_, params_, wild);
  LowCmd c;
  for (auto& m : c.motor) m.tau = 1e12;
  sim.write(c);
  try {
    for (int i = 0; i < 10; ++i) sim.step();
    FAIL() << "expected a divergence error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("MuJoCo simulation diverged at t=", 0), 0u) << e.what();
  }
}

// The closed-loop tests run on the legged_control mass split: it loads and stands like the default.
TEST_F(MujocoSimTest, UrdfSplitModelLoadsAndStands) {
  const RobotParams split = RobotParams::load(test::sourcePath("test/models/a1_urdf_split.yaml"));
  MujocoSim sim(test::sourcePath("test/models/a1_urdf_split.xml"), flat_, none_, split, settings_);
  EXPECT_NEAR(sim.totalRobotMass(), 12.776, 1e-9);
  sim.write(standCmd());
  run(sim, 1.0);
  double fsum = 0.0;
  for (double f : sim.read().foot_force) fsum += f;
  EXPECT_NEAR(fsum, 12.776 * split.gravity, 0.05 * 12.776 * split.gravity);
  EXPECT_GT(sim.groundTruth().pos.z(), 0.2);
}

// ---- The robot's side: sensors, noise, latency, motor limits ----

// A sinusoidal PD command that keeps the robot moving without falling (open loop: the same physics
// whatever the sensors report).
LowCmd wiggleCmd(const RobotParams& p, int i) {
  LowCmd c;
  for (int j = 0; j < kNumJoints; ++j) {
    c.motor[j].q = p.stand_pose[j % 3] + 0.15 * std::sin(0.02 * i + j);
    c.motor[j].kp = 60.0;
    c.motor[j].kd = 2.0;
  }
  return c;
}

// Noise off: the gyro and quaternion are of the state read() reports (mj_step1 after each step), q and
// dq are the true ones. (The accelerometer is MuJoCo's, from the step's qacc: it differs from a finite
// difference of the velocity by MuJoCo's implicit integration of the joint damping in the Euler step.)
TEST_F(MujocoSimTest, IdealSensorsEqualGroundTruth) {
  MujocoSim sim(model_, flat_, none_, params_, settings_);
  double maxOmega = 0.0;
  for (int i = 0; i < 400; ++i) {
    sim.write(wiggleCmd(params_, i));
    sim.step();
    const LowState st = sim.read();
    const GroundTruth gt = sim.groundTruth();
    EXPECT_EQ(st.time, sim.time());
    EXPECT_LT((st.gyro - gt.omega_body).norm(), 1e-9) << i;
    EXPECT_LT(st.imu_quat.angularDistance(gt.quat), 1e-9) << i;
    maxOmega = std::max(maxOmega, gt.omega_body.norm());
  }
  EXPECT_GT(maxOmega, 0.01) << "the test needs a moving trunk";
}

// In free fall (high above the ground, no torques, legs at rest relative to the trunk) the specific
// force is zero: the accelerometer reads 0, whatever the trunk's height.
TEST_F(MujocoSimTest, InFreeFallTheAccelerometerReadsZero) {
  SimSettings s = settings_;
  s.initial_height = 2.0;
  MujocoSim sim(model_, flat_, none_, params_, s);
  for (int i = 0; i < 100; ++i) sim.step();
  const LowState st = sim.read();
  EXPECT_LT(sim.groundTruth().vel.z(), -0.9) << "the robot should be falling";
  EXPECT_LT(st.accel.norm(), 1e-6);
  EXPECT_LT(st.gyro.norm(), 1e-9);
}

TEST_F(MujocoSimTest, AtRestTheAccelerometerReadsPlusGUpAndTheGyroTheTrueRate) {
  MujocoSim sim(model_, flat_, none_, params_, settings_);
  sim.write(standCmd());
  run(sim, 1.5);
  const LowState st = sim.read();
  const GroundTruth gt = sim.groundTruth();
  // At rest the specific force is gravity reversed: +g along the world's up, seen in the body frame.
  const Vec3 up = gt.quat.toRotationMatrix().transpose() * Vec3(0, 0, params_.gravity);
  EXPECT_LT((st.accel - up).norm(), 0.01);
  EXPECT_NEAR(st.accel.z(), params_.gravity, 0.01);
  EXPECT_LT((st.gyro - gt.omega_body).norm(), 1e-9);
  EXPECT_LT(gt.omega_body.norm(), 0.01);
}

// A robot file's own imu site, offset and turned on the trunk, is the IMU; readings come back in trunk axes.
TEST_F(MujocoSimTest, ARobotFilesOwnImuSiteIsUsedAndReadInTrunkAxes) {
  TempDir tmp;
  const std::string text = replaceAll(readFile(model_), "<freejoint name=\"floating_base\"/>",
                                      "<freejoint name=\"floating_base\"/>\n      <site name=\"imu\" pos=\"0.05 0.01 0.02\" "
                                      "quat=\"0.7071067811865476 0 0 0.7071067811865476\"/>");
  const std::string path = tmp.write("imu_site.xml", text);
  MujocoSim sim(path, flat_, none_, params_, settings_);
  for (int i = 0; i < 200; ++i) {
    sim.write(wiggleCmd(params_, i));
    sim.step();
  }
  const LowState st = sim.read();
  const GroundTruth gt = sim.groundTruth();
  EXPECT_GT(gt.omega_body.norm(), 1e-3);
  EXPECT_LT((st.gyro - gt.omega_body).norm(), 1e-9);
  EXPECT_LT(st.imu_quat.angularDistance(gt.quat), 1e-9);
  const std::string misplaced = tmp.write("misplaced.xml", replaceAll(text, "<site name=\"imu\"", "<site name=\"other\""));
  const std::string onCalf = tmp.write(
      "on_calf.xml", replaceAll(readFile(model_), "<body name=\"FR_calf\"", "<site name=\"imu\"/><body name=\"FR_calf\""));
  EXPECT_NO_THROW(MujocoSim(misplaced, flat_, none_, params_, settings_));  // no imu site: one is added
  EXPECT_THROW(MujocoSim(onCalf, flat_, none_, params_, settings_), std::runtime_error);
}

SimSettings noisy(SimSettings s, std::uint64_t seed) {
  s.sensor_noise = true;
  s.seed = seed;
  return s;
}

TEST_F(MujocoSimTest, GyroNoiseAtRestHasTheConfiguredWhiteNoise) {
  SimSettings s = noisy(settings_, 3);
  s.noise.imu.gyro_noise_density = 2.44e-4;  // rad/s/sqrt(Hz): per-sample std 2.44e-4 / sqrt(0.001 s)
  const double expected = 2.44e-4 / std::sqrt(s.timestep);
  MujocoSim sim(model_, flat_, none_, params_, s);
  sim.write(standCmd());
  run(sim, 1.0);
  const int n = 5000;
  Vec3 sum = Vec3::Zero(), sq = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    sim.step();
    const Vec3 w = sim.read().gyro;
    sum += w;
    sq += w.cwiseProduct(w);
  }
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / n;
    const double sd = std::sqrt(sq[k] / n - mean * mean);
    EXPECT_NEAR(sd, expected, 0.2 * expected) << "axis " << k;
    EXPECT_LT(std::abs(mean), 0.1 * expected) << "axis " << k << ": no bias was configured";
  }
}

// Over an ensemble of seeds the bias spreads like walk * sqrt(t): 16 times the time, 4 times the std.
TEST(SensorModel, BiasRandomWalkGrowsLikeSqrtT) {
  SensorNoiseSettings noise;
  noise.imu.gyro_bias_walk = 2.66e-4;   // rad/s/sqrt(s)
  noise.imu.accel_bias_walk = 4.33e-3;  // m/s^2/sqrt(s)
  const double dt = 0.001;
  const int seeds = 300, n1 = 100, n2 = 1600;
  double g1 = 0.0, g2 = 0.0, a2 = 0.0;
  for (int seed = 0; seed < seeds; ++seed) {
    SensorModel model(noise, true, seed, dt);
    const LowState truth;
    for (int i = 1; i <= n2; ++i) {
      model.measure(truth);
      if (i == n1) g1 += model.gyroBias().squaredNorm();
    }
    g2 += model.gyroBias().squaredNorm();
    a2 += model.accelBias().squaredNorm();
  }
  const auto sd = [&](double sumSq) { return std::sqrt(sumSq / (3.0 * seeds)); };
  EXPECT_NEAR(sd(g1), 2.66e-4 * std::sqrt(n1 * dt), 0.2 * 2.66e-4 * std::sqrt(n1 * dt));
  EXPECT_NEAR(sd(g2), 2.66e-4 * std::sqrt(n2 * dt), 0.2 * 2.66e-4 * std::sqrt(n2 * dt));
  EXPECT_NEAR(sd(g2) / sd(g1), 4.0, 0.2 * 4.0);
  EXPECT_NEAR(sd(a2), 4.33e-3 * std::sqrt(n2 * dt), 0.2 * 4.33e-3 * std::sqrt(n2 * dt));
}

// The encoders: quantised positions, and dq the difference of successive measured positions.
TEST(SensorModel, EncodersQuantiseAndDifferentiateTheMeasuredPosition) {
  SensorNoiseSettings noise;
  noise.encoder.resolution = 1e-3;
  SensorModel model(noise, true, 1, 0.001);
  LowState truth;
  truth.q.setConstant(0.12345);
  truth.dq.setConstant(7.0);
  const LowState first = model.measure(truth);
  EXPECT_NEAR(first.q[0], 0.123, 1e-12);
  EXPECT_EQ(first.dq[0], 7.0);  // no previous reading yet: the driver's own value
  truth.q.setConstant(0.12545);
  const LowState second = model.measure(truth);
  EXPECT_NEAR(second.q[0], 0.125, 1e-12);
  EXPECT_NEAR(second.dq[0], (0.125 - 0.123) / 0.001, 1e-9);
}

// Closed loop through the sensors (the command depends on what was read): the same seed gives the same
// LowState sequence, also after reset; another seed gives another one.
TEST_F(MujocoSimTest, SameSeedSameLowStatesDifferentSeedDifferent) {
  const SimSettings base = SimSettings::load(YAML::LoadFile(test::sourcePath("config/sim.yaml"))["sim"], "sim");
  auto runOnce = [&](MujocoSim& sim) {
    std::vector<LowState> out;
    for (int i = 0; i < 300; ++i) {
      const LowState st = sim.read();
      LowCmd c = standCmd(0.0, 0.0);
      for (int j = 0; j < kNumJoints; ++j) c.motor[j].tau = 60.0 * (params_.stand_pose[j % 3] - st.q[j]) - 2.0 * st.dq[j];
      sim.write(c);
      sim.step();
      out.push_back(sim.read());
    }
    return out;
  };
  auto same = [](const LowState& a, const LowState& b) {
    return a.q == b.q && a.dq == b.dq && a.tau == b.tau && a.gyro == b.gyro && a.accel == b.accel &&
           a.imu_quat.coeffs() == b.imu_quat.coeffs() && a.foot_force == b.foot_force && a.time == b.time;
  };
  SimSettings s = base;
  s.torque_limit = params_.torque_limit;
  ASSERT_TRUE(s.sensor_noise);
  MujocoSim a(model_, flat_, none_, params_, noisy(s, 7));
  MujocoSim b(model_, flat_, none_, params_, noisy(s, 7));
  MujocoSim c(model_, flat_, none_, params_, noisy(s, 8));
  const auto ra = runOnce(a), rb = runOnce(b), rc = runOnce(c);
  a.reset();
  const auto ra2 = runOnce(a);
  int differ = 0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_TRUE(same(ra[i], rb[i])) << i;
    EXPECT_TRUE(same(ra[i], ra2[i])) << i;
    differ += same(ra[i], rc[i]) ? 0 : 1;
  }
  EXPECT_EQ(differ, static_cast<int>(ra.size()));
}

// A torque step written before step k reaches the motors at step k + latency / dt, not earlier.
TEST_F(MujocoSimTest, CommandLatencyDelaysATorqueStepByWholeSteps) {
  for (const double latency : {0.001, 0.003}) {
    SimSettings s = settings_;
    s.command_latency = latency;
    const int delay = static_cast<int>(std::lround(latency / s.timestep));
    MujocoSim sim(model_, flat_, none_, params_, s);
    const int stepAt = 10;
    LowCmd torque;
    for (auto& m : torque.motor) m.tau = 5.0;
    for (int k = 0; k < stepAt + delay + 2; ++k) {
      if (k == stepAt) sim.write(torque);
      sim.step();
      const double applied = sim.read().tau[0];
      const double expected = k < stepAt + delay ? 0.0 : 5.0;
      EXPECT_EQ(applied, expected) << "latency " << latency << ", step " << k;
    }
  }
  SimSettings bad = settings_;
  bad.command_latency = 0.0015;
  EXPECT_THROW(MujocoSim(model_, flat_, none_, params_, bad), std::runtime_error);
}

TEST(MotorModel, TorqueFallsWithSpeedWhenMotoringAndNotWhenBraking) {
  MotorSpeedSettings speed;
  speed.knee_speed = 10.5;
  speed.no_load_speed = 21.0;
  const MotorModel motor(33.5, speed);
  EXPECT_EQ(motor.clamp(100.0, 21.0), 0.0);      // motoring at the no-load speed: nothing left
  EXPECT_EQ(motor.clamp(-100.0, -25.0), 0.0);    // beyond it, either direction
  EXPECT_EQ(motor.clamp(-100.0, 21.0), -33.5);   // braking: the full limit
  EXPECT_EQ(motor.clamp(100.0, -30.0), 33.5);
  EXPECT_EQ(motor.clamp(100.0, 10.0), 33.5);     // below the knee: the full limit
  EXPECT_EQ(motor.clamp(-100.0, -10.5), -33.5);
  EXPECT_NEAR(motor.clamp(100.0, 15.75), 16.75, 1e-12);  // half way from knee to no-load: half
  EXPECT_EQ(motor.clamp(5.0, 15.75), 5.0);       // within the envelope: untouched
  EXPECT_EQ(motor.clamp(std::nan(""), 0.0), 0.0);
  speed.knee_speed = 30.0;
  EXPECT_THROW(MotorModel(33.5, speed), std::invalid_argument);
}

// In the sim the limit acts on the true joint speed: a joint driven hard reaches the no-load speed and
// no faster (damping and load keep it a little below).
TEST_F(MujocoSimTest, MotoringTorqueVanishesTowardsTheNoLoadSpeed) {
  SimSettings s = settings_;
  s.motor.knee_speed = 2.0;
  s.motor.no_load_speed = 4.0;
  s.initial_height = 1.0;  // in the air: the leg swings freely
  MujocoSim sim(model_, flat_, none_, params_, s);
  LowCmd c = standCmd();
  c.motor[0].kp = c.motor[0].kd = 0.0;
  c.motor[0].tau = 33.5;  // FR hip outward, unopposed by the PD law
  double maxSpeed = 0.0;
  for (int k = 0; k < 200; ++k) {
    sim.write(c);
    sim.step();
    const LowState st = sim.read();
    maxSpeed = std::max(maxSpeed, std::abs(st.dq[0]));
    const double avail = MotorModel(params_.torque_limit, s.motor).available(33.5, st.dq[0]);
    EXPECT_LE(std::abs(st.tau[0]), 33.5 + 1e-12);
    if (std::abs(st.dq[0]) > s.motor.no_load_speed) EXPECT_EQ(avail, 0.0);
  }
  EXPECT_GT(maxSpeed, s.motor.knee_speed);
  EXPECT_LE(maxSpeed, s.motor.no_load_speed * 1.05);
}

// Each foot's offset and scale error shows in LowState::foot_force: measured = scale * true + offset
// (the true force from an ideal twin run with the same open-loop commands).
TEST_F(MujocoSimTest, FootForceOffsetAndScaleErrorAreVisible) {
  SimSettings s = noisy(settings_, 11);
  s.noise.foot_force.offset = 5.0;
  s.noise.foot_force.scale_error = 0.1;
  MujocoSim ideal(model_, flat_, none_, params_, settings_);
  MujocoSim real(model_, flat_, none_, params_, s);
  for (MujocoSim* sim : {&ideal, &real}) {
    sim->write(standCmd());
    run(*sim, 1.0);
  }
  const PerLeg<double> truth = ideal.read().foot_force, measured = real.read().foot_force;
  const SensorModel& model = real.sensorModel();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_GT(truth[leg], 20.0) << "standing foot " << leg;
    EXPECT_NEAR(measured[leg], model.footScale()[leg] * truth[leg] + model.footOffset()[leg], 1e-9) << leg;
    EXPECT_NE(model.footOffset()[leg], 0.0);
    EXPECT_NE(model.footScale()[leg], 1.0);
    EXPECT_GT(std::abs(measured[leg] - truth[leg]), 1e-3) << leg;
  }
}

TEST_F(MujocoSimTest, StepTimeWithTheDefaultScene) {
  ObjectSpec box;
  box.enabled = true;
  MujocoSim sim(model_, flat_, box, params_, settings_);
  sim.write(standCmd());
  const int n = 5000;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) sim.step();
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
  std::printf("step time: %.1f us per physics step (default scene with object, %ld steps)\n", us, sim.stepCount());
  EXPECT_EQ(sim.stepCount(), n);  // no timing assertion, only that it ran
}

}  // namespace
