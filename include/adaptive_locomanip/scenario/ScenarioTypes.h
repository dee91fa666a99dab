#pragma once
// Plain descriptions of terrain and object, as a scenario file gives them (SI units, radians).
#include <cmath>
#include <string>
#include <vector>

#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

struct FrictionPatch {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  double friction = 0.6;
};

struct SlopeSpec {
  bool enabled = false;
  double start_x = 0.0;  // m; ground rises along +x from here
  double angle = 0.0;    // rad
};

struct TerrainSpec {
  double friction = 0.6;
  std::vector<FrictionPatch> patches;
  SlopeSpec slope;

  // Ground height below (x, y), m.
  double heightAt(double x, double /*y*/) const {
    if (!slope.enabled || x <= slope.start_x) return 0.0;
    return (x - slope.start_x) * std::tan(slope.angle);
  }
  // Pitch of the ground along +x below (x, y), rad (positive when rising).
  double slopeAngleAt(double x, double /*y*/) const {
    return (slope.enabled && x > slope.start_x) ? slope.angle : 0.0;
  }
  double frictionAt(double x, double y) const {
    for (const auto& p : patches) {
      if (x >= p.x_min && x <= p.x_max && y >= p.y_min && y <= p.y_max) return p.friction;
    }
    return friction;
  }
};

struct ObjectEvent {
  enum class Type { AddMass, Remove, PlaceAhead };
  double t = 0.0;
  Type type = Type::AddMass;
  double value = 0.0;  // kg for AddMass, gap in m for PlaceAhead
};

// One robot of a scene: its name (MuJoCo prefixes its body/joint/actuator/sensor names with `<name>/` when
// the scene has several robots; the ROS graph puts its nodes under `/<name>/`) and where its trunk starts.
struct RobotPlacement {
  std::string name = "a1";
  double x = 0.0, y = 0.0;  // m, world
  double yaw = 0.0;         // rad
};

struct ObjectSpec {
  bool enabled = false;
  double mass = 5.0;                       // kg
  Vec3 size = Vec3(0.3, 0.4, 0.4);         // full box sizes, m
  double friction = 0.6;                   // object-ground, when friction_given
  // false: the object slides with the friction of the ground under it (a patch's as it crosses one).
  bool friction_given = true;
  double x = 0.6;                          // initial centre x, m
  double y = 0.0;
  std::vector<ObjectEvent> events;         // sorted by t
};

}  // namespace adaptive_locomanip
