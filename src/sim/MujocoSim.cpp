#include "adaptive_locomanip/sim/MujocoSim.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "adaptive_locomanip/common/Rotation.h"
#include "adaptive_locomanip/sim/GroundFriction.h"
#include "adaptive_locomanip/sim/MotorModel.h"

namespace adaptive_locomanip {

namespace {

// Terrain contacts (they win foot-terrain pairs by priority) are stiffer than MuJoCo's default solref
// (0.02 s time constant): with the default a standing foot sinks 0.4-0.6 mm. At 5 ms (5 physics steps,
// within MuJoCo's 2-step stability bound) it sinks about 16 times less, and hard floors are closer to that.
// (It was first set so that a foot would not sink through the former 0.5 mm patch step; it stays on its own
// merits: with the default the loaded feet creep, push_5kg runs at vx_rmse 0.037 / est_vx_rmse 0.050 instead
// of 0.0064 / 0.0070, the 2 kg friction_transition at 0.058 instead of 0.038; runner, noise on, seed 1.)
constexpr const char* kTerrainSolref = "0.005 1";
constexpr double kRemoveSideDistance = 10.0;  // m, where Remove puts the object, beside the robot
constexpr int kGroundPriority = 1;
constexpr int kObjectPriority = 2;  // object friction wins against ground, slope and robot
// An object without its own friction: the terrain geom under it wins (its friction and stiffness), so a
// patch changes the object's sliding friction where it lies (GroundFriction). Against the robot's geoms
// (priority 0 too) MuJoCo mixes by taking the larger friction.
constexpr int kGroundFrictionObjectPriority = 0;
// The object's contacts are detected this far out (margin) but enter the solver only when touching
// (gap = margin): no change to the physics. The head "touches" the object within it, so the sub-mm
// chatter of a stiff box against the trotting robot's head (0.4206-0.4214 m trunk-to-box centre in
// heavy_10kg, the contact lost for single 1-10 ms ticks: 88 % "touching" without it) is not counted as
// losing the box.
constexpr double kObjectTouchDistance = 0.002;  // m
constexpr int kMinNconmax = 200;
constexpr int kMinNjmax = 1000;
// The IMU: a site of this name on the trunk (added at the trunk origin if the robot file has none) and
// the scene's sensors on it.
constexpr const char* kImuSite = "imu";
constexpr const char* kAccelSensor = "mujoco_sim_imu_accelerometer";
constexpr const char* kGyroSensor = "mujoco_sim_imu_gyro";
constexpr const char* kQuatSensor = "mujoco_sim_imu_framequat";

std::string readText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("MujocoSim: cannot read model file " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string dirName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string absolutePath(const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  char buf[4096];
  if (!getcwd(buf, sizeof(buf))) throw std::runtime_error("MujocoSim: getcwd failed");
  return std::string(buf) + "/" + path;
}

bool isAbsolute(const std::string& p) { return !p.empty() && p[0] == '/'; }

std::string num(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

std::string vec3(double a, double b, double c) { return num(a) + " " + num(b) + " " + num(c); }

// Strips the outer <mujoco ...> ... </mujoco> of an included file, as MJCF <include> does.
std::string includeBody(const std::string& text, const std::string& path) {
  const auto open = text.find("<mujoco");
  const auto close = text.rfind("</mujoco>");
  if (open == std::string::npos || close == std::string::npos || close < open)
    throw std::runtime_error("MujocoSim: included file " + path + " has no <mujoco> element");
  const auto openEnd = text.find('>', open);
  if (openEnd == std::string::npos || openEnd > close)
    throw std::runtime_error("MujocoSim: included file " + path + " has a malformed <mujoco> tag");
  if (text[openEnd - 1] == '/') return "";
  return text.substr(openEnd + 1, close - openEnd - 1);
}

// Inlines <include file="..."/> (paths relative to the main model's folder, as in MuJoCo), so the composed
// scene can live in /tmp and still find every part.
std::string inlineIncludes(std::string text, const std::string& baseDir, int depth) {
  if (depth > 16) throw std::runtime_error("MujocoSim: <include> nesting deeper than 16 in " + baseDir);
  static const std::regex inc(R"re(<include\s+file\s*=\s*"([^"]*)"\s*/>)re");
  std::smatch m;
  std::string out;
  auto begin = text.cbegin();
  while (std::regex_search(begin, text.cend(), m, inc)) {
    out.append(begin, m[0].first);
    const std::string file = m[1].str();
    const std::string path = isAbsolute(file) ? file : baseDir + "/" + file;
    out += inlineIncludes(includeBody(readText(path), path), baseDir, depth + 1);
    begin = m[0].second;
  }
  out.append(begin, text.cend());
  return out;
}

// Makes relative compiler directories absolute; gives models with relative asset files and no asset
// directory a meshdir/texturedir equal to the model's folder.
std::string absolutizeAssetDirs(std::string text, const std::string& modelDir) {
  bool hasDir[3] = {false, false, false};
  const char* attrs[3] = {"meshdir", "texturedir", "assetdir"};
  for (int i = 0; i < 3; ++i) {
    const std::regex re(std::string(R"re((<compiler\b[^>]*\b))re") + attrs[i] + R"re(\s*=\s*"([^"]*)")re");
    std::string out;
    std::smatch m;
    auto begin = text.cbegin();
    while (std::regex_search(begin, text.cend(), m, re)) {
      hasDir[i] = true;
      out.append(begin, m[0].first);
      const std::string dir = m[2].str();
      out += m[1].str() + attrs[i] + "=\"" + (isAbsolute(dir) ? dir : modelDir + "/" + dir) + "\"";
      begin = m[0].second;
    }
    out.append(begin, text.cend());
    text = out;
  }
  static const std::regex assetFile(R"re(<(mesh|hfield|texture|skin)\b[^>]*\bfile\s*=\s*"([^/"][^"]*)")re");
  if (hasDir[2] || !std::regex_search(text, assetFile)) return text;
  std::string extra;
  if (!hasDir[0]) extra += " meshdir=\"" + modelDir + "\"";
  if (!hasDir[1]) extra += " texturedir=\"" + modelDir + "\"";
  if (extra.empty()) return text;
  const auto open = text.find("<mujoco");
  const auto openEnd = open == std::string::npos ? std::string::npos : text.find('>', open);
  if (openEnd == std::string::npos) throw std::runtime_error("MujocoSim: model has no <mujoco> element");
  text.insert(openEnd + 1, "\n  <compiler" + extra + "/>");
  return text;
}

int maxIntAttribute(const std::string& text, const std::string& element, const std::string& attr) {
  const std::regex re("<" + element + R"re(\b[^>]*\b)re" + attr + R"re(\s*=\s*"\s*(-?\d+)\s*")re");
  int best = std::numeric_limits<int>::min();
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    best = std::max(best, std::stoi((*it)[1].str()));
  return best;
}

// Adds <site name="imu"/> at the origin of body `trunk` unless the model already has a site named imu
// (then that one is the IMU, wherever the robot file puts it). A model without a trunk body is left
// alone: findParts reports it.
bool hasImuSite(const std::string& text) {
  static const std::regex site(R"re(<site\b[^>]*\bname\s*=\s*"imu")re");
  return std::regex_search(text, site);
}

std::string withImuSite(const std::string& text) {
  if (hasImuSite(text)) return text;
  static const std::regex trunk(R"re(<body\b[^>]*\bname\s*=\s*"trunk"[^>]*>)re");
  std::smatch m;
  if (!std::regex_search(text, m, trunk)) return text;
  const std::string tag = m[0].str();
  if (tag.size() >= 2 && tag.compare(tag.size() - 2, 2, "/>") == 0) return text;
  std::string out = text;
  out.insert(m.position(0) + m.length(0),
             std::string("\n      <site name=\"") + kImuSite + "\" pos=\"0 0 0\"/> <!-- added by MujocoSim -->");
  return out;
}

// Attributes naming an element of the robot: its own name and MJCF's references to the robot's bodies,
// joints, geoms, sites, tendons and actuators. Default classes, meshes, materials, textures and height
// fields stay shared by every copy of the robot (they are assets, not parts).
bool isTagEnd(char c) { return c == '>' || c == '/' || std::isspace(static_cast<unsigned char>(c)); }

std::string prefixNames(const std::string& text, const std::string& prefix) {
  static const std::regex attr(
      R"re(\b(name|joint|joint1|joint2|jointinparent|body|body1|body2|geom|geom1|geom2|site|sidesite|slidersite|cranksite|objname|refname|tendon|tendon1|tendon2|actuator|target)(\s*=\s*")([^"]*)")re");
  std::string out;
  std::smatch m;
  auto begin = text.cbegin();
  while (std::regex_search(begin, text.cend(), m, attr)) {
    out.append(begin, m[0].first);
    out += m[1].str() + m[2].str() + (m[3].length() > 0 ? prefix : "") + m[3].str() + "\"";
    begin = m[0].second;
  }
  out.append(begin, text.cend());
  return out;
}

// Calls f(open, contentBegin, contentEnd, closeEnd) for every <tag ...>...</tag> section (top-level MJCF
// sections do not nest in themselves); self-closing <tag/> sections are skipped. Returns the text with each
// section replaced by what f returns. Plain string search: libstdc++'s recursive regex overflows its stack on
// a match as long as a robot's worldbody.
template <class F>
std::string rewriteSections(const std::string& text, const std::string& tag, F f) {
  const std::string open = "<" + tag, close = "</" + tag + ">";
  std::string out;
  std::size_t pos = 0;
  for (std::size_t a = text.find(open); a != std::string::npos; a = text.find(open, a + 1)) {
    if (a < pos || a + open.size() >= text.size() || !isTagEnd(text[a + open.size()])) continue;
    const std::size_t tagEnd = text.find('>', a);
    if (tagEnd == std::string::npos) throw std::runtime_error("MujocoSim: unterminated <" + tag + "> tag");
    if (text[tagEnd - 1] == '/') continue;
    const std::size_t b = text.find(close, tagEnd);
    if (b == std::string::npos) throw std::runtime_error("MujocoSim: <" + tag + "> without " + close);
    out.append(text, pos, a - pos);
    out += f(text.substr(a, tagEnd + 1 - a), text.substr(tagEnd + 1, b - tagEnd - 1));
    pos = b + close.size();
  }
  out.append(text, pos, std::string::npos);
  return out;
}

// The robot's parts once per prefix, names prefixed (`a1_left/trunk`, `a1_left/FR_hip_joint`, ...): the
// sections that hold parts or refer to them are repeated inside themselves; keyframes (one robot's qpos)
// are dropped.
std::string replicateRobot(const std::string& text, const std::vector<std::string>& prefixes) {
  std::string out = text;
  for (const char* tag : {"worldbody", "actuator", "sensor", "contact", "equality", "tendon"}) {
    const std::string close = std::string("</") + tag + ">";
    out = rewriteSections(out, tag, [&](const std::string& openTag, const std::string& content) {
      std::string copies;
      for (const auto& p : prefixes) copies += prefixNames(content, p);
      return openTag + copies + close;
    });
  }
  return rewriteSections(out, "keyframe", [](const std::string&, const std::string&) { return std::string(); });
}

// Rotation of a body resting on the ground with heading `yaw`, tilted onto the slope at x.
Mat3 restingRotation(const TerrainSpec& t, double x, double y, double yaw) {
  const double a = t.slopeAngleAt(x, y);
  return Eigen::AngleAxisd(-a, Vec3::UnitY()).toRotationMatrix() * rotationZ(yaw);
}

Quat quatFromWxyz(const mjtNum* q) { return Quat(q[0], q[1], q[2], q[3]).normalized(); }

}  // namespace

// One robot of the scene: where its parts are in the model and what its motors and sensors hold.
struct RobotSlot {
  RobotPlacement placement;
  std::string prefix;  // of its MuJoCo names: "" with one robot, else "<name>/"
  int trunk_body = -1;
  int trunk_qadr = -1, trunk_dadr = -1;
  std::array<int, kNumJoints> qadr{}, dadr{}, actuator{};  // actuator -1: torque through qfrc_applied
  PerLeg<int> foot_geom{};
  int accel_adr = -1, gyro_adr = -1, quat_adr = -1;  // sensordata addresses
  Quat imu_in_trunk = Quat::Identity();               // the imu site's orientation in the trunk frame

  std::optional<SensorModel> sensors;
  LowCmd cmd;                    // the latest write()
  std::deque<LowCmd> in_flight;  // latencySteps() commands on their way to the motors, oldest first
  Vec12 tau_applied = Vec12::Zero();
  Vec3 accel_body = Vec3::Zero();     // specific force over the last step, trunk axes
  PerLeg<double> foot_force{};        // contact normal forces over the last step
  PerLeg<Vec3> foot_contact_force{};  // the ground's force on each foot over the last step, world
  Vec3 object_push_force = Vec3::Zero();  // its geoms' contact force on the object over the last step
  LowState measured;                  // what read() returns
};

struct MujocoSim::Impl {
  TerrainSpec terrain;
  ObjectSpec object;
  RobotParams params;
  SimSettings settings;
  std::vector<ObjectEvent> events;  // time-sorted copy
  std::size_t next_event = 0;

  mjModel* m = nullptr;
  mjData* d = nullptr;

  std::vector<RobotSlot> robots;
  int object_body = -1;
  int object_geom = -1;
  int object_qadr = -1, object_dadr = -1;
  double object_mass0 = 0.0;
  std::array<double, 3> object_inertia0{};

  GroundFriction ground_friction;  // the patches: friction regions of the ground, no geometry
  std::optional<MotorModel> motor;
  Vec3 object_force = Vec3::Zero();
  long steps = 0;

  ~Impl() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }

  const RobotSlot& robot(int r) const {
    if (r < 0 || r >= static_cast<int>(robots.size()))
      throw std::out_of_range("MujocoSim: robot index " + std::to_string(r) + " out of range");
    return robots[r];
  }
  RobotSlot& robot(int r) { return const_cast<RobotSlot&>(static_cast<const Impl*>(this)->robot(r)); }

  double groundHeight(double x, double y) const { return terrain.heightAt(x, y); }

  std::string sceneBlock(const std::string& robotText, bool hasImu) const {
    std::ostringstream s;
    const int copies = static_cast<int>(robots.size());
    const int nconmax = copies * std::max(kMinNconmax, maxIntAttribute(robotText, "size", "nconmax"));
    const int njmax = copies * std::max(kMinNjmax, maxIntAttribute(robotText, "size", "njmax"));
    s << "\n  <!-- scene added by MujocoSim -->\n";
    s << "  <size nconmax=\"" << nconmax << "\" njmax=\"" << njmax << "\"/>\n";
    s << "  <worldbody>\n";
    s << "    <light name=\"scene_light\" pos=\"0 0 4\" dir=\"0 0 -1\" directional=\"true\"/>\n";
    const auto fr = [](double mu) { return num(mu) + " 0.005 0.0001"; };
    for (std::size_t i = 0; i < terrain.patches.size(); ++i) {
      const auto& p = terrain.patches[i];
      if (!(p.x_max > p.x_min) || !(p.y_max > p.y_min))
        throw std::runtime_error("MujocoSim: friction patch " + std::to_string(i) + " has an empty area");
    }
    s << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 0.05\" friction=\"" << fr(terrain.friction)
      << "\" priority=\"" << kGroundPriority << "\" condim=\"3\" solref=\"" << kTerrainSolref << "\"/>\n";
    if (terrain.slope.enabled) {
      const double h = -0.5 * terrain.slope.angle;  // rotation about y by -angle: rises along +x
      s << "    <geom name=\"slope\" type=\"plane\" size=\"0 0 0.05\" pos=\"" << vec3(terrain.slope.start_x, 0, 0)
        << "\" quat=\"" << num(std::cos(h)) << " 0 " << num(std::sin(h)) << " 0\" friction=\""
        << fr(terrain.friction) << "\" priority=\"" << kGroundPriority << "\" condim=\"3\" solref=\""
        << kTerrainSolref << "\"/>\n";
    }
    if (object.enabled) {
      const Vec3& sz = object.size;
      if (!(sz.minCoeff() > 0.0) || !(object.mass > 0.0))
        throw std::runtime_error("MujocoSim: object size and mass must be positive");
      const double mm = object.mass;
      const Vec3 inertia(mm / 12.0 * (sz.y() * sz.y() + sz.z() * sz.z()),
                         mm / 12.0 * (sz.x() * sz.x() + sz.z() * sz.z()),
                         mm / 12.0 * (sz.x() * sz.x() + sz.y() * sz.y()));
      s << "    <body name=\"object\" pos=\"" << vec3(object.x, object.y, 0.5 * sz.z()) << "\">\n";
      s << "      <freejoint name=\"object_joint\"/>\n";
      s << "      <inertial pos=\"0 0 0\" mass=\"" << num(mm) << "\" diaginertia=\""
        << vec3(inertia.x(), inertia.y(), inertia.z()) << "\"/>\n";
      s << "      <geom name=\"object\" type=\"box\" size=\"" << vec3(0.5 * sz.x(), 0.5 * sz.y(), 0.5 * sz.z())
        << "\" friction=\"" << fr(object.friction) << "\" priority=\""
        << (object.friction_given ? kObjectPriority : kGroundFrictionObjectPriority) << "\" margin=\""
        << num(kObjectTouchDistance) << "\" gap=\"" << num(kObjectTouchDistance)
        << "\" condim=\"3\" rgba=\"0.2 0.4 0.8 1\"/>\n";
      s << "    </body>\n";
    }
    s << "  </worldbody>\n";
    if (!hasImu) return s.str();  // no trunk to put it on: findParts says so
    s << "  <sensor>\n";
    for (const RobotSlot& r : robots) {
      const std::string site = r.prefix + kImuSite;
      s << "    <accelerometer name=\"" << r.prefix << kAccelSensor << "\" site=\"" << site << "\"/>\n";
      s << "    <gyro name=\"" << r.prefix << kGyroSensor << "\" site=\"" << site << "\"/>\n";
      s << "    <framequat name=\"" << r.prefix << kQuatSensor << "\" objtype=\"site\" objname=\"" << site << "\"/>\n";
    }
    s << "  </sensor>\n";
    return s.str();
  }

  void load(const std::string& mjcfPath) {
    const std::string absPath = absolutePath(mjcfPath);
    const std::string modelDir = dirName(absPath);
    std::string text = readText(absPath);
    text = inlineIncludes(text, modelDir, 0);
    text = absolutizeAssetDirs(text, modelDir);
    text = withImuSite(text);
    const bool hasImu = hasImuSite(text);
    if (robots.size() > 1) {
      std::vector<std::string> prefixes;
      for (const RobotSlot& r : robots) prefixes.push_back(r.prefix);
      text = replicateRobot(text, prefixes);
    }
    const auto close = text.rfind("</mujoco>");
    if (close == std::string::npos) throw std::runtime_error("MujocoSim: " + mjcfPath + " has no </mujoco>");
    text.insert(close, sceneBlock(text, hasImu));

    char tmpl[] = "/tmp/adaptive_locomanip_sceneXXXXXX.xml";
    const int fd = mkstemps(tmpl, 4);
    if (fd < 0) throw std::runtime_error("MujocoSim: cannot create a temporary scene file in /tmp");
    const ssize_t n = ::write(fd, text.data(), text.size());
    ::close(fd);
    if (n != static_cast<ssize_t>(text.size())) {
      std::remove(tmpl);
      throw std::runtime_error(std::string("MujocoSim: cannot write the temporary scene file ") + tmpl);
    }
    char err[1000] = "";
    m = mj_loadXML(tmpl, nullptr, err, sizeof(err));
    std::remove(tmpl);
    if (!m) {
      std::string e(err);
      std::replace(e.begin(), e.end(), '\n', ' ');
      throw std::runtime_error("MujocoSim: MuJoCo cannot load " + mjcfPath + " with the scene: " + e);
    }
    d = mj_makeData(m);
    if (!d) throw std::runtime_error("MujocoSim: mj_makeData failed for " + mjcfPath);
    m->opt.timestep = settings.timestep;  // settings win over any <option timestep> in the robot file
    if (settings.elliptic_cones) m->opt.cone = mjCONE_ELLIPTIC;
    m->opt.impratio = settings.impratio;
  }

  int id(mjtObj type, const std::string& name) const { return mj_name2id(m, type, name.c_str()); }

  void findParts(const std::string& mjcfPath) {
    const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
    const int slope = mj_name2id(m, mjOBJ_GEOM, "slope");
    std::vector<int> terrainGeoms{ground};
    if (slope >= 0) terrainGeoms.push_back(slope);
    ground_friction = GroundFriction(terrain, terrainGeoms);
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_type[g] == mjGEOM_PLANE && g != ground && g != slope) {
        m->geom_contype[g] = 0;  // the robot file's own floor: ours is the only ground
        m->geom_conaffinity[g] = 0;
      }
    }
    for (RobotSlot& r : robots) findRobotParts(mjcfPath, &r);
    if (object.enabled) {
      object_body = mj_name2id(m, mjOBJ_BODY, "object");
      object_geom = mj_name2id(m, mjOBJ_GEOM, "object");
      const int oj = m->body_jntadr[object_body];
      object_qadr = m->jnt_qposadr[oj];
      object_dadr = m->jnt_dofadr[oj];
      object_mass0 = m->body_mass[object_body];
      for (int k = 0; k < 3; ++k) object_inertia0[k] = m->body_inertia[3 * object_body + k];
    }
  }

  void findRobotParts(const std::string& mjcfPath, RobotSlot* rp) {
    RobotSlot& r = *rp;
    const std::string& p = r.prefix;
    r.trunk_body = id(mjOBJ_BODY, p + "trunk");
    if (r.trunk_body < 0) throw std::runtime_error("MujocoSim: " + mjcfPath + " has no body '" + p + "trunk'");
    const int tj = m->body_jntadr[r.trunk_body];
    if (m->body_jntnum[r.trunk_body] < 1 || m->jnt_type[tj] != mjJNT_FREE)
      throw std::runtime_error("MujocoSim: body '" + p + "trunk' in " + mjcfPath + " has no free joint");
    r.trunk_qadr = m->jnt_qposadr[tj];
    r.trunk_dadr = m->jnt_dofadr[tj];

    const char* jointNames[kJointsPerLeg] = {"hip", "thigh", "calf"};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (int k = 0; k < kJointsPerLeg; ++k) {
        const int i = kJointsPerLeg * leg + k;
        const std::string name = p + legName(leg) + "_" + jointNames[k] + "_joint";
        const int j = id(mjOBJ_JOINT, name);
        if (j < 0) throw std::runtime_error("MujocoSim: " + mjcfPath + " has no joint '" + name + "'");
        if (m->jnt_type[j] != mjJNT_HINGE)
          throw std::runtime_error("MujocoSim: joint '" + name + "' in " + mjcfPath + " is not a hinge");
        r.qadr[i] = m->jnt_qposadr[j];
        r.dadr[i] = m->jnt_dofadr[j];
        r.actuator[i] = bindActuator(j);
      }
      const std::string calf = p + legName(leg) + "_calf";
      const int cb = id(mjOBJ_BODY, calf);
      if (cb < 0) throw std::runtime_error("MujocoSim: " + mjcfPath + " has no body '" + calf + "'");
      int best = -1;
      double bestDist = -1.0;
      for (int g = 0; g < m->ngeom; ++g) {
        if (m->geom_bodyid[g] != cb || m->geom_type[g] != mjGEOM_SPHERE) continue;
        const double dist = mju_norm3(m->geom_pos + 3 * g);  // the foot is the sphere farthest from the knee
        if (dist > bestDist) {
          bestDist = dist;
          best = g;
        }
      }
      if (best < 0) throw std::runtime_error("MujocoSim: body '" + calf + "' in " + mjcfPath + " has no sphere foot geom");
      r.foot_geom[leg] = best;
    }
    const int site = id(mjOBJ_SITE, p + kImuSite);
    if (site < 0 || m->site_bodyid[site] != r.trunk_body)
      throw std::runtime_error("MujocoSim: site '" + p + kImuSite + "' in " + mjcfPath + " is not on body '" + p + "trunk'");
    r.imu_in_trunk = quatFromWxyz(m->site_quat + 4 * site);
    r.accel_adr = m->sensor_adr[id(mjOBJ_SENSOR, p + kAccelSensor)];
    r.gyro_adr = m->sensor_adr[id(mjOBJ_SENSOR, p + kGyroSensor)];
    r.quat_adr = m->sensor_adr[id(mjOBJ_SENSOR, p + kQuatSensor)];
  }

  // A plain motor (gain 1, no bias, gear 1, control range covering the limit) takes the torque as ctrl;
  // anything else on the joint (e.g. Menagerie's position servos) is neutralised and the torque goes
  // through qfrc_applied, so the only motor law is ours.
  int bindActuator(int joint) {
    std::vector<int> acts;
    for (int a = 0; a < m->nu; ++a)
      if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == joint) acts.push_back(a);
    const double lim = settings.torque_limit;
    if (acts.size() == 1) {
      const int a = acts[0];
      const mjtNum* g = m->actuator_gainprm + mjNGAIN * a;
      const mjtNum* b = m->actuator_biasprm + mjNBIAS * a;
      bool plain = m->actuator_gaintype[a] == mjGAIN_FIXED && g[0] == 1.0 && m->actuator_biastype[a] == mjBIAS_NONE &&
                   m->actuator_gear[6 * a] == 1.0 && m->actuator_dyntype[a] == mjDYN_NONE;
      for (int k = 0; k < 3; ++k) plain = plain && b[k] == 0.0;
      if (m->actuator_ctrllimited[a])
        plain = plain && m->actuator_ctrlrange[2 * a] <= -lim && m->actuator_ctrlrange[2 * a + 1] >= lim;
      if (m->actuator_forcelimited[a])
        plain = plain && m->actuator_forcerange[2 * a] <= -lim && m->actuator_forcerange[2 * a + 1] >= lim;
      if (plain) return a;
    }
    for (int a : acts) {
      m->actuator_gaintype[a] = mjGAIN_FIXED;
      m->actuator_biastype[a] = mjBIAS_NONE;
      for (int k = 0; k < mjNGAIN; ++k) m->actuator_gainprm[mjNGAIN * a + k] = 0.0;
      for (int k = 0; k < mjNBIAS; ++k) m->actuator_biasprm[mjNBIAS * a + k] = 0.0;
    }
    return -1;
  }

  // True when a contact of the current state (within kObjectTouchDistance) joins the object and a geom
  // welded to robot r's trunk (the trunk box, the head: every body rigidly attached to it, not the legs).
  bool trunkTouchesObject(const RobotSlot& r) const {
    const int trunk_weld = m->body_weldid[r.trunk_body];
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      const int other = con.geom1 == object_geom ? con.geom2 : con.geom2 == object_geom ? con.geom1 : -1;
      if (other >= 0 && m->body_weldid[m->geom_bodyid[other]] == trunk_weld) return true;
    }
    return false;
  }

  Mat3 trunkRotation(const RobotSlot& r) const { return quatFromWxyz(d->qpos + r.trunk_qadr + 3).toRotationMatrix(); }

  void placeObject(double x, double y, double yaw) {
    const Mat3 R = restingRotation(terrain, x, y, yaw);
    const Vec3 centre = Vec3(x, y, groundHeight(x, y)) + R.col(2) * (0.5 * object.size.z());
    const Quat q(R);
    mjtNum* qp = d->qpos + object_qadr;
    for (int k = 0; k < 3; ++k) qp[k] = centre[k];
    qp[3] = q.w();
    qp[4] = q.x();
    qp[5] = q.y();
    qp[6] = q.z();
    for (int k = 0; k < 6; ++k) d->qvel[object_dadr + k] = 0.0;
  }

  // Remove and PlaceAhead act relative to the first robot.
  void applyEvent(const ObjectEvent& e) {
    if (!object.enabled) return;
    const RobotSlot& r = robots.front();
    const Vec3 pos(d->qpos[r.trunk_qadr], d->qpos[r.trunk_qadr + 1], d->qpos[r.trunk_qadr + 2]);
    const double yaw = rpyFromRotation(trunkRotation(r)).z();
    const Mat3 Rz = rotationZ(yaw);
    switch (e.type) {
      case ObjectEvent::Type::AddMass: {
        const double oldMass = m->body_mass[object_body];
        const double newMass = oldMass + e.value;
        if (!(newMass > 0.0))
          throw std::runtime_error("MujocoSim: AddMass event at t=" + num(e.t) + " leaves the object without mass");
        m->body_mass[object_body] = newMass;
        for (int k = 0; k < 3; ++k) m->body_inertia[3 * object_body + k] *= newMass / oldMass;
        break;
      }
      case ObjectEvent::Type::Remove: {
        const Vec3 p = pos + Rz * Vec3(0.0, kRemoveSideDistance, 0.0);
        placeObject(p.x(), p.y(), yaw);
        break;
      }
      case ObjectEvent::Type::PlaceAhead: {
        const Vec3 headFront = pos + Rz * Vec3(params.head_offset_x + params.head_half_size.x(), 0.0, 0.0);
        const Vec3 p = headFront + Rz * Vec3(e.value + 0.5 * object.size.x(), 0.0, 0.0);
        placeObject(p.x(), p.y(), yaw);
        break;
      }
    }
  }

  void reset() {
    mj_resetData(m, d);
    if (object.enabled) {
      m->body_mass[object_body] = object_mass0;
      for (int k = 0; k < 3; ++k) m->body_inertia[3 * object_body + k] = object_inertia0[k];
    }
    next_event = 0;
    steps = 0;
    for (RobotSlot& r : robots) {
      r.tau_applied.setZero();
      r.cmd = LowCmd{};
      r.in_flight.assign(settings.latencySteps(), LowCmd{});
      mjtNum* base = d->qpos + r.trunk_qadr;
      base[0] = r.placement.x;
      base[1] = r.placement.y;
      base[2] = 0.0;
      base[3] = std::cos(0.5 * r.placement.yaw);
      base[4] = base[5] = 0.0;
      base[6] = std::sin(0.5 * r.placement.yaw);
      for (int i = 0; i < kNumJoints; ++i) d->qpos[r.qadr[i]] = params.stand_pose[i % kJointsPerLeg];
    }
    if (settings.initial_height > 0.0) {
      for (RobotSlot& r : robots) d->qpos[r.trunk_qadr + 2] = groundHeight(r.placement.x, r.placement.y) + settings.initial_height;
    } else {
      mj_kinematics(m, d);
      for (RobotSlot& r : robots) {
        double lift = -std::numeric_limits<double>::infinity();
        for (int leg = 0; leg < kNumLegs; ++leg) {
          const int g = r.foot_geom[leg];
          const mjtNum* p = d->geom_xpos + 3 * g;
          lift = std::max(lift, groundHeight(p[0], p[1]) + m->geom_size[3 * g] - p[2]);
        }
        d->qpos[r.trunk_qadr + 2] = lift;
      }
    }
    if (object.enabled) placeObject(object.x, object.y, 0.0);
    applyObjectForce();
    forwardWithGroundFriction(m, d, ground_friction);
    const Vec3 up = -Vec3(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
    for (RobotSlot& r : robots) {
      r.accel_body = trunkRotation(r).transpose() * up;
      r.foot_force = contactNormalForces(r);
      r.object_push_force = objectPushForce(r);
      r.sensors->reset();
      r.measured = r.sensors->measure(idealState(r));
    }
  }

  // The force robot r's geoms exert on the object in the current contacts (world frame): MuJoCo's
  // contact force acts on geom2 along the frame's normal (from geom1 to geom2).
  Vec3 objectPushForce(const RobotSlot& r) const {
    Vec3 sum = Vec3::Zero();
    if (!object.enabled) return sum;
    const int root = m->body_rootid[r.trunk_body];
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      const int other = con.geom1 == object_geom ? con.geom2 : con.geom2 == object_geom ? con.geom1 : -1;
      if (other < 0 || m->body_rootid[m->geom_bodyid[other]] != root) continue;
      mjtNum f[6];
      mj_contactForce(m, d, c, f);
      Vec3 world = Vec3::Zero();
      for (int k = 0; k < 3; ++k) world += f[k] * Vec3(con.frame[3 * k], con.frame[3 * k + 1], con.frame[3 * k + 2]);
      sum += con.geom2 == object_geom ? world : Vec3(-world);
    }
    return sum;
  }

  // The ground's force on each foot over the last step: its normal component (MuJoCo's contact-frame f[0])
  // and, when `world` is given, the whole force in world axes (as objectPushForce: MuJoCo's force acts on
  // geom2). One pass over the contacts for both.
  void footContactForces(const RobotSlot& r, PerLeg<double>* normal, PerLeg<Vec3>* world) const {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      (*normal)[leg] = 0.0;
      if (world) (*world)[leg].setZero();
      for (int c = 0; c < d->ncon; ++c) {
        const mjContact& con = d->contact[c];
        if (con.geom1 != r.foot_geom[leg] && con.geom2 != r.foot_geom[leg]) continue;
        mjtNum f[6];
        mj_contactForce(m, d, c, f);
        (*normal)[leg] += f[0];
        if (!world) continue;
        Vec3 w = Vec3::Zero();
        for (int k = 0; k < 3; ++k) w += f[k] * Vec3(con.frame[3 * k], con.frame[3 * k + 1], con.frame[3 * k + 2]);
        (*world)[leg] += con.geom2 == r.foot_geom[leg] ? w : Vec3(-w);
      }
    }
  }

