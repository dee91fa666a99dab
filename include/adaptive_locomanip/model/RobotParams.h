#pragma once
// The A1's physical parameters, loaded from config/a1.yaml (the single source of truth).
#include <string>

#include <yaml-cpp/yaml.h>

#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

struct LinkParams {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();      // right-leg convention for leg links
  Vec3 inertia = Vec3::Zero();  // principal diagonal
};

struct RobotParams {
  double gravity = 9.81;
  LinkParams trunk;
  Vec3 trunk_half_size = Vec3::Zero();
  double head_offset_x = 0.0;
  Vec3 head_half_size = Vec3::Zero();

  double hip_offset_x = 0.0;
  double hip_offset_y = 0.0;
  double thigh_offset_y = 0.0;
  double thigh_length = 0.0;
  double calf_length = 0.0;
  double foot_radius = 0.0;
  LinkParams hip, thigh, calf;

  Vec3 joint_min = Vec3::Zero();  // hip, thigh, calf
  Vec3 joint_max = Vec3::Zero();
  double torque_limit = 0.0;
  double velocity_limit = 0.0;
  // The sim model's joint losses (gen_models.py writes them into the MJCF). No controller reads them:
  // a real robot's are unknown and change with temperature and wear.
  Vec3 joint_damping = Vec3::Zero();
  double armature = 0.0;
  double frictionloss = 0.0;
  Vec3 stand_pose = Vec3::Zero();

  // Derived at load time from the parts: total mass, and the diagonal of the composite inertia of
  // trunk and legs in the standing pose about their common centre of mass (body frame).
  double srb_mass = 0.0;
  Vec3 srb_inertia = Vec3::Zero();

  // Abduction joint position of `leg` in the trunk frame.
  Vec3 hipPosition(int leg) const {
    return Vec3(legSideX(leg) * hip_offset_x, legSideY(leg) * hip_offset_y, 0.0);
  }
  double totalMass() const { return trunk.mass + kNumLegs * (hip.mass + thigh.mass + calf.mass); }

  // Loads the `a1` section of a YAML file; throws ConfigError naming the key on a bad value.
  static RobotParams load(const std::string& path);
  // The same from an already parsed a1.yaml tree (root with key `a1`; e.g. the parameter server's).
  static RobotParams load(const YAML::Node& root);
  // Composite inertia (about the centre of mass, body frame) and centre of mass of the whole robot
  // with every leg at joint angles `q_leg`.
  void compositeInertia(const Vec3& q_leg, Mat3* inertia, Vec3* com) const;
};

}  // namespace adaptive_locomanip
