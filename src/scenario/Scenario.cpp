#include "adaptive_locomanip/scenario/Scenario.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "adaptive_locomanip/common/YamlLoad.h"

namespace adaptive_locomanip {

namespace fs = std::filesystem;

namespace {

using yaml::checkKeys;

constexpr double kDeg = M_PI / 180.0;

// `field`: the list's dotted name ("command", "robots[1].command").
std::vector<CommandSegment> loadCommand(const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence()) throw ConfigError(field, "expected a list of {t, vx, vy, yaw_rate}");
  std::vector<CommandSegment> out;
  VelocityCommand cur;
  double last_t = -1.0;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string p = field + "[" + std::to_string(i) + "]";
    checkKeys(node[i], p, {"t", "vx", "vy", "yaw_rate"});
    CommandSegment seg;
    seg.t = yaml::getDouble(node[i], p, "t", 0.0, 1e6);
    if (seg.t < last_t) throw ConfigError(p + ".t", "times must not decrease");
    last_t = seg.t;
    cur.vx = yaml::getDouble(node[i], p, "vx", -10.0, 10.0, cur.vx);
    cur.vy = yaml::getDouble(node[i], p, "vy", -10.0, 10.0, cur.vy);
    cur.yaw_rate = yaml::getDouble(node[i], p, "yaw_rate", -20.0, 20.0, cur.yaw_rate);
    seg.cmd = cur;
    out.push_back(seg);
  }
  return out;
}

// Names become MuJoCo prefixes (`<name>/`) and ROS namespaces: a letter, then letters, digits, '_'.
bool isPlainName(const std::string& n) {
  if (n.empty() || !std::isalpha(static_cast<unsigned char>(n[0]))) return false;
  return std::all_of(n.begin(), n.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

void loadRobots(const YAML::Node& node, Scenario* s) {
  if (!node.IsSequence() || node.size() == 0)
    throw ConfigError("robots", "expected a non-empty list of {name, x, y, yaw_deg, command}");
  s->robots.clear();
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string p = "robots[" + std::to_string(i) + "]";
    checkKeys(node[i], p, {"name", "x", "y", "yaw_deg", "command"});
    ScenarioRobot r;
    if (!node[i]["name"]) throw ConfigError(p + ".name", "required key is missing");
    r.placement.name = yaml::getString(node[i], p, "name");
    if (!isPlainName(r.placement.name))
      throw ConfigError(p + ".name", "must start with a letter and hold only letters, digits and '_', got '" +
                                         r.placement.name + "'");
    if (!names.insert(r.placement.name).second)
      throw ConfigError(p + ".name", "'" + r.placement.name + "' is given twice");
    r.placement.x = yaml::getDouble(node[i], p, "x", -1e4, 1e4, 0.0);
    r.placement.y = yaml::getDouble(node[i], p, "y", -1e4, 1e4, 0.0);
    r.placement.yaw = yaml::getDouble(node[i], p, "yaw_deg", -360.0, 360.0, 0.0) * kDeg;
    if (node[i]["command"]) {
      r.command = loadCommand(node[i]["command"], p + ".command");
      r.own_command = true;
    }
    s->robots.push_back(r);
  }
}

void warnLateCommands(const std::vector<CommandSegment>& command, const std::string& field, Scenario* s) {
  for (std::size_t i = 0; i < command.size(); ++i) {
    if (command[i].t >= s->duration) {
      s->warnings.push_back(field + "[" + std::to_string(i) + "].t: " + std::to_string(command[i].t) +
                            " s is not before the end of the run (duration " + std::to_string(s->duration) +
                            " s): never applied");
    }
  }
}

void loadTerrain(const YAML::Node& node, Scenario* s) {
  checkKeys(node, "terrain", {"friction", "patches", "slope"});
  s->terrain.friction = yaml::getDouble(node, "terrain", "friction", 0.0, 5.0, s->terrain.friction);
  if (s->terrain.friction <= 0.0) throw ConfigError("terrain.friction", "must be positive");
  if (node["patches"]) {
    const YAML::Node ps = node["patches"];
    if (!ps.IsSequence()) throw ConfigError("terrain.patches", "expected a list");
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const std::string p = "terrain.patches[" + std::to_string(i) + "]";
      checkKeys(ps[i], p, {"x_min", "x_max", "y_min", "y_max", "friction"});
      FrictionPatch fp;
      fp.x_min = yaml::getDouble(ps[i], p, "x_min", -1e4, 1e4);
      fp.x_max = yaml::getDouble(ps[i], p, "x_max", -1e4, 1e4);
      fp.y_min = yaml::getDouble(ps[i], p, "y_min", -1e4, 1e4);
      fp.y_max = yaml::getDouble(ps[i], p, "y_max", -1e4, 1e4);
      fp.friction = yaml::getDouble(ps[i], p, "friction", 1e-6, 5.0);
      if (fp.x_max <= fp.x_min) throw ConfigError(p + ".x_max", "must be greater than x_min");
      if (fp.y_max <= fp.y_min) throw ConfigError(p + ".y_max", "must be greater than y_min");
      s->terrain.patches.push_back(fp);
    }
  }
  if (node["slope"]) {
    const YAML::Node sl = node["slope"];
    checkKeys(sl, "terrain.slope", {"start_x", "angle_deg"});
    s->terrain.slope.enabled = true;
    s->terrain.slope.start_x = yaml::getDouble(sl, "terrain.slope", "start_x", -1e4, 1e4, 0.0);
    s->terrain.slope.angle = yaml::getDouble(sl, "terrain.slope", "angle_deg", -30.0, 30.0) * kDeg;
  }
}