  PerLeg<double> contactNormalForces(const RobotSlot& r) const {
    PerLeg<double> out{};
    footContactForces(r, &out, nullptr);
    return out;
  }

  Vec3 sensorVec3(int adr) const { return Vec3(d->sensordata[adr], d->sensordata[adr + 1], d->sensordata[adr + 2]); }

  // The exact LowState: sensors in trunk axes, true joints, the torque the motors applied.
  LowState idealState(const RobotSlot& r) const {
    LowState st;
    st.time = d->time;
    st.imu_quat = (quatFromWxyz(d->sensordata + r.quat_adr) * r.imu_in_trunk.conjugate()).normalized();
    st.gyro = r.imu_in_trunk * sensorVec3(r.gyro_adr);
    st.accel = r.accel_body;
    for (int i = 0; i < kNumJoints; ++i) {
      st.q[i] = d->qpos[r.qadr[i]];
      st.dq[i] = d->qvel[r.dadr[i]];
    }
    st.tau = r.tau_applied;
    st.foot_force = r.foot_force;
    return st;
  }

  void applyObjectForce() {
    if (!object.enabled) return;
    for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * object_body + k] = object_force[k];
  }

  void checkDiverged(double t) const {
    bool bad = d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQPOS].number > 0 ||
               d->warning[mjWARN_BADQVEL].number > 0;
    for (int i = 0; i < m->nq && !bad; ++i) bad = !std::isfinite(d->qpos[i]);
    for (int i = 0; i < m->nv && !bad; ++i) bad = !std::isfinite(d->qvel[i]);
    if (bad) throw std::runtime_error("MuJoCo simulation diverged at t=" + num(t));
    if (d->warning[mjWARN_CONTACTFULL].number > 0 || d->warning[mjWARN_CNSTRFULL].number > 0)
      throw std::runtime_error("MuJoCo contact/constraint buffer full at t=" + num(t) + " (raise <size nconmax/njmax>)");
  }

  void applyMotors(RobotSlot& r) {
    r.in_flight.push_back(r.cmd);
    const LowCmd due = r.in_flight.front();
    r.in_flight.pop_front();
    for (int i = 0; i < kNumJoints; ++i) {
      const MotorCmd& c = due.motor[i];
      const double q = d->qpos[r.qadr[i]], dq = d->qvel[r.dadr[i]];
      const double tc = motor->clamp(c.kp * (c.q - q) + c.kd * (c.dq - dq) + c.tau, dq);
      r.tau_applied[i] = tc;
      if (r.actuator[i] >= 0) {
        d->ctrl[r.actuator[i]] = tc;
        d->qfrc_applied[r.dadr[i]] = 0.0;
      } else {
        d->qfrc_applied[r.dadr[i]] = tc;
      }
    }
  }

  void step() {
    const double dt = m->opt.timestep;
    const double tOld = d->time;
    const double tNew = tOld + dt;
    bool changed = false;
    while (next_event < events.size() && events[next_event].t <= tNew + 1e-9) {
      applyEvent(events[next_event++]);
      changed = true;
    }
    if (changed) step1WithGroundFriction(m, d, ground_friction);  // an event moved the object or changed its mass: redo positions

    for (RobotSlot& r : robots) applyMotors(r);
    applyObjectForce();

    mj_step2(m, d);
    ++steps;
    checkDiverged(tOld);
    // mj_step2 computed accelerations, contact forces and the accelerometer for the state before
    // integration: the step just taken. Kept before step1WithGroundFriction replaces the contacts.
    for (RobotSlot& r : robots) {
      r.accel_body = r.imu_in_trunk * sensorVec3(r.accel_adr);
      footContactForces(r, &r.foot_force, &r.foot_contact_force);
      r.object_push_force = objectPushForce(r);
    }
    step1WithGroundFriction(m, d, ground_friction);
    checkDiverged(tNew);
    for (RobotSlot& r : robots) r.measured = r.sensors->measure(idealState(r));
  }
};

