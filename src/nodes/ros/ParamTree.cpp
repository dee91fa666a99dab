#include "adaptive_locomanip/ros/ParamTree.h"

#include <cmath>
#include <cstdio>

#include "adaptive_locomanip/ros/GraphConfig.h"

namespace adaptive_locomanip {
namespace ros_nodes {

namespace {

// 17 significant digits: every double reads back to itself (max_digits10).
std::string doubleScalar(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0.0 ? ".inf" : "-.inf";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

}  // namespace

YAML::Node toYaml(const XmlRpc::XmlRpcValue& value, const std::string& name) {
  // XmlRpcValue's accessors are non-const (they convert types in place); a copy is cheap at start-up.
  XmlRpc::XmlRpcValue v = value;
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(v) ? "true" : "false");
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(std::to_string(static_cast<int>(v)));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return YAML::Node(doubleScalar(static_cast<double>(v)));
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i) seq.push_back(toYaml(v[i], name + "[" + std::to_string(i) + "]"));
      return seq;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto it = v.begin(); it != v.end(); ++it) map[it->first] = toYaml(it->second, name + "/" + it->first);
      return map;
    }
    default:
      throw ParamError("param " + name + ": not a bool, number, string, list or mapping");
  }
}

YAML::Node requireTree(const ros::NodeHandle& nh, const std::string& name) {
  const std::string full = nh.resolveName(name);
  XmlRpc::XmlRpcValue value;
  if (!nh.getParam(name, value)) throw ParamError("param " + full + ": missing");
  return toYaml(value, full);
}

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