void loadObject(const YAML::Node& node, Scenario* s) {
  checkKeys(node, "object", {"mass", "size", "friction", "x", "y", "events"});
  ObjectSpec& o = s->object;
  o.enabled = true;
  if (node["mass"]) {
    o.mass = yaml::getDouble(node, "object", "mass", -1e9, 1e9);
    if (o.mass <= 0.0) throw ConfigError("object.mass", "must be positive, got " + std::to_string(o.mass));
    if (o.mass > 1000.0) throw ConfigError("object.mass", "must be at most 1000 kg");
  }
  if (node["size"]) {
    const auto v = yaml::getVector(node, "object", "size", 3);
    for (int i = 0; i < 3; ++i) {
      if (v[i] <= 0.0) throw ConfigError("object.size[" + std::to_string(i) + "]", "must be positive");
      if (v[i] > 10.0) throw ConfigError("object.size[" + std::to_string(i) + "]", "must be at most 10 m");
    }
    o.size = Vec3(v[0], v[1], v[2]);
  }
  o.friction_given = static_cast<bool>(node["friction"]);
  o.friction = yaml::getDouble(node, "object", "friction", 0.0, 5.0, s->terrain.friction);
  if (o.friction <= 0.0) throw ConfigError("object.friction", "must be positive");
  o.x = yaml::getDouble(node, "object", "x", -1e4, 1e4, o.x);
  o.y = yaml::getDouble(node, "object", "y", -1e4, 1e4, o.y);
  if (node["events"]) {
    const YAML::Node es = node["events"];
    if (!es.IsSequence()) throw ConfigError("object.events", "expected a list");
    for (std::size_t i = 0; i < es.size(); ++i) {
      const std::string p = "object.events[" + std::to_string(i) + "]";
      checkKeys(es[i], p, {"t", "add_mass", "remove", "place_ahead"});
      ObjectEvent ev;
      ev.t = yaml::getDouble(es[i], p, "t", 0.0, 1e6);
      const int kinds = (es[i]["add_mass"] ? 1 : 0) + (es[i]["remove"] ? 1 : 0) + (es[i]["place_ahead"] ? 1 : 0);
      if (kinds != 1) throw ConfigError(p, "needs exactly one of add_mass, remove, place_ahead");
      if (es[i]["add_mass"]) {
        ev.type = ObjectEvent::Type::AddMass;
        ev.value = yaml::getDouble(es[i], p, "add_mass", -1000.0, 1000.0);
      } else if (es[i]["remove"]) {
        if (!yaml::getBool(es[i], p, "remove")) throw ConfigError(p + ".remove", "must be true when given");
        ev.type = ObjectEvent::Type::Remove;
      } else {
        ev.type = ObjectEvent::Type::PlaceAhead;
        ev.value = yaml::getDouble(es[i], p, "place_ahead", 0.0, 10.0);
      }
      o.events.push_back(ev);
    }
    std::stable_sort(o.events.begin(), o.events.end(),
                     [](const ObjectEvent& a, const ObjectEvent& b) { return a.t < b.t; });
    double mass = o.mass;
    for (std::size_t i = 0; i < o.events.size(); ++i) {
      if (o.events[i].type == ObjectEvent::Type::AddMass) {
        mass += o.events[i].value;
        if (mass <= 0.0) throw ConfigError("object.events", "add_mass makes the object mass non-positive");
      }
    }
  }
}

}  // namespace

