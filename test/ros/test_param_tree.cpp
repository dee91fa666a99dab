// The parameter server's trees as the core's loaders see them (ParamTree.h): no master needed. A tree as
// rosparam would upload config/controller.yaml and config/a1.yaml gives the very settings the files give;
// a bad param is refused by the core naming it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/ros/GraphConfig.h"
#include "adaptive_locomanip/ros/ParamTree.h"

using namespace adaptive_locomanip;
using namespace adaptive_locomanip::ros_nodes;
using XmlRpc::XmlRpcValue;

namespace {

// What rosparam (PyYAML) uploads for a YAML tree: ints, floats, bools and strings by their YAML 1.1 form.
XmlRpcValue fromYaml(const YAML::Node& n) {
  XmlRpcValue v;
  if (n.IsMap()) {
    v.begin();  // makes it a struct even when empty
    for (const auto& kv : n) v[kv.first.as<std::string>()] = fromYaml(kv.second);
    return v;
  }
  if (n.IsSequence()) {
    v.setSize(static_cast<int>(n.size()));
    for (std::size_t i = 0; i < n.size(); ++i) v[static_cast<int>(i)] = fromYaml(n[i]);
    return v;
  }
  const std::string s = n.Scalar();
  if (s == "true" || s == "false") return XmlRpcValue(s == "true");
  if (s.find_first_not_of("-0123456789") == std::string::npos) return XmlRpcValue(n.as<int>());
  try {
    return XmlRpcValue(n.as<double>());
  } catch (const YAML::Exception&) {
    return XmlRpcValue(s);
  }
}

XmlRpcValue controllerTree() { return fromYaml(yaml::loadFile(test::sourcePath("config/controller.yaml"))); }

std::string fieldOf(const XmlRpcValue& tree) {
  try {
    loadControllerSettings(toYaml(tree, "/controller"), "/controller", YAML::Node(), "trot", "adaptive");
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "";
}

}  // namespace

TEST(ParamTree, ScalarsReadBackToTheSameValue) {
  EXPECT_EQ(toYaml(XmlRpcValue(true), "b").as<bool>(), true);
  EXPECT_EQ(toYaml(XmlRpcValue(false), "b").Scalar(), "false");
  EXPECT_EQ(toYaml(XmlRpcValue(-42), "i").as<int>(), -42);
  EXPECT_EQ(toYaml(XmlRpcValue(0.1), "d").as<double>(), 0.1);      // exact: 17 digits
  EXPECT_EQ(toYaml(XmlRpcValue(1.0e-5), "d").as<double>(), 1.0e-5);
  EXPECT_EQ(toYaml(XmlRpcValue(std::string("trot")), "s").Scalar(), "trot");
  EXPECT_EQ(toYaml(XmlRpcValue(std::numeric_limits<double>::quiet_NaN()), "d").Scalar(), ".nan");
  EXPECT_EQ(toYaml(XmlRpcValue(-std::numeric_limits<double>::infinity()), "d").Scalar(), "-.inf");
}

TEST(ParamTree, NestedTreesBecomeMappingsAndSequences) {
  XmlRpcValue v;
  v["a"]["b"] = 2.5;
  v["list"].setSize(2);
  v["list"][0] = 1;
  v["list"][1] = std::string("x");
  const YAML::Node n = toYaml(v, "/root");
  ASSERT_TRUE(n.IsMap());
  EXPECT_EQ(n["a"]["b"].as<double>(), 2.5);
  ASSERT_TRUE(n["list"].IsSequence());
  EXPECT_EQ(n["list"][0].as<int>(), 1);
  EXPECT_EQ(n["list"][1].Scalar(), "x");
}

TEST(ParamTree, AValueNoConfigHasIsRefusedNamingTheParam) {
  XmlRpcValue v;
  char bytes[2] = {'a', 'b'};
  v["bytes"] = XmlRpcValue(static_cast<void*>(bytes), 2);  // base64
  try {
    toYaml(v, "/controller");
    ADD_FAILURE() << "converted a base64 value";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("/controller/bytes"), std::string::npos) << e.what();
  }
}

