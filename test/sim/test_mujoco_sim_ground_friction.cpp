// Friction patches as friction regions of a flat ground (GroundFriction): the sim's own position stage is
// MuJoCo 2.2.2's mj_step1 / mj_forward bit for bit when no contact is re-mixed; a patch changes the sliding
// friction where a contact is and nothing else (no step for a sliding box to catch on); MuJoCo's priority
// rule still decides whose friction counts.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/sim/GroundFriction.h"
#include "adaptive_locomanip/sim/MujocoSim.h"

using namespace adaptive_locomanip;

namespace {

// A ground plane (priority 1, friction 0.3, as MujocoSim's), a box of priority 0 (it takes the ground's
// friction), a ball of priority 1 and friction 0.9 (equal priorities: the larger) and a box of priority 2
// (its own 0.5), plus a hinged, motor-driven arm so that transmission and actuation take part.
const char* kScene = R"(<mujoco>
  <option timestep="0.001" cone="elliptic" impratio="100"/>
  <worldbody>
    <geom name="ground" type="plane" size="0 0 0.05" friction="0.3 0.005 0.0001" priority="1" condim="3" solref="0.005 1"/>
    <body name="box" pos="0 0 0.1"><freejoint/>
      <geom name="box" type="box" size="0.1 0.1 0.1" mass="5" condim="3" priority="0" friction="0.1 0.005 0.0001"/></body>
    <body name="ball" pos="0 1 0.05"><freejoint/>
      <geom name="ball" type="sphere" size="0.05" mass="1" condim="3" priority="1" friction="0.9 0.005 0.0001"/></body>
    <body name="own" pos="0 -1 0.1"><freejoint/>
      <geom name="own" type="box" size="0.1 0.1 0.1" mass="5" condim="3" priority="2" friction="0.5 0.005 0.0001"/></body>
    <body name="arm" pos="2 0 0.5"><joint name="hinge" type="hinge" axis="0 1 0" damping="0.5"/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03" mass="1"/></body>
  </worldbody>
  <actuator><motor joint="hinge"/></actuator>
  <sensor><accelerometer site="s"/></sensor>
</mujoco>)";

std::string sceneWithSite() {
  std::string s = kScene;
  const std::string arm = "<geom type=\"capsule\"";
  s.insert(s.find(arm), "<site name=\"s\"/>\n      ");
  return s;
}

struct Model {
  mjModel* m = nullptr;
  Model() {
    char path[] = "/tmp/ground_friction_testXXXXXX.xml";
    const int fd = mkstemps(path, 4);
    if (fd < 0) throw std::runtime_error("mkstemps failed");
    const std::string text = sceneWithSite();
    if (::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) throw std::runtime_error("write");
    ::close(fd);
    char err[1000] = "";
    m = mj_loadXML(path, nullptr, err, sizeof(err));
    std::remove(path);
    if (!m) throw std::runtime_error(err);
  }
  ~Model() { mj_deleteModel(m); }
  int geom(const char* name) const { return mj_name2id(m, mjOBJ_GEOM, name); }
};

// One step as MujocoSim takes it: controls and forces, mj_step2, then the position / velocity stage.
template <class Step1>
void stepOnce(const mjModel* m, mjData* d, int i, Step1 step1) {
  d->ctrl[0] = 0.5 * std::sin(0.01 * i);
  const int box = mj_name2id(m, mjOBJ_BODY, "box");
  d->xfrc_applied[6 * box + 0] = 40.0;  // 0.82 m g: slides on mu 0.3
  d->xfrc_applied[6 * box + 1] = 5.0 * std::sin(0.003 * i);
  const int ball = mj_name2id(m, mjOBJ_BODY, "ball");
  d->xfrc_applied[6 * ball + 0] = 3.0;
  mj_step2(m, d);
  step1(m, d);
}

bool sameBits(const mjtNum* a, const mjtNum* b, int n) { return std::memcmp(a, b, sizeof(mjtNum) * n) == 0; }

