#include "adaptive_locomanip/ros/Conversions.h"

#include <stdexcept>

#include <boost/make_shared.hpp>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/JointNames.h"

namespace adaptive_locomanip {
namespace ros_nodes {

const std::vector<std::string>& jointNames() { return sdkJointNames(); }

geometry_msgs::Vector3 toVector3(const Vec3& v) {
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

geometry_msgs::Point toPoint(const Vec3& v) {
  geometry_msgs::Point m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

geometry_msgs::Quaternion toQuaternion(const Quat& q) {
  geometry_msgs::Quaternion m;
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  return m;
}

void toMsgs(const LowState& state, const Frames& frames, sensor_msgs::Imu* imu, sensor_msgs::JointState* joints,
            FootForces* feet) {
  imu->header.frame_id = frames.imu;
  imu->orientation = toQuaternion(state.imu_quat);
  imu->angular_velocity = toVector3(state.gyro);
  imu->linear_acceleration = toVector3(state.accel);
  joints->name = jointNames();
  joints->position.assign(state.q.data(), state.q.data() + kNumJoints);
  joints->velocity.assign(state.dq.data(), state.dq.data() + kNumJoints);
  joints->effort.assign(state.tau.data(), state.tau.data() + kNumJoints);
  for (int leg = 0; leg < kNumLegs; ++leg) feet->force[leg] = state.foot_force[leg];
}

namespace {

// For each SDK motor, its index in the message; one line naming what is wrong otherwise.
std::array<int, kNumJoints> jointIndices(const sensor_msgs::JointState& joints) {
  const std::size_t n = joints.name.size();
  if (joints.position.size() != n || joints.velocity.size() != n) {
    throw std::invalid_argument("joint_state: " + std::to_string(n) + " names but " +
                                std::to_string(joints.position.size()) + " positions and " +
                                std::to_string(joints.velocity.size()) + " velocities");
  }
  if (!joints.effort.empty() && joints.effort.size() != n) {
    throw std::invalid_argument("joint_state: " + std::to_string(n) + " names but " +
                                std::to_string(joints.effort.size()) + " efforts (0 or one per name)");
  }
  try {
    return jointIndicesByName(joints.name, "joint_state");
  } catch (const ConfigError& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace

void jointsFrom(const sensor_msgs::JointState& joints, LowState* s) {
  const std::array<int, kNumJoints> idx = jointIndices(joints);
  for (int i = 0; i < kNumJoints; ++i) {
    s->q[i] = joints.position[idx[i]];
    s->dq[i] = joints.velocity[idx[i]];
    s->tau[i] = joints.effort.empty() ? 0.0 : joints.effort[idx[i]];
  }
}

LowState lowStateFrom(const sensor_msgs::Imu& imu, const sensor_msgs::JointState& joints, const FootForces* feet) {
  LowState s;
  jointsFrom(joints, &s);
  s.time = imu.header.stamp.toSec();
  s.imu_quat = toEigen(imu.orientation);
  s.gyro = toEigen(imu.angular_velocity);
  s.accel = toEigen(imu.linear_acceleration);
  if (feet) {
    for (int leg = 0; leg < kNumLegs; ++leg) s.foot_force[leg] = feet->force[leg];
  }
  return s;
}

LowCmd fromMsg(const LowCmdStamped& msg) {
  LowCmd cmd;
  for (int i = 0; i < kNumJoints; ++i) {
    const MotorCommand& m = msg.motor[i];
    cmd.motor[i] = MotorCmd{m.q, m.dq, m.kp, m.kd, m.tau};
  }
  return cmd;
}

LowCmdStamped toMsg(const LowCmdStamped::_header_type& header, const LowCmd& cmd) {
  LowCmdStamped msg;
  msg.header = header;
  for (int i = 0; i < kNumJoints; ++i) {
    const MotorCmd& m = cmd.motor[i];
    msg.motor[i].q = m.q;
    msg.motor[i].dq = m.dq;
    msg.motor[i].kp = m.kp;
    msg.motor[i].kd = m.kd;
    msg.motor[i].tau = m.tau;
  }
  return msg;
}

VelocityCommand fromTwist(const geometry_msgs::Twist& twist) {
  return VelocityCommand{twist.linear.x, twist.linear.y, twist.angular.z};
}

geometry_msgs::Twist toTwist(const VelocityCommand& cmd) {
  geometry_msgs::Twist t;
  t.linear.x = cmd.vx;
  t.linear.y = cmd.vy;
  t.angular.z = cmd.yaw_rate;
  return t;
}

BodyEstimate toMsg(const EstimationOutput& est, const Frames& frames) {
  const BodyState& b = est.body;
  BodyEstimate m;
  m.header.frame_id = frames.odom;
  m.position = toPoint(b.pos);
  m.velocity = toVector3(b.vel);
  m.orientation = toQuaternion(b.quat);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.rotation[3 * r + c] = b.R(r, c);
  }
  m.rpy = toVector3(b.rpy);
  m.angular_velocity_world = toVector3(b.omega_world);
  m.angular_velocity_body = toVector3(b.omega_body);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    m.foot_position_world[leg] = toPoint(b.foot_pos_world[leg]);
    m.foot_position_body[leg] = toPoint(b.foot_pos_body[leg]);
    m.foot_velocity_body[leg] = toVector3(b.foot_vel_body[leg]);
    m.terrain_footholds[leg] = toPoint(est.terrain_footholds[leg]);
    m.liftoff[leg] = toPoint(est.liftoff[leg]);
  }
  m.fallen = est.fallen;
  m.weight = est.weight;
  return m;
}

EstimationOutput fromMsg(const BodyEstimate& m) {
  EstimationOutput est;
  BodyState& b = est.body;
  b.pos = toEigen(m.position);
  b.vel = toEigen(m.velocity);
  b.quat = toEigen(m.orientation);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) b.R(r, c) = m.rotation[3 * r + c];
  }
  b.rpy = toEigen(m.rpy);
  b.omega_world = toEigen(m.angular_velocity_world);
  b.omega_body = toEigen(m.angular_velocity_body);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    b.foot_pos_world[leg] = toEigen(m.foot_position_world[leg]);
    b.foot_pos_body[leg] = toEigen(m.foot_position_body[leg]);
    b.foot_vel_body[leg] = toEigen(m.foot_velocity_body[leg]);
    est.terrain_footholds[leg] = toEigen(m.terrain_footholds[leg]);
    est.liftoff[leg] = toEigen(m.liftoff[leg]);
  }
  est.fallen = m.fallen;
  est.weight = m.weight;
  return est;
}

void setTraction(const TractionEstimate& t, bool enabled, BodyEstimate* m) {
  m->traction_enabled = enabled;
  m->traction_mu = t.mu;
  m->traction_force_limit = t.force_limit;
  m->slip = t.slip;
  m->slip_drift = t.drift;
  m->slipping = t.slipping;
  m->slips = t.slips;
}

TractionEstimate tractionFrom(const BodyEstimate& m) {
  TractionEstimate t;
  t.mu = m.traction_mu;
  t.force_limit = m.traction_force_limit;
  t.slip = m.slip;
  t.drift = m.slip_drift;
  t.slipping = m.slipping;
  t.slips = m.slips;
  return t;
}

nav_msgs::Odometry toOdometry(const BodyState& body, const Frames& frames) {
  nav_msgs::Odometry o;
  o.header.frame_id = frames.odom;
  o.child_frame_id = frames.base;
  o.pose.pose.position = toPoint(body.pos);
  o.pose.pose.orientation = toQuaternion(body.quat);
  o.twist.twist.linear = toVector3(body.R.transpose() * body.vel);
  o.twist.twist.angular = toVector3(body.omega_body);
  return o;
}

GaitSchedule toMsg(const GaitOutput& g) {
  GaitSchedule m;
  m.tick = g.tick;
  m.t = g.t;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    m.contact[leg] = g.contact[leg];
    m.firm[leg] = g.firm[leg];
    m.stance_phase[leg] = g.stance_phase[leg];
    m.swing_phase[leg] = g.swing_phase[leg];
  }
  m.stance_duration = g.stance_duration;
  m.swing_duration = g.swing_duration;
  m.walking = g.walking;
  m.horizon = static_cast<int>(g.contact_table.size());
  m.horizon_dt = g.horizon_dt;
  m.contact_table.reserve(g.contact_table.size() * kNumLegs);
  for (const auto& row : g.contact_table) {
    for (int leg = 0; leg < kNumLegs; ++leg) m.contact_table.push_back(row[leg]);
  }
  return m;
}

GaitOutput fromMsg(const GaitSchedule& m) {
  if (m.horizon < 0 || m.contact_table.size() != static_cast<std::size_t>(m.horizon) * kNumLegs) {
    throw std::invalid_argument("gait_schedule: contact_table size is not horizon x 4");
  }
  GaitOutput g;
  g.tick = m.tick;
  g.t = m.t;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    g.contact[leg] = m.contact[leg];
    g.firm[leg] = m.firm[leg];
    g.stance_phase[leg] = m.stance_phase[leg];
    g.swing_phase[leg] = m.swing_phase[leg];
  }
  g.stance_duration = m.stance_duration;
  g.swing_duration = m.swing_duration;
  g.walking = m.walking;
  g.horizon_dt = m.horizon_dt;
  g.contact_table.resize(m.horizon);
  for (int k = 0; k < m.horizon; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) g.contact_table[k][leg] = m.contact_table[k * kNumLegs + leg];
  }
  return g;
}