VelocityCommand commandAt(const std::vector<CommandSegment>& command, double t) {
  VelocityCommand c;
  for (const auto& seg : command) {
    if (seg.t <= t + 1e-12) c = seg.cmd;
  }
  return c;
}

std::vector<RobotPlacement> Scenario::placements() const {
  std::vector<RobotPlacement> out;
  for (const auto& r : robots) out.push_back(r.placement);
  return out;
}

Scenario Scenario::load(const std::string& path, const std::string& default_robot_model) {
  const YAML::Node root = yaml::loadFile(path);
  if (!root.IsMap()) throw ConfigError(path, "a scenario file must be a YAML mapping");
  checkKeys(root, "", {"name", "duration", "robot_model", "gait", "command", "terrain", "object", "controller",
                       "sim", "metrics", "robots"});
  Scenario s;
  s.path = path;
  s.name = root["name"] ? yaml::getString(root, "", "name") : fs::path(path).stem().string();
  if (s.name.empty() || s.name.find('/') != std::string::npos) throw ConfigError("name", "must be a plain non-empty name");
  if (!root["duration"]) throw ConfigError("duration", "required key is missing");
  s.duration = yaml::getDouble(root, "", "duration", -1e9, 1e9);
  if (s.duration <= 0.0) throw ConfigError("duration", "must be positive");
  if (s.duration > 3600.0) throw ConfigError("duration", "must be at most 3600 s");

  const fs::path dir = fs::absolute(fs::path(path)).parent_path();
  if (root["robot_model"]) {
    fs::path model = yaml::getString(root, "", "robot_model");
    if (model.is_relative()) model = dir / model;
    s.robot_model = fs::weakly_canonical(model).string();
  } else {
    s.robot_model = default_robot_model;
  }
  {
    std::ifstream in(s.robot_model);
    if (!in) throw ConfigError("robot_model", "cannot read '" + s.robot_model + "'");
  }
  if (root["gait"]) s.gait = yaml::getString(root, "", "gait");

  if (root["command"]) s.command = loadCommand(root["command"], "command");
  if (root["terrain"]) loadTerrain(root["terrain"], &s);
  if (root["object"]) loadObject(root["object"], &s);
  if (root["controller"]) {
    if (!root["controller"].IsMap()) throw ConfigError("controller", "expected a mapping");
    s.controller = root["controller"];
  }
  if (root["sim"]) {
    if (!root["sim"].IsMap()) throw ConfigError("sim", "expected a mapping");
    s.sim = root["sim"];
  }
  if (root["command"] && s.command.empty()) {
    s.warnings.push_back("command: empty list: the robot only stands");
  }
  warnLateCommands(s.command, "command", &s);
  if (root["robots"]) {
    loadRobots(root["robots"], &s);
    s.robots_given = true;
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const ScenarioRobot& r = s.robots[i];
    if (!r.own_command) continue;
    const std::string field = "robots[" + std::to_string(i) + "].command";
    if (r.command.empty()) s.warnings.push_back(field + ": empty list: the robot only stands");
    warnLateCommands(r.command, field, &s);
  }
  for (std::size_t i = 0; i < s.object.events.size(); ++i) {
    if (s.object.events[i].t >= s.duration) {
      s.warnings.push_back("object.events: an event at t = " + std::to_string(s.object.events[i].t) +
                           " s is not before the end of the run (duration " + std::to_string(s.duration) +
                           " s): never applied");
    }
  }
  s.window_start = 0.5 * s.duration;
  s.window_end = s.duration;
  if (root["metrics"]) {
    checkKeys(root["metrics"], "metrics", {"window"});
    if (root["metrics"]["window"]) {
      const auto w = yaml::getVector(root["metrics"], "metrics", "window", 2, 0.0, 1e6);
      if (w[1] <= w[0]) throw ConfigError("metrics.window", "end must be after start");
      if (w[0] >= s.duration) throw ConfigError("metrics.window", "starts after the run ends");
      s.window_start = w[0];
      s.window_end = std::min(w[1], s.duration);
    }
  }
  return s;
}

}  // namespace adaptive_locomanip
