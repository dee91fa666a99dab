#include "adaptive_locomanip/sim/MujocoSim.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <array>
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
#include "adaptive_locomanip/sim/MotorModel.h"

namespace adaptive_locomanip {

namespace {

// Friction patches are thin boxes whose top face is this far above z = 0: a foot on a patch then
// touches the patch and stays clear of the ground plane below it (MuJoCo would otherwise create
// contacts with both and mix their frictions by the geom priority rule, not by location).
constexpr double kPatchStep = 0.0005;
constexpr double kPatchHalfThickness = 0.005;
// Terrain contacts (they win foot-terrain pairs by priority) are stiffer than MuJoCo's default solref
// (0.02 s time constant): with the default a standing foot sinks 0.4-0.6 mm, more than the patch step,
// and would touch the ground plane under a patch too. At 5 ms (5 physics steps, within MuJoCo's 2-step
// stability bound) it sinks about 16 times less, and hard floors are closer to that anyway.
constexpr const char* kTerrainSolref = "0.005 1";
constexpr double kRemoveSideDistance = 10.0;  // m, where Remove puts the object, beside the robot
constexpr int kGroundPriority = 1;
constexpr int kObjectPriority = 2;  // object friction wins against ground, patches, slope and robot
// An object without its own friction: the terrain geom under it wins (its friction and stiffness), so a
// patch changes the object's sliding friction where it lies. Against the robot's geoms (priority 0 too)
// MuJoCo mixes by taking the larger friction.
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

// Rotation of a body resting on the ground with heading `yaw`, tilted onto the slope at x.
Mat3 restingRotation(const TerrainSpec& t, double x, double y, double yaw) {
  const double a = t.slopeAngleAt(x, y);
  return Eigen::AngleAxisd(-a, Vec3::UnitY()).toRotationMatrix() * rotationZ(yaw);
}

Quat quatFromWxyz(const mjtNum* q) { return Quat(q[0], q[1], q[2], q[3]).normalized(); }

}  // namespace

struct MujocoSim::Impl {
  TerrainSpec terrain;
  ObjectSpec object;
  RobotParams params;
  SimSettings settings;
  std::vector<ObjectEvent> events;  // time-sorted copy
  std::size_t next_event = 0;

  mjModel* m = nullptr;
  mjData* d = nullptr;

  int trunk_body = -1;
  int trunk_qadr = -1, trunk_dadr = -1;
  int object_body = -1;
  int object_geom = -1;
  int object_qadr = -1, object_dadr = -1;
  double object_mass0 = 0.0;
  std::array<double, 3> object_inertia0{};

  std::array<int, kNumJoints> qadr{}, dadr{}, actuator{};  // actuator -1: torque through qfrc_applied
  PerLeg<int> foot_geom{};
  int accel_adr = -1, gyro_adr = -1, quat_adr = -1;  // sensordata addresses
  Quat imu_in_trunk = Quat::Identity();               // the imu site's orientation in the trunk frame

  std::optional<MotorModel> motor;
  std::optional<SensorModel> sensors;
  LowCmd cmd;                    // the latest write()
  std::deque<LowCmd> in_flight;  // latencySteps() commands on their way to the motors, oldest first
  Vec12 tau_applied = Vec12::Zero();
  Vec3 accel_body = Vec3::Zero();     // specific force over the last step, trunk axes
  PerLeg<double> foot_force{};        // contact normal forces over the last step
  LowState measured;                  // what read() returns
  Vec3 object_force = Vec3::Zero();
  long steps = 0;

  ~Impl() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }

  double groundHeight(double x, double y) const {
    double h = terrain.heightAt(x, y);
    for (const auto& p : terrain.patches)
      if (x >= p.x_min && x <= p.x_max && y >= p.y_min && y <= p.y_max) h = std::max(h, kPatchStep);
    return h;
  }