DesiredState toMsg(const DesiredSample& d, const Frames& frames) {
  DesiredState m;
  m.header.frame_id = frames.odom;
  m.position = toPoint(d.position);
  m.yaw = d.yaw;
  m.velocity = toVector3(d.velocity);
  m.acceleration = toVector3(d.acceleration);
  m.yaw_rate = d.yaw_rate;
  m.heading_velocity = toVector3(d.heading_velocity);
  m.command.x = d.command.vx;
  m.command.y = d.command.vy;
  m.command.z = d.command.yaw_rate;
  return m;
}

DesiredSample fromMsg(const DesiredState& m) {
  DesiredSample d;
  d.position = toEigen(m.position);
  d.yaw = m.yaw;
  d.velocity = toEigen(m.velocity);
  d.acceleration = toEigen(m.acceleration);
  d.yaw_rate = m.yaw_rate;
  d.heading_velocity = toEigen(m.heading_velocity);
  d.command = VelocityCommand{m.command.x, m.command.y, m.command.z};
  return d;
}

AdaptiveStateStamped toMsg(const AdaptiveOutput& a, bool enabled) {
  AdaptiveStateStamped m;
  m.enabled = enabled;
  m.m_hat = a.state.m_hat;
  m.theta_hat = toVector3(a.state.theta_hat);
  m.s = toVector3(a.state.s);
  m.e = toVector3(a.state.e);
  m.F_b = toVector3(a.state.F_b);
  m.lyapunov = 0.5 * a.state.m_hat * a.state.s.squaredNorm();
  return m;
}

