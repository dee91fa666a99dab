#include "adaptive_locomanip/model/RobotParams.h"

#include <vector>

#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace {
LinkParams loadLink(const YAML::Node& parent, const std::string& prefix, const std::string& key) {
  const YAML::Node n = yaml::child(parent, prefix, key);
  const std::string p = yaml::join(prefix, key);
  LinkParams l;
  l.mass = yaml::getDouble(n, p, "mass", 1e-6, 1e3);
  l.com = yaml::getVec3(n, p, "com", -1.0, 1.0);
  l.inertia = yaml::getVec3(n, p, "inertia", 1e-9, 10.0);
  return l;
}
}  // namespace

RobotParams RobotParams::load(const std::string& path) { return load(yaml::loadFile(path)); }

RobotParams RobotParams::load(const YAML::Node& root) {
  const YAML::Node a1 = yaml::child(root, "", "a1");
  const std::string p = "a1";
  RobotParams r;
  r.gravity = yaml::getDouble(a1, p, "gravity", 0.0, 100.0);
  r.trunk = loadLink(a1, p, "trunk");
  r.trunk_half_size = yaml::getVec3(yaml::child(a1, p, "trunk"), "a1.trunk", "collision_half_size", 1e-3, 1.0);
  const YAML::Node head = yaml::child(a1, p, "head");
  r.head_offset_x = yaml::getDouble(head, "a1.head", "offset_x", 0.0, 1.0);
  r.head_half_size = yaml::getVec3(head, "a1.head", "half_size", 1e-3, 1.0);

  const YAML::Node legs = yaml::child(a1, p, "legs");
  const std::string lp = "a1.legs";
  const auto hip = yaml::getVector(legs, lp, "hip_offset", 2, 0.0, 1.0);
  r.hip_offset_x = hip[0];
  r.hip_offset_y = hip[1];
  r.thigh_offset_y = yaml::getDouble(legs, lp, "thigh_offset_y", 0.0, 1.0);
  r.thigh_length = yaml::getDouble(legs, lp, "thigh_length", 1e-3, 1.0);
  r.calf_length = yaml::getDouble(legs, lp, "calf_length", 1e-3, 1.0);
  r.foot_radius = yaml::getDouble(legs, lp, "foot_radius", 0.0, 0.2);
  r.hip = loadLink(legs, lp, "hip");
  r.thigh = loadLink(legs, lp, "thigh");
  r.calf = loadLink(legs, lp, "calf");

  const YAML::Node j = yaml::child(a1, p, "joints");
  const std::string jp = "a1.joints";
  const char* ranges[3] = {"hip_range", "thigh_range", "calf_range"};
  for (int i = 0; i < 3; ++i) {
    const auto rg = yaml::getVector(j, jp, ranges[i], 2, -7.0, 7.0);
    if (rg[0] >= rg[1]) throw ConfigError(jp + "." + ranges[i], "min must be below max");
    r.joint_min[i] = rg[0];
    r.joint_max[i] = rg[1];
  }
  r.torque_limit = yaml::getDouble(j, jp, "torque_limit", 1e-3, 1e3);
  r.velocity_limit = yaml::getDouble(j, jp, "velocity_limit", 1e-3, 1e3);
  r.joint_damping = yaml::getVec3(j, jp, "damping", 0.0, 100.0);
  r.armature = yaml::getDouble(j, jp, "armature", 0.0, 10.0);
  r.frictionloss = yaml::getDouble(j, jp, "frictionloss", 0.0, 100.0);
  r.stand_pose = yaml::getVec3(j, jp, "stand_pose", -7.0, 7.0);

  r.srb_mass = r.totalMass();
  Mat3 inertia;
  Vec3 com;
  r.compositeInertia(r.stand_pose, &inertia, &com);
  r.srb_inertia = inertia.diagonal();
  return r;
}

void RobotParams::compositeInertia(const Vec3& q, Mat3* inertia, Vec3* com) const {
  struct Part {
    double m;
    Vec3 c;
    Mat3 I;
  };
  std::vector<Part> parts;
  parts.push_back({trunk.mass, trunk.com, Mat3(trunk.inertia.asDiagonal())});
  const auto rotX = [](double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); };
  const auto rotY = [](double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); };
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double side = legSideY(leg);
    const Vec3 mirror(1.0, -side, 1.0);  // link coms are given with the right-leg sign of y
    const Mat3 R_hip = rotX(q[0]);
    const Vec3 p_hip = hipPosition(leg);
    const Mat3 R_thigh = R_hip * rotY(q[1]);
    const Vec3 p_thigh = p_hip + R_hip * Vec3(0.0, side * thigh_offset_y, 0.0);
    const Mat3 R_calf = R_thigh * rotY(q[2]);
    const Vec3 p_calf = p_thigh + R_thigh * Vec3(0.0, 0.0, -thigh_length);
    const LinkParams* links[3] = {&hip, &thigh, &calf};
    const Mat3 Rs[3] = {R_hip, R_thigh, R_calf};
    const Vec3 ps[3] = {p_hip, p_thigh, p_calf};
    for (int i = 0; i < 3; ++i) {
      const Vec3 c_local = links[i]->com.cwiseProduct(mirror);
      parts.push_back({links[i]->mass, ps[i] + Rs[i] * c_local,
                       Rs[i] * Mat3(links[i]->inertia.asDiagonal()) * Rs[i].transpose()});
    }
  }
  double m = 0.0;
  Vec3 c = Vec3::Zero();
  for (const Part& part : parts) {
    m += part.m;
    c += part.m * part.c;
  }
  c /= m;
  Mat3 I = Mat3::Zero();
  for (const Part& part : parts) {
    const Vec3 r = part.c - c;
    I += part.I + part.m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  *inertia = I;
  *com = c;
}

}  // namespace adaptive_locomanip
