// config/a1.yaml, urdf/a1.urdf and mjcf/a1.xml must describe the same robot, LegKinematics must agree
// with MuJoCo's own forward kinematics, and the committed generated files must be what
// scripts/gen_models.py produces (nobody edits them by hand).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>

#include "../common/ModelFiles.h"
#include "../common/TestPaths.h"
#include "adaptive_locomanip/model/LegKinematics.h"
#include "adaptive_locomanip/model/RobotParams.h"

using namespace adaptive_locomanip;

namespace {

constexpr double kTol = 1e-12;
const char* kJoint[3] = {"hip", "thigh", "calf"};

using test::partName;
using test::readFile;

const LinkParams& linkParams(const RobotParams& p, int k) { return k == 0 ? p.hip : (k == 1 ? p.thigh : p.calf); }

Vec3 mirroredCom(const LinkParams& l, int leg) {
  Vec3 c = l.com;
  if (legSideY(leg) > 0) c.y() = -c.y();
  return c;
}

class ModelConsistencyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    params_ = RobotParams::load(test::sourcePath("config/a1.yaml"));
    urdf_ = urdf::parseURDFFile(test::sourcePath("urdf/a1.urdf"));
    ASSERT_TRUE(urdf_) << "urdfdom cannot parse urdf/a1.urdf";
    char err[1000] = "";
    m_ = mj_loadXML(test::sourcePath("mjcf/a1.xml").c_str(), nullptr, err, sizeof(err));
    ASSERT_NE(m_, nullptr) << err;
    d_ = mj_makeData(m_);
  }
  void TearDown() override {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
  }
  int body(const std::string& n) const {
    const int id = mj_name2id(m_, mjOBJ_BODY, n.c_str());
    EXPECT_GE(id, 0) << "MJCF body " << n;
    return id;
  }
  int joint(const std::string& n) const {
    const int id = mj_name2id(m_, mjOBJ_JOINT, n.c_str());
    EXPECT_GE(id, 0) << "MJCF joint " << n;
    return id;
  }
  void expectUrdfInertial(const std::string& link, const LinkParams& l, const Vec3& com) const {
    const auto u = urdf_->getLink(link);
    ASSERT_TRUE(u && u->inertial) << "URDF link " << link;
    EXPECT_NEAR(u->inertial->mass, l.mass, kTol) << link;
    EXPECT_NEAR(u->inertial->origin.position.x, com.x(), kTol) << link;
    EXPECT_NEAR(u->inertial->origin.position.y, com.y(), kTol) << link;
    EXPECT_NEAR(u->inertial->origin.position.z, com.z(), kTol) << link;
    EXPECT_NEAR(u->inertial->ixx, l.inertia.x(), kTol) << link;
    EXPECT_NEAR(u->inertial->iyy, l.inertia.y(), kTol) << link;
    EXPECT_NEAR(u->inertial->izz, l.inertia.z(), kTol) << link;
    EXPECT_EQ(u->inertial->ixy, 0.0);
  }
  void expectMjcfInertial(const std::string& b, const LinkParams& l, const Vec3& com) const {
    const int id = body(b);
    ASSERT_GE(id, 0);
    EXPECT_NEAR(m_->body_mass[id], l.mass, kTol) << b;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(m_->body_ipos[3 * id + k], com[k], kTol) << b;
      EXPECT_NEAR(m_->body_inertia[3 * id + k], l.inertia[k], kTol) << b;
    }
  }

  RobotParams params_;
  urdf::ModelInterfaceSharedPtr urdf_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

TEST_F(ModelConsistencyTest, MassesAndInertialsAgree) {
  expectUrdfInertial("trunk", params_.trunk, params_.trunk.com);
  expectMjcfInertial("trunk", params_.trunk, params_.trunk.com);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int k = 0; k < 3; ++k) {
      const LinkParams& l = linkParams(params_, k);
      expectUrdfInertial(partName(leg, kJoint[k]), l, mirroredCom(l, leg));
      expectMjcfInertial(partName(leg, kJoint[k]), l, mirroredCom(l, leg));
    }
  }
  // The head and the feet carry no mass of their own (the calf mass includes the foot).
  EXPECT_EQ(m_->body_mass[body("head")], 0.0);
  double mjTotal = 0.0, urdfTotal = 0.0;
  for (int b = 1; b < m_->nbody; ++b) mjTotal += m_->body_mass[b];
  std::vector<urdf::LinkSharedPtr> links;
  urdf_->getLinks(links);
  for (const auto& l : links)
    if (l->inertial) urdfTotal += l->inertial->mass;
  EXPECT_NEAR(mjTotal, params_.totalMass(), 1e-9);
  EXPECT_NEAR(urdfTotal, params_.totalMass(), 1e-9);
  // The MPC's lumped mass is derived from the links.
  EXPECT_DOUBLE_EQ(params_.totalMass(), params_.srb_mass);
}

