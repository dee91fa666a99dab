#pragma once
// Shared type aliases and plain data structs of the core library (ROS-free).
#include <Eigen/Dense>
#include <array>

namespace adaptive_locomanip {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

constexpr int kNumLegs = 4;
constexpr int kJointsPerLeg = 3;
constexpr int kNumJoints = kNumLegs * kJointsPerLeg;

// Leg order of unitree_legged_sdk: FR, FL, RR, RL. Motor index = 3*leg + {0 hip, 1 thigh, 2 calf}.
enum Leg : int { FR = 0, FL = 1, RR = 2, RL = 3 };
inline const char* legName(int leg) {
  static const char* names[kNumLegs] = {"FR", "FL", "RR", "RL"};
  return names[leg];
}
// +1 for front legs, -1 for rear legs.
inline double legSideX(int leg) { return (leg == FR || leg == FL) ? 1.0 : -1.0; }
// +1 for left legs, -1 for right legs.
inline double legSideY(int leg) { return (leg == FL || leg == RL) ? 1.0 : -1.0; }

template <typename T>
using PerLeg = std::array<T, kNumLegs>;

// One motor command in unitree_legged_sdk LowCmd semantics:
// tau = kp * (q - q_meas) + kd * (dq - dq_meas) + tau_ff, clamped to the torque limit.
struct MotorCmd {
  double q = 0.0;
  double dq = 0.0;
  double kp = 0.0;
  double kd = 0.0;
  double tau = 0.0;
};

struct LowCmd {
  std::array<MotorCmd, kNumJoints> motor{};
};

// The A1 low-level state, as the unitree_legged_sdk LowState carries it.
struct LowState {
  double time = 0.0;                 // s
  Quat imu_quat = Quat::Identity();  // trunk orientation, body -> world
  Vec3 gyro = Vec3::Zero();          // rad/s, body frame
  Vec3 accel = Vec3::Zero();         // m/s^2, body frame, specific force (reads +g up at rest)
  Vec12 q = Vec12::Zero();
  Vec12 dq = Vec12::Zero();
  Vec12 tau = Vec12::Zero();
  PerLeg<double> foot_force{};       // N, normal contact force magnitude per foot
};

// Simulator ground truth: for metrics and visualisation only, never for control.
struct GroundTruth {
  Vec3 pos = Vec3::Zero();           // trunk origin, world
  Quat quat = Quat::Identity();      // body -> world
  Vec3 vel = Vec3::Zero();           // trunk origin linear velocity, world
  Vec3 omega_body = Vec3::Zero();    // angular velocity, body frame
  bool has_object = false;
  Vec3 object_pos = Vec3::Zero();
  Quat object_quat = Quat::Identity();
  Vec3 object_vel = Vec3::Zero();
  bool object_contact = false;       // a geom rigidly attached to the trunk (the head) touches the object
  // The force this robot's geoms (head, trunk, legs) exert on the object over the last step, world, N
  // (the simulator's contact forces; has_push_force false where no simulator measured it, e.g. the graph).
  bool has_push_force = false;
  Vec3 object_push_force = Vec3::Zero();
  // Per foot touching the ground: the horizontal speed of its sphere's lowest point (a foot that rolls
  // without sliding has 0); -1 for a foot in the air. For judging slip estimates, never for control.
  PerLeg<double> foot_slip_speed{-1.0, -1.0, -1.0, -1.0};
};

// The estimated floating-base state used by all controllers.
struct BodyState {
  Vec3 pos = Vec3::Zero();           // world
  Vec3 vel = Vec3::Zero();           // world
  Quat quat = Quat::Identity();      // body -> world
  Mat3 R = Mat3::Identity();         // body -> world
  Vec3 rpy = Vec3::Zero();           // ZYX Euler angles [roll, pitch, yaw]
  Vec3 omega_world = Vec3::Zero();
  Vec3 omega_body = Vec3::Zero();
  PerLeg<Vec3> foot_pos_world{};     // foot sphere centres, world
  PerLeg<Vec3> foot_pos_body{};      // relative to trunk origin, body frame
  PerLeg<Vec3> foot_vel_body{};      // relative to trunk, body frame (J * dq)
};

// The user's command, in the body's heading (yaw) frame.
struct VelocityCommand {
  double vx = 0.0;
  double vy = 0.0;
  double yaw_rate = 0.0;
};

}  // namespace adaptive_locomanip