MujocoSim::MujocoSim(const std::string& mjcf_path, const TerrainSpec& terrain, const ObjectSpec& object,
                     const RobotParams& params, const SimSettings& settings)
    : MujocoSim(mjcf_path, terrain, object, params, settings, {RobotPlacement{}}) {}

MujocoSim::MujocoSim(const std::string& mjcf_path, const TerrainSpec& terrain, const ObjectSpec& object,
                     const RobotParams& params, const SimSettings& settings, const std::vector<RobotPlacement>& robots)
    : impl_(std::make_unique<Impl>()) {
  if (!(settings.timestep > 0.0) || !std::isfinite(settings.timestep))
    throw std::runtime_error("MujocoSim: settings.timestep must be positive");
  if (!(settings.torque_limit > 0.0))
    throw std::runtime_error("MujocoSim: settings.torque_limit must be positive");
  if (robots.empty()) throw std::runtime_error("MujocoSim: the scene needs at least one robot");
  impl_->terrain = terrain;
  impl_->object = object;
  impl_->params = params;
  impl_->settings = settings;
  if (settings.latencySteps() < 1 ||
      std::abs(settings.latencySteps() * settings.timestep - settings.command_latency) > 1e-6 * settings.timestep)
    throw std::runtime_error("MujocoSim: settings.command_latency must be a positive multiple of the timestep");
  impl_->motor.emplace(settings.torque_limit, settings.motor);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotPlacement& pl = robots[i];
    if (pl.name.empty() || pl.name.find('/') != std::string::npos || pl.name.find('"') != std::string::npos)
      throw std::runtime_error("MujocoSim: robot name '" + pl.name + "' must be non-empty without '/' or '\"'");
    for (std::size_t j = 0; j < i; ++j)
      if (robots[j].name == pl.name) throw std::runtime_error("MujocoSim: robot name '" + pl.name + "' given twice");
    if (!std::isfinite(pl.x) || !std::isfinite(pl.y) || !std::isfinite(pl.yaw))
      throw std::runtime_error("MujocoSim: robot '" + pl.name + "' has a non-finite placement");
    RobotSlot r;
    r.placement = pl;
    r.prefix = robots.size() > 1 ? pl.name + "/" : "";
    // Each robot its own noise: the seed, then seed + 1, ... (the first robot's is the one-robot scene's).
    r.sensors.emplace(settings.noise, settings.sensor_noise, settings.seed + i, settings.timestep);
    impl_->robots.push_back(std::move(r));
  }
  impl_->events = object.events;
  std::stable_sort(impl_->events.begin(), impl_->events.end(),
                   [](const ObjectEvent& a, const ObjectEvent& b) { return a.t < b.t; });
  impl_->load(mjcf_path);
  impl_->findParts(mjcf_path);
  impl_->reset();
}