// unitree_ros a1_description's frames: base (the massless floating-base root) -> trunk, trunk -> imu_link,
// both fixed at the identity (the MJCF trunk body is the floating base; the sim's IMU is at its origin).
TEST_F(ModelConsistencyTest, BaseTrunkAndImuFrames) {
  EXPECT_EQ(urdf_->getRoot()->name, "base");
  EXPECT_FALSE(urdf_->getRoot()->inertial);
  const std::pair<const char*, const char*> fixed[] = {{"floating_base", "trunk"}, {"imu_joint", "imu_link"}};
  const char* parents[] = {"base", "trunk"};
  for (int i = 0; i < 2; ++i) {
    const auto j = urdf_->getJoint(fixed[i].first);
    ASSERT_TRUE(j) << fixed[i].first;
    EXPECT_EQ(j->type, urdf::Joint::FIXED);
    EXPECT_EQ(j->parent_link_name, parents[i]);
    EXPECT_EQ(j->child_link_name, fixed[i].second);
    const auto& t = j->parent_to_joint_origin_transform;
    EXPECT_EQ(t.position.x, 0.0);
    EXPECT_EQ(t.position.y, 0.0);
    EXPECT_EQ(t.position.z, 0.0);
    EXPECT_EQ(t.rotation.w, 1.0);
  }
  EXPECT_EQ(std::string(mj_id2name(m_, mjOBJ_BODY, m_->jnt_bodyid[0])), "trunk");  // the free joint's body
  EXPECT_EQ(m_->jnt_type[0], mjJNT_FREE);
}