// The controller's settings from the tree equal those from the file, key by key where it matters.
TEST(ParamTree, ControllerTreeGivesTheFileSettings) {
  const ControllerSettings file =
      loadControllerSettings(test::sourcePath("config/controller.yaml"), YAML::Node(), "trot", "adaptive");
  const ControllerSettings tree =
      loadControllerSettings(toYaml(controllerTree(), "/controller"), "/controller", YAML::Node(), "trot", "adaptive");
  EXPECT_EQ(tree.dt, file.dt);
  EXPECT_EQ(tree.mpc_period, file.mpc_period);
  EXPECT_EQ(tree.mpc.horizon, file.mpc.horizon);
  EXPECT_EQ(tree.mpc.Q, file.mpc.Q);
  EXPECT_EQ(tree.mpc.R, file.mpc.R);
  EXPECT_EQ(tree.qp.linear_solver, file.qp.linear_solver);
  EXPECT_EQ(tree.qp.tol, file.qp.tol);
  EXPECT_EQ(tree.adaptive.lambda, file.adaptive.lambda);
  EXPECT_EQ(tree.adaptive.K_D, file.adaptive.K_D);
  EXPECT_EQ(tree.adaptive.Gamma_f, file.adaptive.Gamma_f);
  EXPECT_EQ(tree.adaptive.boundary_layer, file.adaptive.boundary_layer);
  EXPECT_EQ(tree.adaptive.active_axes, file.adaptive.active_axes);
  EXPECT_EQ(tree.adaptive.heading_steer_gain, file.adaptive.heading_steer_gain);
  EXPECT_EQ(tree.adaptive.steer_min_push_force, file.adaptive.steer_min_push_force);
  EXPECT_EQ(tree.adaptive.steer_release_push_force, file.adaptive.steer_release_push_force);
  EXPECT_EQ(tree.adaptive.steer_min_learnt_force, file.adaptive.steer_min_learnt_force);
  EXPECT_EQ(tree.adaptive.steer_release_learnt_force, file.adaptive.steer_release_learnt_force);
  EXPECT_EQ(tree.adaptive.steer_force_time_constant, file.adaptive.steer_force_time_constant);
  EXPECT_EQ(tree.traction.bias_time, file.traction.bias_time);
  EXPECT_EQ(tree.adaptive_enabled, file.adaptive_enabled);
  EXPECT_EQ(tree.safety.max_abs_vx, file.safety.max_abs_vx);
  EXPECT_EQ(tree.gait.period, file.gait.period);
  EXPECT_EQ(tree.swing.kp, file.swing.kp);
  EXPECT_EQ(tree.estimator.process_noise_vel, file.estimator.process_noise_vel);
}

TEST(ParamTree, RobotTreeGivesTheFileParams) {
  const RobotParams file = RobotParams::load(test::sourcePath("config/a1.yaml"));
  YAML::Node root;
  root["a1"] = toYaml(fromYaml(yaml::loadFile(test::sourcePath("config/a1.yaml"))["a1"]), "/a1");
  const RobotParams tree = RobotParams::load(root);
  EXPECT_EQ(tree.totalMass(), file.totalMass());
  EXPECT_EQ(tree.trunk.mass, file.trunk.mass);
  EXPECT_EQ(tree.stand_pose, file.stand_pose);
  EXPECT_EQ(tree.torque_limit, file.torque_limit);
  EXPECT_EQ(tree.foot_radius, file.foot_radius);
}

// `rosparam set controller/adaptive/K_D -1` (or a string, or an int where a double is wanted) reaches the
// core's loader, which refuses or accepts it as it would in the file.
TEST(ParamTree, ABadParamIsRefusedByTheCoreNamingIt) {
  XmlRpcValue t = controllerTree();
  t["adaptive"]["K_D"] = -1.0;
  EXPECT_EQ(fieldOf(t), "adaptive.K_D");
  t = controllerTree();
  t["adaptive"]["lambda"] = std::string("fast");
  EXPECT_EQ(fieldOf(t), "adaptive.lambda");
  t = controllerTree();
  t["mpc"]["R"] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fieldOf(t), "mpc.R");
  t = controllerTree();
  t["adaptive"]["K_D"] = 150;  // an int: rosparam set controller/adaptive/K_D 150
  EXPECT_EQ(fieldOf(t), "");
  EXPECT_EQ(loadControllerSettings(toYaml(t, "/controller"), "/controller", YAML::Node(), "trot", "adaptive").adaptive.K_D,
            150.0);
  // An override of a key the tree does not have names the tree it is not in.
  YAML::Node overrides;
  overrides["adaptive"]["K_P"] = 1.0;
  try {
    loadControllerSettings(toYaml(controllerTree(), "/controller"), "/controller", overrides, "trot", "adaptive");
    ADD_FAILURE() << "accepted an unknown override";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "controller.adaptive.K_P: unknown key (not in /controller)");
  }
}