geometry_msgs::WrenchStamped toWrench(const AdaptiveOutput& a, const Frames& frames) {
  geometry_msgs::WrenchStamped w;
  w.header.frame_id = frames.odom;
  w.wrench.force = toVector3(a.F_b_world);
  return w;
}

GroundReactionForces toMsg(const MpcStageOutput& mpc, const Frames& frames) {
  GroundReactionForces m;
  m.header.frame_id = frames.odom;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    m.force[leg] = toVector3(mpc.force_world[leg]);
    m.contact[leg] = mpc.contact[leg];
  }
  m.status = static_cast<std::uint8_t>(mpc.status);
  m.fresh = mpc.fresh;
  m.safe_stand = mpc.safe_stand;
  m.solve_ms = mpc.solve_ms;
  m.iterations = mpc.iterations;
  return m;
}

MpcStageOutput fromMsg(const GroundReactionForces& m) {
  MpcStageOutput mpc;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    mpc.force_world[leg] = toEigen(m.force[leg]);
    mpc.contact[leg] = m.contact[leg];
  }
  mpc.status = static_cast<QpStatus>(m.status);
  mpc.fresh = m.fresh;
  mpc.safe_stand = m.safe_stand;
  mpc.solve_ms = m.solve_ms;
  mpc.iterations = m.iterations;
  return mpc;
}

