#include "adaptive_locomanip/common/YamlLoad.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace adaptive_locomanip {
namespace yaml {

namespace {
// yaml-cpp keeps duplicate mapping keys and `node[key]` returns the first: a second value written
// further down a file would be silently ignored. Walk the whole tree and refuse them.
void checkNoDuplicateKeys(const YAML::Node& node, const std::string& prefix) {
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<complex key>");
      const std::string name = join(prefix, key);
      if (!seen.insert(key).second) {
        throw ConfigError(name, "duplicate key (again at line " + std::to_string(kv.first.Mark().line + 1) + ")");
      }
      checkNoDuplicateKeys(kv.second, name);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      checkNoDuplicateKeys(node[i], (prefix.empty() ? std::string("<root>") : prefix) + "[" + std::to_string(i) + "]");
    }
  }
}
}  // namespace

YAML::Node loadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "cannot open file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    std::ostringstream os;
    os << "malformed YAML at line " << (e.mark.line + 1) << ": " << e.msg;
    throw ConfigError(path, os.str());
  }
  checkNoDuplicateKeys(root, "");
  return root;
}

void checkKeys(const YAML::Node& node, const std::string& prefix, const std::set<std::string>& allowed) {
  if (!node || !node.IsMap()) throw ConfigError(prefix.empty() ? "<root>" : prefix, "expected a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) throw ConfigError(join(prefix, key), "unknown key");
  }
}

YAML::Node child(const YAML::Node& node, const std::string& prefix, const std::string& key) {
  if (!node || !node.IsMap()) throw ConfigError(prefix.empty() ? "<root>" : prefix, "expected a mapping");
  YAML::Node c = node[key];
  if (!c) throw ConfigError(join(prefix, key), "required key is missing");
  return c;
}

namespace {
double asDouble(const YAML::Node& n, const std::string& name) {
  if (!n.IsScalar()) throw ConfigError(name, "expected a number");
  const std::string s = n.Scalar();
  double v;
  if (s == ".nan" || s == ".NaN" || s == ".NAN" || s == "nan" || s == "NaN") {
    throw ConfigError(name, "is NaN");
  }
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(name, "expected a number, got '" + s + "'");
  }
  if (std::isnan(v)) throw ConfigError(name, "is NaN");
  if (!std::isfinite(v)) throw ConfigError(name, "is not finite");
  return v;
}
}  // namespace

double checkRange(double v, const std::string& name, double min, double max) {
  if (std::isnan(v)) throw ConfigError(name, "is NaN");
  if (!std::isfinite(v)) throw ConfigError(name, "is not finite");
  if (v < min || v > max) {
    std::ostringstream os;
    os << "value " << v << " out of range [" << min << ", " << max << "]";
    throw ConfigError(name, os.str());
  }
  return v;
}

double getDouble(const YAML::Node& node, const std::string& prefix, const std::string& key, double min,
                 double max) {
  const std::string name = join(prefix, key);
  return checkRange(asDouble(child(node, prefix, key), name), name, min, max);
}

double getDouble(const YAML::Node& node, const std::string& prefix, const std::string& key, double min,
                 double max, double fallback) {
  if (!node || !node[key]) return fallback;
  return getDouble(node, prefix, key, min, max);
}

int getInt(const YAML::Node& node, const std::string& prefix, const std::string& key, int min, int max) {
  const std::string name = join(prefix, key);
  const double v = asDouble(child(node, prefix, key), name);
  if (v != std::floor(v)) throw ConfigError(name, "expected an integer");
  return static_cast<int>(checkRange(v, name, min, max));
}

bool getBool(const YAML::Node& node, const std::string& prefix, const std::string& key) {
  const std::string name = join(prefix, key);
  try {
    return child(node, prefix, key).as<bool>();
  } catch (const YAML::Exception&) {
    throw ConfigError(name, "expected true or false");
  }
}

bool getBool(const YAML::Node& node, const std::string& prefix, const std::string& key, bool fallback) {
  if (!node || !node[key]) return fallback;
  return getBool(node, prefix, key);
}

std::string getString(const YAML::Node& node, const std::string& prefix, const std::string& key) {
  YAML::Node c = child(node, prefix, key);
  if (!c.IsScalar()) throw ConfigError(join(prefix, key), "expected a string");
  return c.Scalar();
}

std::vector<double> getVector(const YAML::Node& node, const std::string& prefix, const std::string& key,
                              std::size_t size, double min, double max) {
  const std::string name = join(prefix, key);
  YAML::Node c = child(node, prefix, key);
  if (!c.IsSequence()) throw ConfigError(name, "expected a list");
  if (size != 0 && c.size() != size) {
    throw ConfigError(name, "expected " + std::to_string(size) + " values, got " + std::to_string(c.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::string item = name + "[" + std::to_string(i) + "]";
    out.push_back(checkRange(asDouble(c[i], item), item, min, max));
  }
  return out;
}

Vec3 getVec3(const YAML::Node& node, const std::string& prefix, const std::string& key, double min,
             double max) {
  const auto v = getVector(node, prefix, key, 3, min, max);
  return Vec3(v[0], v[1], v[2]);
}

}  // namespace yaml
}  // namespace adaptive_locomanip
