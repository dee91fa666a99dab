// MujocoSim against physically necessary outcomes: contact at reset, gravity in the IMU, weight on the
// feet, torque clamping, the friction MuJoCo actually uses, scenario events, slope height, errors and
// determinism.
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
#include "adaptive_locomanip/sim/MujocoSim.h"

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

TEST_F(MujocoSimTest, TorqueIsClampedToTheLimit) {
  MujocoSim sim(model_, flat_, none_, params_, settings_);
  LowCmd c = standCmd(1e6, 0.0);
  for (int i = 0; i < kNumJoints; ++i) c.motor[i].q += (i % 2 ? 0.5 : -0.5);
  sim.write(c);
  for (int k = 0; k < 5; ++k) {
    sim.step();
    const LowState st = sim.read();
    for (int i = 0; i < kNumJoints; ++i) EXPECT_LE(std::abs(st.tau[i]), params_.torque_limit);
    if (k == 0)
      for (int i = 0; i < kNumJoints; ++i) EXPECT_EQ(std::abs(st.tau[i]), params_.torque_limit) << i;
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
  EXPECT_NEAR(feet[FR].z() - params_.foot_radius, 0.0005, 1e-9) << "the FR foot starts on the patch top";
  sim.write(standCmd());
  run(sim, 0.5);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto mus = sim.footContactFrictions(leg);
    ASSERT_FALSE(mus.empty()) << legName(leg);
    for (double mu : mus) EXPECT_EQ(mu, leg == FR ? p.friction : t.friction) << legName(leg);
  }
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