TEST_F(ModelConsistencyTest, OffsetsRangesAndLimitsAgree) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 hip = params_.hipPosition(leg);
    const Vec3 origins[3] = {hip, Vec3(0, legSideY(leg) * params_.thigh_offset_y, 0), Vec3(0, 0, -params_.thigh_length)};
    const Vec3 axes[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitY()};
    for (int k = 0; k < 3; ++k) {
      const std::string jn = partName(leg, std::string(kJoint[k]) + "_joint");
      // URDF
      const auto uj = urdf_->getJoint(jn);
      ASSERT_TRUE(uj) << "URDF joint " << jn;
      EXPECT_EQ(uj->type, urdf::Joint::REVOLUTE) << jn;
      const auto& up = uj->parent_to_joint_origin_transform.position;
      EXPECT_NEAR(up.x, origins[k].x(), kTol) << jn;
      EXPECT_NEAR(up.y, origins[k].y(), kTol) << jn;
      EXPECT_NEAR(up.z, origins[k].z(), kTol) << jn;
      EXPECT_NEAR(uj->axis.x, axes[k].x(), kTol);
      EXPECT_NEAR(uj->axis.y, axes[k].y(), kTol);
      EXPECT_NEAR(uj->axis.z, axes[k].z(), kTol);
      ASSERT_TRUE(uj->limits);
      EXPECT_NEAR(uj->limits->lower, params_.joint_min[k], kTol) << jn;
      EXPECT_NEAR(uj->limits->upper, params_.joint_max[k], kTol) << jn;
      EXPECT_NEAR(uj->limits->effort, params_.torque_limit, kTol) << jn;
      EXPECT_NEAR(uj->limits->velocity, params_.velocity_limit, kTol) << jn;
      ASSERT_TRUE(uj->dynamics);
      EXPECT_NEAR(uj->dynamics->damping, params_.joint_damping[k], kTol) << jn;
      // MJCF
      const int j = joint(jn);
      ASSERT_GE(j, 0);
      const int b = m_->jnt_bodyid[j];
      EXPECT_EQ(std::string(mj_id2name(m_, mjOBJ_BODY, b)), partName(leg, kJoint[k]));
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(m_->body_pos[3 * b + c], origins[k][c], kTol) << jn;
        EXPECT_NEAR(m_->jnt_axis[3 * j + c], axes[k][c], kTol) << jn;
        EXPECT_NEAR(m_->jnt_pos[3 * j + c], 0.0, kTol) << jn;
      }
      EXPECT_TRUE(m_->jnt_limited[j]);
      EXPECT_NEAR(m_->jnt_range[2 * j], params_.joint_min[k], kTol) << jn;
      EXPECT_NEAR(m_->jnt_range[2 * j + 1], params_.joint_max[k], kTol) << jn;
      const int dof = m_->jnt_dofadr[j];
      EXPECT_NEAR(m_->dof_damping[dof], params_.joint_damping[k], kTol);
      EXPECT_NEAR(m_->dof_armature[dof], params_.armature, kTol);
      EXPECT_NEAR(m_->dof_frictionloss[dof], params_.frictionloss, kTol);
      const std::string an = partName(leg, kJoint[k]);
      const int a = mj_name2id(m_, mjOBJ_ACTUATOR, an.c_str());
      ASSERT_GE(a, 0) << "MJCF actuator " << an;
      EXPECT_EQ(m_->actuator_trnid[2 * a], j);
      EXPECT_EQ(m_->actuator_gear[6 * a], 1.0);
      EXPECT_TRUE(m_->actuator_ctrllimited[a]);
      EXPECT_NEAR(m_->actuator_ctrlrange[2 * a], -params_.torque_limit, kTol);
      EXPECT_NEAR(m_->actuator_ctrlrange[2 * a + 1], params_.torque_limit, kTol);
    }
    // Foot: URDF fixed joint and sphere, MJCF sphere geom in the calf.
    const auto fj = urdf_->getJoint(partName(leg, "foot_fixed"));
    ASSERT_TRUE(fj);
    EXPECT_EQ(fj->type, urdf::Joint::FIXED);
    EXPECT_NEAR(fj->parent_to_joint_origin_transform.position.z, -params_.calf_length, kTol);
    const auto foot = urdf_->getLink(partName(leg, "foot"));
    ASSERT_TRUE(foot && foot->collision && foot->collision->geometry);
    ASSERT_EQ(foot->collision->geometry->type, urdf::Geometry::SPHERE);
    EXPECT_NEAR(std::static_pointer_cast<urdf::Sphere>(foot->collision->geometry)->radius, params_.foot_radius, kTol);
    const int g = mj_name2id(m_, mjOBJ_GEOM, partName(leg, "foot").c_str());
    ASSERT_GE(g, 0);
    EXPECT_EQ(m_->geom_type[g], mjGEOM_SPHERE);
    EXPECT_EQ(m_->geom_bodyid[g], body(partName(leg, "calf")));
    EXPECT_NEAR(m_->geom_size[3 * g], params_.foot_radius, kTol);
    EXPECT_NEAR(m_->geom_pos[3 * g + 2], -params_.calf_length, kTol);
    EXPECT_EQ(m_->geom_condim[g], 3);
  }
  // Trunk and head collision boxes.
  const int tg = mj_name2id(m_, mjOBJ_GEOM, "trunk"), hg = mj_name2id(m_, mjOBJ_GEOM, "head");
  ASSERT_GE(tg, 0);
  ASSERT_GE(hg, 0);
  EXPECT_NEAR(m_->body_pos[3 * body("head")], params_.head_offset_x, kTol);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(m_->geom_size[3 * tg + c], params_.trunk_half_size[c], kTol);
    EXPECT_NEAR(m_->geom_size[3 * hg + c], params_.head_half_size[c], kTol);
  }
  const auto hj = urdf_->getJoint("head_fixed");
  ASSERT_TRUE(hj);
  EXPECT_NEAR(hj->parent_to_joint_origin_transform.position.x, params_.head_offset_x, kTol);
}

TEST_F(ModelConsistencyTest, OnlyTrunkHeadAndFeetCollideAndNeverWithEachOther) {
  for (int a = 0; a < m_->ngeom; ++a) {
    const std::string n = mj_id2name(m_, mjOBJ_GEOM, a) ? mj_id2name(m_, mjOBJ_GEOM, a) : "";
    const bool collides = m_->geom_contype[a] != 0 || m_->geom_conaffinity[a] != 0;
    const bool shouldCollide = n == "trunk" || n == "head" || (n.size() > 5 && n.substr(n.size() - 5) == "_foot");
    EXPECT_EQ(collides, shouldCollide) << n;
    // With a scene geom at MuJoCo's defaults (contype 1, conaffinity 1).
    if (shouldCollide) EXPECT_TRUE((m_->geom_contype[a] & 1) || (m_->geom_conaffinity[a] & 1)) << n;
    for (int b = 0; b < m_->ngeom; ++b) {
      const bool pair = (m_->geom_contype[a] & m_->geom_conaffinity[b]) || (m_->geom_contype[b] & m_->geom_conaffinity[a]);
      EXPECT_FALSE(pair) << n << " self-collides";
    }
  }
}