MujocoSim::~MujocoSim() = default;

void MujocoSim::reset() { impl_->reset(); }

int MujocoSim::robotCount() const { return static_cast<int>(impl_->robots.size()); }

const RobotPlacement& MujocoSim::placement(int robot) const { return impl_->robot(robot).placement; }

const std::string& MujocoSim::namePrefix(int robot) const { return impl_->robot(robot).prefix; }

LowState MujocoSim::read(int robot) const { return impl_->robot(robot).measured; }

void MujocoSim::write(int robot, const LowCmd& cmd) { impl_->robot(robot).cmd = cmd; }

void MujocoSim::step() { impl_->step(); }

double MujocoSim::time() const { return impl_->d->time; }

const PerLeg<Vec3>& MujocoSim::footContactForces(int robot) const { return impl_->robot(robot).foot_contact_force; }

Vec3 MujocoSim::footSlipVelocity(int leg, int robot) const {
  if (leg < 0 || leg >= kNumLegs) throw std::runtime_error("MujocoSim: leg index " + std::to_string(leg) + " out of range");
  const Impl& s = *impl_;
  const int g = s.robot(robot).foot_geom[leg];
  mjtNum vel[6];  // angular, linear; world axes, at the geom's centre
  mj_objectVelocity(s.m, s.d, mjOBJ_GEOM, g, vel, 0);
  const Vec3 w(vel[0], vel[1], vel[2]);
  return Vec3(vel[3], vel[4], vel[5]) + w.cross(Vec3(0.0, 0.0, -s.m->geom_size[3 * g]));
}