  std::string sceneBlock(const std::string& robotText) const {
    std::ostringstream s;
    const int nconmax = std::max(kMinNconmax, maxIntAttribute(robotText, "size", "nconmax"));
    const int njmax = std::max(kMinNjmax, maxIntAttribute(robotText, "size", "njmax"));
    s << "\n  <!-- scene added by MujocoSim -->\n";
    s << "  <size nconmax=\"" << nconmax << "\" njmax=\"" << njmax << "\"/>\n";
    s << "  <worldbody>\n";
    s << "    <light name=\"scene_light\" pos=\"0 0 4\" dir=\"0 0 -1\" directional=\"true\"/>\n";
    const auto fr = [](double mu) { return num(mu) + " 0.005 0.0001"; };
    s << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 0.05\" friction=\"" << fr(terrain.friction)
      << "\" priority=\"" << kGroundPriority << "\" condim=\"3\" solref=\"" << kTerrainSolref << "\"/>\n";
    for (std::size_t i = 0; i < terrain.patches.size(); ++i) {
      const auto& p = terrain.patches[i];
      if (!(p.x_max > p.x_min) || !(p.y_max > p.y_min))
        throw std::runtime_error("MujocoSim: friction patch " + std::to_string(i) + " has an empty area");
      s << "    <geom name=\"patch_" << i << "\" type=\"box\" pos=\""
        << vec3(0.5 * (p.x_min + p.x_max), 0.5 * (p.y_min + p.y_max), kPatchStep - kPatchHalfThickness)
        << "\" size=\"" << vec3(0.5 * (p.x_max - p.x_min), 0.5 * (p.y_max - p.y_min), kPatchHalfThickness)
        << "\" friction=\"" << fr(p.friction) << "\" priority=\"" << kGroundPriority
        << "\" condim=\"3\" solref=\"" << kTerrainSolref << "\" rgba=\"0.8 0.5 0.2 1\"/>\n";
    }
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
    if (!hasImuSite(robotText)) return s.str();  // no trunk to put it on: findParts says so
    s << "  <sensor>\n";
    s << "    <accelerometer name=\"" << kAccelSensor << "\" site=\"" << kImuSite << "\"/>\n";
    s << "    <gyro name=\"" << kGyroSensor << "\" site=\"" << kImuSite << "\"/>\n";
    s << "    <framequat name=\"" << kQuatSensor << "\" objtype=\"site\" objname=\"" << kImuSite << "\"/>\n";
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
    const auto close = text.rfind("</mujoco>");
    if (close == std::string::npos) throw std::runtime_error("MujocoSim: " + mjcfPath + " has no </mujoco>");
    text.insert(close, sceneBlock(text));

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

  void findParts(const std::string& mjcfPath) {
    const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
    const int slope = mj_name2id(m, mjOBJ_GEOM, "slope");
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_type[g] == mjGEOM_PLANE && g != ground && g != slope) {
        m->geom_contype[g] = 0;  // the robot file's own floor: ours is the only ground
        m->geom_conaffinity[g] = 0;
      }
    }
    trunk_body = mj_name2id(m, mjOBJ_BODY, "trunk");
    if (trunk_body < 0) throw std::runtime_error("MujocoSim: " + mjcfPath + " has no body 'trunk'");
    const int tj = m->body_jntadr[trunk_body];
    if (m->body_jntnum[trunk_body] < 1 || m->jnt_type[tj] != mjJNT_FREE)
      throw std::runtime_error("MujocoSim: body 'trunk' in " + mjcfPath + " has no free joint");
    trunk_qadr = m->jnt_qposadr[tj];
    trunk_dadr = m->jnt_dofadr[tj];