TEST_F(ModelConsistencyTest, LegKinematicsMatchesMujocoFootGeoms) {
  const LegKinematics kin(params_);
  std::mt19937 rng(42);
  const int trunk = body("trunk");
  for (int trial = 0; trial < 20; ++trial) {
    // A random floating-base pose too: the comparison is in the trunk frame.
    for (int c = 0; c < 3; ++c) d_->qpos[c] = std::uniform_real_distribution<double>(-1, 1)(rng);
    Quat q(Eigen::AngleAxisd(std::uniform_real_distribution<double>(-3, 3)(rng),
                             Vec3::Random().normalized()));
    d_->qpos[3] = q.w();
    d_->qpos[4] = q.x();
    d_->qpos[5] = q.y();
    d_->qpos[6] = q.z();
    Vec12 qj;
    for (int i = 0; i < kNumJoints; ++i) {
      const int k = i % 3;
      qj[i] = std::uniform_real_distribution<double>(params_.joint_min[k], params_.joint_max[k])(rng);
      d_->qpos[m_->jnt_qposadr[joint(partName(i / 3, std::string(kJoint[k]) + "_joint"))]] = qj[i];
    }
    mj_kinematics(m_, d_);
    const Vec3 pt(d_->xpos[3 * trunk], d_->xpos[3 * trunk + 1], d_->xpos[3 * trunk + 2]);
    Mat3 Rt;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Rt(r, c) = d_->xmat[9 * trunk + 3 * r + c];
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int g = mj_name2id(m_, mjOBJ_GEOM, partName(leg, "foot").c_str());
      const Vec3 pw(d_->geom_xpos[3 * g], d_->geom_xpos[3 * g + 1], d_->geom_xpos[3 * g + 2]);
      const Vec3 mine = kin.footPosition(leg, LegKinematics::legJoints(qj, leg));
      EXPECT_LT((Rt.transpose() * (pw - pt) - mine).norm(), 1e-9) << legName(leg) << " trial " << trial;
    }
  }
}

TEST(GeneratedModels, CommittedFilesAreWhatTheGeneratorWrites) {
  char dirTmpl[] = "/tmp/gen_models_testXXXXXX";
  ASSERT_NE(mkdtemp(dirTmpl), nullptr);
  const std::string dir(dirTmpl);
  const std::string script = test::sourcePath("scripts/gen_models.py");
  const std::string cmd1 = "/usr/bin/python3 " + script + " --mjcf " + dir + "/a1.xml --urdf " + dir + "/a1.urdf";
  const std::string cmd2 = "/usr/bin/python3 " + script + " --params " + test::sourcePath("test/models/a1_urdf_split.yaml") +
                           " --mjcf " + dir + "/a1_urdf_split.xml --no-urdf";
  ASSERT_EQ(std::system(cmd1.c_str()), 0) << cmd1;
  ASSERT_EQ(std::system(cmd2.c_str()), 0) << cmd2;
  const std::pair<std::string, std::string> pairs[] = {
      {dir + "/a1.xml", test::sourcePath("mjcf/a1.xml")},
      {dir + "/a1.urdf", test::sourcePath("urdf/a1.urdf")},
      {dir + "/a1_urdf_split.xml", test::sourcePath("test/models/a1_urdf_split.xml")}};
  for (const auto& p : pairs) {
    const std::string fresh = readFile(p.first), committed = readFile(p.second);
    EXPECT_FALSE(fresh.empty());
    EXPECT_TRUE(fresh == committed) << p.second << " differs from a fresh scripts/gen_models.py run; regenerate it";
    EXPECT_EQ(committed.rfind("<!-- generated by scripts/gen_models.py from ", 0), 0u) << p.second;
    std::remove(p.first.c_str());
  }
  rmdir(dir.c_str());
}

TEST(GeneratedModels, UrdfSplitModelHasTheLeggedControlMasses) {
  const RobotParams p = RobotParams::load(test::sourcePath("test/models/a1_urdf_split.yaml"));
  EXPECT_NEAR(p.totalMass(), 12.776, 1e-9);
  EXPECT_NEAR(p.srb_mass, 12.776, 1e-9);
  char err[1000] = "";
  mjModel* m = mj_loadXML(test::sourcePath("test/models/a1_urdf_split.xml").c_str(), nullptr, err, sizeof(err));
  ASSERT_NE(m, nullptr) << err;
  double total = 0.0;
  for (int b = 1; b < m->nbody; ++b) total += m->body_mass[b];
  EXPECT_NEAR(total, 12.776, 1e-9);
  EXPECT_NEAR(m->body_mass[mj_name2id(m, mjOBJ_BODY, "trunk")], 6.0, 1e-12);
  mj_deleteModel(m);
}

}  // namespace