void expectSameState(const mjModel* m, const mjData* a, const mjData* b, int step) {
  ASSERT_EQ(a->ncon, b->ncon) << "step " << step;
  ASSERT_EQ(a->nefc, b->nefc) << "step " << step;
  EXPECT_TRUE(sameBits(a->qpos, b->qpos, m->nq)) << "step " << step;
  EXPECT_TRUE(sameBits(a->qvel, b->qvel, m->nv)) << "step " << step;
  EXPECT_TRUE(sameBits(a->qacc, b->qacc, m->nv)) << "step " << step;
  EXPECT_TRUE(sameBits(a->efc_force, b->efc_force, a->nefc)) << "step " << step;
  EXPECT_TRUE(sameBits(a->sensordata, b->sensordata, m->nsensordata)) << "step " << step;
  EXPECT_TRUE(sameBits(a->actuator_force, b->actuator_force, m->nu)) << "step " << step;
}

double contactFriction(const mjModel* m, const mjData* d, int geom) {
  (void)m;
  for (int c = 0; c < d->ncon; ++c)
    if (d->contact[c].geom1 == geom || d->contact[c].geom2 == geom) return d->contact[c].friction[0];
  return NAN;
}

}  // namespace

// Without patches the sim's stepping is MuJoCo's: 3000 steps of sliding, rolling and a driven arm, every
// state, constraint force and sensor bit for bit against mj_forward / mj_step1.
TEST(GroundFriction, WithoutPatchesStepsBitIdenticalToMujoco) {
  Model model;
  const mjModel* m = model.m;
  TerrainSpec flat;
  flat.friction = 0.3;
  const GroundFriction none(flat, {model.geom("ground")});
  ASSERT_FALSE(none.active());
  mjData* a = mj_makeData(m);
  mjData* b = mj_makeData(m);
  mj_forward(m, a);
  forwardWithGroundFriction(m, b, none);
  expectSameState(m, a, b, 0);
  for (int i = 1; i <= 3000; ++i) {
    stepOnce(m, a, i, [](const mjModel* mm, mjData* dd) { mj_step1(mm, dd); });
    stepOnce(m, b, i, [&](const mjModel* mm, mjData* dd) { step1WithGroundFriction(mm, dd, none); });
    expectSameState(m, a, b, i);
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(a->qpos[0], 1.0) << "the box slid";  // 0.5 (40 - 14.7) / 5 t^2 over 3 s, less the sideways force
  mj_deleteData(a);
  mj_deleteData(b);
}

// A patch of the ground's own friction over everything re-mixes every ground contact and changes nothing:
// the re-mixing path itself is MuJoCo's mix.
TEST(GroundFriction, PatchOfTheGroundsFrictionChangesNoBit) {
  Model model;
  const mjModel* m = model.m;
  TerrainSpec same;
  same.friction = 0.3;
  same.patches.push_back(FrictionPatch{-100.0, 100.0, -100.0, 100.0, 0.3});
  const GroundFriction patch(same, {model.geom("ground")});
  ASSERT_TRUE(patch.active());
  mjData* a = mj_makeData(m);
  mjData* b = mj_makeData(m);
  mj_forward(m, a);
  forwardWithGroundFriction(m, b, patch);
  for (int i = 1; i <= 2000; ++i) {
    stepOnce(m, a, i, [](const mjModel* mm, mjData* dd) { mj_step1(mm, dd); });
    stepOnce(m, b, i, [&](const mjModel* mm, mjData* dd) { step1WithGroundFriction(mm, dd, patch); });
    expectSameState(m, a, b, i);
    if (::testing::Test::HasFailure()) break;
  }
  mj_deleteData(a);
  mj_deleteData(b);
}

// The mix under a patch of 0.8: the priority-0 box takes the patch's, the equal-priority ball the larger of
// the two (its own 0.9), the priority-2 box its own 0.5; off the patch the ground's 0.3 for the first.
// Torsional and rolling friction stay MuJoCo's.
TEST(GroundFriction, PriorityRuleDecidesWhoseFrictionCounts) {
  Model model;
  const mjModel* m = model.m;
  TerrainSpec t;
  t.friction = 0.3;
  t.patches.push_back(FrictionPatch{-0.5, 0.5, -2.0, 2.0, 0.8});
  const GroundFriction patch(t, {model.geom("ground")});
  mjData* d = mj_makeData(m);
  forwardWithGroundFriction(m, d, patch);
  EXPECT_EQ(contactFriction(m, d, model.geom("box")), 0.8);
  EXPECT_EQ(contactFriction(m, d, model.geom("ball")), 0.9);
  EXPECT_EQ(contactFriction(m, d, model.geom("own")), 0.5);
  for (int c = 0; c < d->ncon; ++c) {
    EXPECT_EQ(d->contact[c].friction[1], d->contact[c].friction[0]);
    EXPECT_EQ(d->contact[c].friction[2], 0.005);
    EXPECT_EQ(d->contact[c].friction[3], 0.0001);
    EXPECT_EQ(d->contact[c].friction[4], 0.0001);
  }
  // Off the patch (moved to x = 1): the ground's friction.
  d->qpos[0] = 1.0;
  forwardWithGroundFriction(m, d, patch);
  EXPECT_EQ(contactFriction(m, d, model.geom("box")), 0.3);
  mj_deleteData(d);
}

namespace {

class SimOnPatches : public ::testing::Test {
 protected:
  std::string model_ = test::sourcePath("mjcf/a1.xml");
  RobotParams params_ = RobotParams::load(test::sourcePath("config/a1.yaml"));
  SimSettings settings_ = makeSettings();

  SimSettings makeSettings() const {
    SimSettings s;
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
  // A 5 kg box without its own friction beside the standing robot, its front face 5 cm before x_edge;
  // 0.6 m deep as friction_transition's, so that a push at its centre of F < m g d / h does not tip it.
  ObjectSpec box(double x_edge) const {
    ObjectSpec b;
    b.enabled = true;
    b.mass = 5.0;
    b.size = Vec3(0.6, 0.4, 0.4);
    b.friction_given = false;
    b.x = x_edge - 0.5 * b.size.x() - 0.05;
    b.y = 1.5;
    return b;
  }
};

}  // namespace

// A patch of the hardwood's own friction is no edge at all: the box pushed across it moves as without the
// patch, bit for bit (the old 0.5 mm step stopped a box there). Two sims alive in one process: nothing shared.
TEST_F(SimOnPatches, PatchOfTheGroundsFrictionIsNoEdge) {
  TerrainSpec plain;
  plain.friction = 0.3;
  TerrainSpec patched = plain;
  patched.patches.push_back(FrictionPatch{1.0, 40.0, -5.0, 5.0, 0.3});
  const ObjectSpec b = box(1.0);
  MujocoSim a(model_, plain, b, params_, settings_);
  MujocoSim p(model_, patched, b, params_, settings_);
  MujocoSim q(model_, patched, b, params_, settings_);  // stepped in between: must not disturb p
  const double F = 0.5 * b.mass * params_.gravity;       // slides on 0.3
  for (MujocoSim* s : {&a, &p, &q}) {
    s->write(standCmd());
    s->applyObjectForce(Vec3(F, 0, 0));
  }
  q.applyObjectForce(Vec3(0.35 * b.mass * params_.gravity, 0, 0));
  for (int i = 0; i < 1500; ++i) {
    a.step();
    q.step();
    p.step();
  }
  const GroundTruth ga = a.groundTruth(), gp = p.groundTruth();
  EXPECT_GT(ga.object_pos.x() - b.x, 1.0) << "the box crossed x = 1.0";
  EXPECT_TRUE(ga.object_pos == gp.object_pos);
  EXPECT_TRUE(ga.object_vel == gp.object_vel);
  EXPECT_TRUE(ga.pos == gp.pos);
  EXPECT_TRUE(a.read().q == p.read().q);
}

// Onto grass (0.8) under a force of 0.7 m g: the box slides across the edge (it used to stop against the
// 0.5 mm patch step; a 3 kg box tipped up on it by 45 mm), flat on the ground, then stops on the grass with
// Coulomb's deceleration (0.8 - 0.7) g, its ground contacts at the patch's friction. Measured: fully on the
// grass at 1.05 m/s, stopped 0.92 s later (Coulomb: 1.07 s), centre 3.1 mm up at most (at 1 m/s a box this
// size hops on MuJoCo's soft contacts with or without a patch: pushed at 0.9 m g on plain mu 0.3 it rose
// 0.5 mm at 1.5 m/s, 3.5 mm at 3.3 m/s).
TEST_F(SimOnPatches, BoxSlidesOntoGrassWithoutCatching) {
  TerrainSpec t;
  t.friction = 0.3;
  t.patches.push_back(FrictionPatch{1.0, 40.0, -5.0, 5.0, 0.8});
  const ObjectSpec b = box(1.0);
  MujocoSim sim(model_, t, b, params_, settings_);
  sim.write(standCmd());
  const double g = params_.gravity;
  sim.applyObjectForce(Vec3(0.7 * b.mass * g, 0, 0));
  const double z0 = sim.groundTruth().object_pos.z();
  double zMax = z0, vOn = -1.0, tOn = 0.0, tStop = -1.0;
  for (int i = 0; i < 2000; ++i) {
    sim.step();
    const GroundTruth gt = sim.groundTruth();
    zMax = std::max(zMax, gt.object_pos.z());
    if (vOn < 0.0 && gt.object_pos.x() - 0.5 * b.size.x() > 1.0) {  // the rear face on the grass too
      vOn = gt.object_vel.x();
      tOn = sim.time();
    }
    if (vOn > 0.0 && tStop < 0.0 && gt.object_vel.x() < 0.01) tStop = sim.time();
  }
  ASSERT_GT(vOn, 0.0) << "the box never got fully onto the grass (x = " << sim.groundTruth().object_pos.x() << ")";
  std::printf("[metrics] box fully on the grass at %.3f m/s, stopped after %.3f s, rose %.4f m at most\n", vOn,
              tStop - tOn, zMax - z0);
  EXPECT_LT(zMax - z0, 5e-3) << "the box tipped up at the patch's edge";
  ASSERT_GT(tStop, 0.0) << "still sliding on the grass: its friction is not in effect";
  EXPECT_NEAR(tStop - tOn, vOn / ((0.8 - 0.7) * g), 0.3 * vOn / ((0.8 - 0.7) * g));
  const auto mus = sim.objectGroundFrictions();
  ASSERT_FALSE(mus.empty());
  for (double mu : mus) EXPECT_EQ(mu, 0.8);
}

// Patches have no height: the robot's reset height on a patch is the flat ground's.
TEST_F(SimOnPatches, RobotOnAPatchStandsOnTheFlatGround) {
  TerrainSpec t;
  t.friction = 0.5;
  t.patches.push_back(FrictionPatch{-1.0, 1.0, -1.0, 1.0, 0.9});
  ObjectSpec none;
  MujocoSim sim(model_, t, none, params_, settings_);
  MujocoSim flat(model_, TerrainSpec{}, none, params_, settings_);
  EXPECT_EQ(sim.groundTruth().pos.z(), flat.groundTruth().pos.z());
}

// Patches lie on a slope as on flat ground (by x, y): a box without friction resting on a 10 degree slope
// inside a patch takes the patch's friction, one outside it the ground's.
TEST_F(SimOnPatches, PatchesWorkOnTheSlope) {
  TerrainSpec t;
  t.friction = 0.3;
  t.slope.enabled = true;
  t.slope.start_x = 0.5;
  t.slope.angle = 10.0 * M_PI / 180.0;
  t.patches.push_back(FrictionPatch{1.5, 40.0, -5.0, 5.0, 0.9});
  ObjectSpec b = box(0.0);
  b.y = 1.5;
  for (const double x : {1.0, 2.5}) {
    b.x = x;
    MujocoSim sim(model_, t, b, params_, settings_);
    sim.write(standCmd());
    for (int i = 0; i < 100; ++i) sim.step();
    const auto mus = sim.objectGroundFrictions();
    ASSERT_FALSE(mus.empty()) << "box at x = " << x;
    for (double mu : mus) EXPECT_EQ(mu, t.frictionAt(x, b.y)) << "box at x = " << x;
  }
}