    const char* jointNames[kJointsPerLeg] = {"hip", "thigh", "calf"};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (int k = 0; k < kJointsPerLeg; ++k) {
        const int i = kJointsPerLeg * leg + k;
        const std::string name = std::string(legName(leg)) + "_" + jointNames[k] + "_joint";
        const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
        if (j < 0) throw std::runtime_error("MujocoSim: " + mjcfPath + " has no joint '" + name + "'");
        if (m->jnt_type[j] != mjJNT_HINGE)
          throw std::runtime_error("MujocoSim: joint '" + name + "' in " + mjcfPath + " is not a hinge");
        qadr[i] = m->jnt_qposadr[j];
        dadr[i] = m->jnt_dofadr[j];
        actuator[i] = bindActuator(j);
      }
      const std::string calf = std::string(legName(leg)) + "_calf";
      const int cb = mj_name2id(m, mjOBJ_BODY, calf.c_str());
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
      foot_geom[leg] = best;
    }
    const int site = mj_name2id(m, mjOBJ_SITE, kImuSite);
    if (site < 0 || m->site_bodyid[site] != trunk_body)
      throw std::runtime_error("MujocoSim: site 'imu' in " + mjcfPath + " is not on body 'trunk'");
    imu_in_trunk = quatFromWxyz(m->site_quat + 4 * site);
    accel_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, kAccelSensor)];
    gyro_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, kGyroSensor)];
    quat_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, kQuatSensor)];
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
  // welded to the trunk (the trunk box, the head: every body rigidly attached to it, not the legs).
  bool trunkTouchesObject() const {
    const int trunk_weld = m->body_weldid[trunk_body];
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      const int other = con.geom1 == object_geom ? con.geom2 : con.geom2 == object_geom ? con.geom1 : -1;
      if (other >= 0 && m->body_weldid[m->geom_bodyid[other]] == trunk_weld) return true;
    }
    return false;
  }

  Mat3 trunkRotation() const { return quatFromWxyz(d->qpos + trunk_qadr + 3).toRotationMatrix(); }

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

  void applyEvent(const ObjectEvent& e) {
    if (!object.enabled) return;
    const Vec3 pos(d->qpos[trunk_qadr], d->qpos[trunk_qadr + 1], d->qpos[trunk_qadr + 2]);
    const double yaw = rpyFromRotation(trunkRotation()).z();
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
    tau_applied.setZero();
    cmd = LowCmd{};
    in_flight.assign(settings.latencySteps(), LowCmd{});
    mjtNum* base = d->qpos + trunk_qadr;
    base[0] = 0.0;
    base[1] = 0.0;
    base[2] = 0.0;
    base[3] = 1.0;
    base[4] = base[5] = base[6] = 0.0;
    for (int i = 0; i < kNumJoints; ++i) d->qpos[qadr[i]] = params.stand_pose[i % kJointsPerLeg];
    if (settings.initial_height > 0.0) {
      base[2] = groundHeight(0.0, 0.0) + settings.initial_height;
    } else {
      mj_kinematics(m, d);
      double lift = -std::numeric_limits<double>::infinity();
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const int g = foot_geom[leg];
        const mjtNum* p = d->geom_xpos + 3 * g;
        lift = std::max(lift, groundHeight(p[0], p[1]) + m->geom_size[3 * g] - p[2]);
      }
      base[2] = lift;
    }
    if (object.enabled) placeObject(object.x, object.y, 0.0);
    applyObjectForce();
    mj_forward(m, d);
    accel_body = trunkRotation().transpose() * -Vec3(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
    foot_force = contactNormalForces();
    sensors->reset();
    measured = sensors->measure(idealState());
  }

  PerLeg<double> contactNormalForces() const {
    PerLeg<double> out{};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (int c = 0; c < d->ncon; ++c) {
        const mjContact& con = d->contact[c];
        if (con.geom1 != foot_geom[leg] && con.geom2 != foot_geom[leg]) continue;
        mjtNum f[6];
        mj_contactForce(m, d, c, f);
        out[leg] += f[0];
      }
    }
    return out;
  }

  Vec3 sensorVec3(int adr) const { return Vec3(d->sensordata[adr], d->sensordata[adr + 1], d->sensordata[adr + 2]); }

  // The exact LowState: sensors in trunk axes, true joints, the torque the motors applied.
  LowState idealState() const {
    LowState st;
    st.time = d->time;
    st.imu_quat = (quatFromWxyz(d->sensordata + quat_adr) * imu_in_trunk.conjugate()).normalized();
    st.gyro = imu_in_trunk * sensorVec3(gyro_adr);
    st.accel = accel_body;
    for (int i = 0; i < kNumJoints; ++i) {
      st.q[i] = d->qpos[qadr[i]];
      st.dq[i] = d->qvel[dadr[i]];
    }
    st.tau = tau_applied;
    st.foot_force = foot_force;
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

  void step() {
    const double dt = m->opt.timestep;
    const double tOld = d->time;
    const double tNew = tOld + dt;
    bool changed = false;
    while (next_event < events.size() && events[next_event].t <= tNew + 1e-9) {
      applyEvent(events[next_event++]);
      changed = true;
    }
    if (changed) mj_step1(m, d);  // an event moved the object or changed its mass: redo positions

    in_flight.push_back(cmd);
    const LowCmd due = in_flight.front();
    in_flight.pop_front();
    for (int i = 0; i < kNumJoints; ++i) {
      const MotorCmd& c = due.motor[i];
      const double q = d->qpos[qadr[i]], dq = d->qvel[dadr[i]];
      const double tc = motor->clamp(c.kp * (c.q - q) + c.kd * (c.dq - dq) + c.tau, dq);
      tau_applied[i] = tc;
      if (actuator[i] >= 0) {
        d->ctrl[actuator[i]] = tc;
        d->qfrc_applied[dadr[i]] = 0.0;
      } else {
        d->qfrc_applied[dadr[i]] = tc;
      }
    }
    applyObjectForce();

    mj_step2(m, d);
    ++steps;
    checkDiverged(tOld);
    // mj_step2 computed accelerations, contact forces and the accelerometer for the state before
    // integration: the step just taken. Kept before mj_step1 replaces the contacts.
    accel_body = imu_in_trunk * sensorVec3(accel_adr);
    foot_force = contactNormalForces();
    mj_step1(m, d);
    checkDiverged(tNew);
    measured = sensors->measure(idealState());
  }
};