GroundTruth MujocoSim::groundTruth(int robot) const {
  const Impl& s = *impl_;
  const RobotSlot& r = s.robot(robot);
  const mjData* d = s.d;
  GroundTruth gt;
  gt.pos = Vec3(d->qpos[r.trunk_qadr], d->qpos[r.trunk_qadr + 1], d->qpos[r.trunk_qadr + 2]);
  gt.quat = quatFromWxyz(d->qpos + r.trunk_qadr + 3);
  gt.vel = Vec3(d->qvel[r.trunk_dadr], d->qvel[r.trunk_dadr + 1], d->qvel[r.trunk_dadr + 2]);
  gt.omega_body = Vec3(d->qvel[r.trunk_dadr + 3], d->qvel[r.trunk_dadr + 4], d->qvel[r.trunk_dadr + 5]);
  if (s.object.enabled) {
    gt.has_object = true;
    gt.object_pos = Vec3(d->qpos[s.object_qadr], d->qpos[s.object_qadr + 1], d->qpos[s.object_qadr + 2]);
    gt.object_quat = quatFromWxyz(d->qpos + s.object_qadr + 3);
    gt.object_vel = Vec3(d->qvel[s.object_dadr], d->qvel[s.object_dadr + 1], d->qvel[s.object_dadr + 2]);
    gt.object_contact = s.trunkTouchesObject(r);
    gt.has_push_force = true;
    gt.object_push_force = r.object_push_force;
  }
  const PerLeg<double> normal = s.contactNormalForces(r);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (normal[leg] <= 0.0) continue;
    const Vec3 v = footSlipVelocity(leg, robot);
    gt.foot_slip_speed[leg] = std::hypot(v.x(), v.y());
  }
  return gt;
}

