#pragma once
// Strict YAML readers: a missing required key, a wrong type, a non-finite or out-of-range value throws
// ConfigError naming the full dotted key. Nothing keeps a default silently unless asked for one.
#include <yaml-cpp/yaml.h>

#include <limits>
#include <set>
#include <string>
#include <vector>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {
namespace yaml {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Loads a YAML file; throws ConfigError(path, reason) when it is unreadable or malformed.
YAML::Node loadFile(const std::string& path);

// Child node `key` of `node` (whose dotted name is `prefix`); throws when missing.
YAML::Node child(const YAML::Node& node, const std::string& prefix, const std::string& key);

double getDouble(const YAML::Node& node, const std::string& prefix, const std::string& key,
                 double min = -kInf, double max = kInf);
double getDouble(const YAML::Node& node, const std::string& prefix, const std::string& key,
                 double min, double max, double fallback);  // optional key
int getInt(const YAML::Node& node, const std::string& prefix, const std::string& key,
           int min = std::numeric_limits<int>::min(), int max = std::numeric_limits<int>::max());
bool getBool(const YAML::Node& node, const std::string& prefix, const std::string& key);
bool getBool(const YAML::Node& node, const std::string& prefix, const std::string& key, bool fallback);
std::string getString(const YAML::Node& node, const std::string& prefix, const std::string& key);
Vec3 getVec3(const YAML::Node& node, const std::string& prefix, const std::string& key,
             double min = -kInf, double max = kInf);
std::vector<double> getVector(const YAML::Node& node, const std::string& prefix, const std::string& key,
                              std::size_t size, double min = -kInf, double max = kInf);

// Throws ConfigError naming the first key of the mapping `node` (dotted name `prefix`, "" for the root)
// that is not in `allowed`, or `prefix` when `node` is not a mapping.
void checkKeys(const YAML::Node& node, const std::string& prefix, const std::set<std::string>& allowed);

// Checks a scalar that came from elsewhere (a ROS param, a message field).
double checkRange(double value, const std::string& name, double min, double max);

inline std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

}  // namespace yaml
}  // namespace adaptive_locomanip