MujocoSim::MujocoSim(const std::string& mjcf_path, const TerrainSpec& terrain, const ObjectSpec& object,
                     const RobotParams& params, const SimSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  if (!(settings.timestep > 0.0) || !std::isfinite(settings.timestep))
    throw std::runtime_error("MujocoSim: settings.timestep must be positive");
  if (!(settings.torque_limit > 0.0))
    throw std::runtime_error("MujocoSim: settings.torque_limit must be positive");
  impl_->terrain = terrain;
  impl_->object = object;
  impl_->params = params;
  impl_->settings = settings;
  if (settings.latencySteps() < 1 ||
      std::abs(settings.latencySteps() * settings.timestep - settings.command_latency) > 1e-6 * settings.timestep)
    throw std::runtime_error("MujocoSim: settings.command_latency must be a positive multiple of the timestep");
  impl_->motor.emplace(settings.torque_limit, settings.motor);
  impl_->sensors.emplace(settings.noise, settings.sensor_noise, settings.seed, settings.timestep);
  impl_->events = object.events;
  std::stable_sort(impl_->events.begin(), impl_->events.end(),
                   [](const ObjectEvent& a, const ObjectEvent& b) { return a.t < b.t; });
  impl_->load(mjcf_path);
  impl_->findParts(mjcf_path);
  impl_->reset();
}

MujocoSim::~MujocoSim() = default;

void MujocoSim::reset() { impl_->reset(); }

LowState MujocoSim::read() const { return impl_->measured; }

void MujocoSim::write(const LowCmd& cmd) { impl_->cmd = cmd; }

void MujocoSim::step() { impl_->step(); }

double MujocoSim::time() const { return impl_->d->time; }

GroundTruth MujocoSim::groundTruth() const {
  const Impl& s = *impl_;
  const mjData* d = s.d;
  GroundTruth gt;
  gt.pos = Vec3(d->qpos[s.trunk_qadr], d->qpos[s.trunk_qadr + 1], d->qpos[s.trunk_qadr + 2]);
  gt.quat = quatFromWxyz(d->qpos + s.trunk_qadr + 3);
  gt.vel = Vec3(d->qvel[s.trunk_dadr], d->qvel[s.trunk_dadr + 1], d->qvel[s.trunk_dadr + 2]);
  gt.omega_body = Vec3(d->qvel[s.trunk_dadr + 3], d->qvel[s.trunk_dadr + 4], d->qvel[s.trunk_dadr + 5]);
  if (s.object.enabled) {
    gt.has_object = true;
    gt.object_pos = Vec3(d->qpos[s.object_qadr], d->qpos[s.object_qadr + 1], d->qpos[s.object_qadr + 2]);
    gt.object_quat = quatFromWxyz(d->qpos + s.object_qadr + 3);
    gt.object_vel = Vec3(d->qvel[s.object_dadr], d->qvel[s.object_dadr + 1], d->qvel[s.object_dadr + 2]);
    gt.object_contact = s.trunkTouchesObject();
  }
  const PerLeg<double> normal = s.contactNormalForces();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (normal[leg] <= 0.0) continue;
    const int g = s.foot_geom[leg];
    mjtNum vel[6];  // angular, linear; world axes, at the geom's centre
    mj_objectVelocity(s.m, d, mjOBJ_GEOM, g, vel, 0);
    const Vec3 w(vel[0], vel[1], vel[2]);
    const Vec3 v = Vec3(vel[3], vel[4], vel[5]) + w.cross(Vec3(0.0, 0.0, -s.m->geom_size[3 * g]));
    gt.foot_slip_speed[leg] = std::hypot(v.x(), v.y());
  }
  return gt;
}

double MujocoSim::totalRobotMass() const {
  double sum = 0.0;
  for (int b = 1; b < impl_->m->nbody; ++b)
    if (b != impl_->object_body) sum += impl_->m->body_mass[b];
  return sum;
}

const TerrainSpec& MujocoSim::terrain() const { return impl_->terrain; }

double MujocoSim::objectMass() const {
  return impl_->object.enabled ? impl_->m->body_mass[impl_->object_body] : 0.0;
}

std::vector<double> MujocoSim::footContactFrictions(int leg) const {
  if (leg < 0 || leg >= kNumLegs) throw std::runtime_error("MujocoSim: leg index " + std::to_string(leg) + " out of range");
  std::vector<double> out;
  const mjData* d = impl_->d;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 == impl_->foot_geom[leg] || con.geom2 == impl_->foot_geom[leg]) out.push_back(con.friction[0]);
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

const SensorModel& MujocoSim::sensorModel() const { return *impl_->sensors; }

void MujocoSim::applyObjectForce(const Vec3& force) {
  impl_->object_force = force;
  impl_->applyObjectForce();
}

}  // namespace adaptive_locomanip