MpcPlanStamped toMsg(const MpcPlan& plan, const Frames& frames) {
  MpcPlanStamped m;
  m.header.stamp = ros::Time(plan.t0);
  m.header.frame_id = frames.odom;
  m.dt = plan.dt;
  m.force.resize(plan.rows() * kNumLegs);
  m.contact.resize(plan.rows() * kNumLegs);
  for (int k = 0; k < plan.rows(); ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      m.force[k * kNumLegs + leg] = toVector3(plan.force_world[k][leg]);
      m.contact[k * kNumLegs + leg] = plan.contact[k][leg];
    }
  }
  m.status = static_cast<std::uint8_t>(plan.status);
  m.solve_ms = plan.solve_ms;
  m.iterations = plan.iterations;
  m.solves = plan.solves;
  m.failures = plan.failures;
  return m;
}

void fromMsg(const MpcPlanStamped& m, MpcPlan* plan) {
  if (m.force.size() != m.contact.size() || m.force.size() % kNumLegs != 0) {
    throw std::invalid_argument("MpcPlanStamped: force and contact must both have 4 entries per row");
  }
  const int rows = static_cast<int>(m.force.size() / kNumLegs);
  if (plan->rows() != rows) plan->resize(rows);
  plan->t0 = m.header.stamp.toSec();
  plan->dt = m.dt;
  for (int k = 0; k < rows; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      plan->force_world[k][leg] = toEigen(m.force[k * kNumLegs + leg]);
      plan->contact[k][leg] = m.contact[k * kNumLegs + leg];
    }
  }
  plan->status = static_cast<QpStatus>(m.status);
  plan->solve_ms = m.solve_ms;
  plan->iterations = m.iterations;
  plan->solves = m.solves;
  plan->failures = m.failures;
}

TruthMsgs toTruthMsgs(const GroundTruth& g, const ros::Time& stamp, const Frames& frames) {
  TruthMsgs t;
  t.odom = boost::make_shared<nav_msgs::Odometry>(toOdometry(g, frames));
  t.odom->header.stamp = stamp;
  t.object = boost::make_shared<geometry_msgs::PoseStamped>();
  t.object->header.stamp = stamp;
  t.object->header.frame_id = frames.odom;
  t.object->pose.position = toPoint(g.object_pos);
  t.object->pose.orientation = toQuaternion(g.object_quat);
  t.contact = boost::make_shared<ObjectContact>();
  t.contact->header.stamp = stamp;
  t.contact->head_contact = g.object_contact;
  return t;
}

nav_msgs::Odometry toOdometry(const GroundTruth& g, const Frames& frames) {
  nav_msgs::Odometry o;
  o.header.frame_id = frames.odom;
  o.child_frame_id = frames.base;
  o.pose.pose.position = toPoint(g.pos);
  o.pose.pose.orientation = toQuaternion(g.quat);
  o.twist.twist.linear = toVector3(g.quat.toRotationMatrix().transpose() * g.vel);
  o.twist.twist.angular = toVector3(g.omega_body);
  return o;
}

GroundTruth groundTruthFrom(const nav_msgs::Odometry& odom, const geometry_msgs::Pose* object) {
  GroundTruth g;
  g.pos = toEigen(odom.pose.pose.position);
  g.quat = toEigen(odom.pose.pose.orientation);
  g.vel = g.quat.toRotationMatrix() * toEigen(odom.twist.twist.linear);
  g.omega_body = toEigen(odom.twist.twist.angular);
  if (object) {
    g.has_object = true;
    g.object_pos = toEigen(object->position);
    g.object_quat = toEigen(object->orientation);
  }
  return g;
}

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