double MujocoSim::totalRobotMass(int robot) const {
  const Impl& s = *impl_;
  const int root = s.m->body_rootid[s.robot(robot).trunk_body];
  double sum = 0.0;
  for (int b = 1; b < s.m->nbody; ++b)
    if (s.m->body_rootid[b] == root) sum += s.m->body_mass[b];
  return sum;
}

const TerrainSpec& MujocoSim::terrain() const { return impl_->terrain; }

double MujocoSim::objectMass() const {
  return impl_->object.enabled ? impl_->m->body_mass[impl_->object_body] : 0.0;
}

std::vector<double> MujocoSim::footContactFrictions(int leg, int robot) const {
  if (leg < 0 || leg >= kNumLegs) throw std::runtime_error("MujocoSim: leg index " + std::to_string(leg) + " out of range");
  std::vector<double> out;
  const mjData* d = impl_->d;
  const int foot = impl_->robot(robot).foot_geom[leg];
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 == foot || con.geom2 == foot) out.push_back(con.friction[0]);
  }
  return out;
}

std::vector<double> MujocoSim::objectGroundFrictions() const {
  std::vector<double> out;
  const Impl& s = *impl_;
  if (!s.object.enabled) return out;
  for (int c = 0; c < s.d->ncon; ++c) {
    const mjContact& con = s.d->contact[c];
    const int other = con.geom1 == s.object_geom ? con.geom2 : con.geom2 == s.object_geom ? con.geom1 : -1;
    // Only contacts in the solver (not those merely within the object's detection margin).
    if (other >= 0 && s.m->geom_bodyid[other] == 0 && con.exclude == 0) out.push_back(con.friction[0]);
  }
  return out;
}

long MujocoSim::stepCount() const { return impl_->steps; }

const SensorModel& MujocoSim::sensorModel(int robot) const { return *impl_->robot(robot).sensors; }

void MujocoSim::applyObjectForce(const Vec3& force) {
  impl_->object_force = force;
  impl_->applyObjectForce();
}

}  // namespace adaptive_locomanip
