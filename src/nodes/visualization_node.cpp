#include <cmath>
#include <cstdio>
#include <exception>

#include <geometry_msgs/TransformStamped.h>
#include <tf2/exceptions.h>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/ros/GraphConfig.h"
#include "adaptive_locomanip/ros/VisualizationNode.h"
#include "adaptive_locomanip/scenario/Scenario.h"
#include "adaptive_locomanip/scenario/ScenarioRunner.h"

namespace adaptive_locomanip {
namespace {

struct Rgba {
  float r, g, b, a;
};
// Colours (see docs/RVIZ.md): forces warm, paths cool/neutral, the object translucent so F_b shows inside it.
constexpr Rgba kGroundForceColour{0.90f, 0.15f, 0.15f, 1.0f};         // red
constexpr Rgba kManipulationForceColour{0.85f, 0.10f, 0.85f, 1.0f};   // magenta
constexpr Rgba kLabelColour{1.0f, 1.0f, 1.0f, 1.0f};                  // white
constexpr Rgba kObjectColour{0.80f, 0.55f, 0.25f, 0.45f};             // cardboard, translucent
constexpr Rgba kDesiredColour{1.0f, 0.85f, 0.0f, 1.0f};               // yellow
constexpr Rgba kEstimatedColour{0.10f, 0.60f, 1.0f, 1.0f};            // blue
constexpr Rgba kGroundTruthColour{0.10f, 0.85f, 0.25f, 1.0f};         // green

struct ArrowStyle {
  double shaft_diameter, head_diameter, head_length;  // m
};
constexpr ArrowStyle kGroundForceArrow{0.012, 0.03, 0.04};
constexpr ArrowStyle kManipulationForceArrow{0.025, 0.055, 0.06};  // thicker: it is seen through the box
constexpr double kMinArrowLength = 1e-3;       // m; shorter arrows are hidden (rviz draws them as a blob)
constexpr double kPathLineWidth = 0.012;       // m
// The desired path is dashed and wider: a well-tracked run lays the other two paths right on top of it.
constexpr double kDesiredPathLineWidth = 0.024;  // m
constexpr std::size_t kDashPoints = 3;         // path points per dash (and per gap)
constexpr double kDesiredMarkerDiameter = 0.04;  // m, sphere at the current desired position
constexpr double kLabelHeight = 0.05;          // m, text size
constexpr double kLabelRise = 0.12;            // m, label above the head
constexpr double kTfWarnPeriod = 5.0;          // s between repeated "no tf" warnings
constexpr int kMaxPathPoints = 1000000;        // sanity bound of ~path_max_points
// Fraction of the wall period that must have passed: timer jitter would otherwise skip every other tick
// when sim time runs at wall speed and both rates are equal.
constexpr double kWallPeriodSlack = 0.8;

template <typename T>
T requireParam(const ros::NodeHandle& pnh, const std::string& name) {
  T value;
  if (!pnh.getParam(name, value)) throw ConfigError("~" + name, "missing or of the wrong type");
  return value;
}

double requirePositive(const ros::NodeHandle& pnh, const std::string& name) {
  const double v = requireParam<double>(pnh, name);
  if (!std::isfinite(v) || v <= 0.0) throw ConfigError("~" + name, "must be a finite positive number");
  return v;
}

std::string requireNonEmpty(const ros::NodeHandle& pnh, const std::string& name) {
  const std::string v = requireParam<std::string>(pnh, name);
  if (v.empty()) throw ConfigError("~" + name, "must not be empty");
  return v;
}

std_msgs::ColorRGBA toColour(const Rgba& c) {
  std_msgs::ColorRGBA out;
  out.r = c.r;
  out.g = c.g;
  out.b = c.b;
  out.a = c.a;
  return out;
}

geometry_msgs::Point toPoint(const Vec3& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

Vec3 toVec3(const geometry_msgs::Point& p) { return Vec3(p.x, p.y, p.z); }
Vec3 toVec3(const geometry_msgs::Vector3& v) { return Vec3(v.x, v.y, v.z); }
Quat toQuat(const geometry_msgs::Quaternion& q) { return Quat(q.w, q.x, q.y, q.z).normalized(); }

void setArrow(visualization_msgs::Marker* m, const Vec3& from, const Vec3& to, const ArrowStyle& style) {
  m->points = {toPoint(from), toPoint(to)};
  m->scale.x = style.shaft_diameter;
  m->scale.y = style.head_diameter;
  m->scale.z = style.head_length;
}

}  // namespace

VisualizationSettings VisualizationSettings::load(const ros::NodeHandle& pnh) {
  VisualizationSettings s;
  s.fixed_frame = requireNonEmpty(pnh, "fixed_frame");
  s.base_frame = requireNonEmpty(pnh, "base_frame");
  s.foot_frames = requireParam<std::vector<std::string>>(pnh, "foot_frames");
  if (s.foot_frames.size() != static_cast<std::size_t>(kNumLegs)) {
    throw ConfigError("~foot_frames", "needs " + std::to_string(kNumLegs) + " frames (FR FL RR RL)");
  }
  s.publish_odom_tf = requireParam<bool>(pnh, "publish_odom_tf");
  s.publish_rate = requirePositive(pnh, "publish_rate");
  s.max_wall_rate = requirePositive(pnh, "max_wall_rate");
  s.grf_scale = requirePositive(pnh, "grf_scale");
  s.manipulation_force_scale = requirePositive(pnh, "manipulation_force_scale");
  s.path_min_spacing = requirePositive(pnh, "path_min_spacing");
  s.path_max_points = requireParam<int>(pnh, "path_max_points");
  if (s.path_max_points < 2 || s.path_max_points > kMaxPathPoints) {
    throw ConfigError("~path_max_points", "must be in [2, " + std::to_string(kMaxPathPoints) + "]");
  }

  // The running graph's robot (its `a1` tree, what the controllers read); ~robot_params, a file, only
  // where there is none, e.g. rviz on a bag with no graph.
  const RobotParams robot = [&pnh] {
    if (ros_nodes::hasRobotParams(pnh)) return ros_nodes::loadRobotParams(pnh);
    const std::string robot_params = requireNonEmpty(pnh, "robot_params");
    try {
      return RobotParams::load(robot_params);
    } catch (const ConfigError& e) {
      throw ConfigError("~robot_params", e.what());
    }
  }();
  s.head_offset_x = robot.head_offset_x + robot.head_half_size.x();

  // The box size: ~object_size when given, else the scenario file's object (none: no box).
  std::vector<double> size;
  if (pnh.getParam("object_size", size)) {
    if (size.size() != 3) throw ConfigError("~object_size", "needs 3 sizes [x, y, z] in m");
    for (double v : size) {
      if (!std::isfinite(v) || v <= 0.0) throw ConfigError("~object_size", "sizes must be finite and positive");
    }
    s.has_object = true;
    s.object_size = Vec3(size[0], size[1], size[2]);
  } else {
    std::string key;
    std::string path;
    if (!pnh.searchParam("scenario", key) || !pnh.getParam(key, path) || path.empty()) {
      throw ConfigError("~object_size", "missing, and no `scenario` param to take the object from");
    }
    try {
      const Scenario scenario = Scenario::load(path, ScenarioRunner::defaultRobotModelPath());
      s.has_object = scenario.object.enabled;
      s.object_size = scenario.object.size;
    } catch (const ConfigError& e) {
      throw ConfigError(key, e.what());
    }
  }
  return s;
}

void PathTrace::add(const Vec3& p) {
  if (!points_.empty() && (p - points_.back()).norm() < min_spacing_) return;
  points_.push_back(p);
  while (points_.size() > max_points_) {
    points_.pop_front();
    ++dropped_;
  }
}

VisualizationNode::VisualizationNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : settings_(VisualizationSettings::load(pnh)),
      tf_listener_(tf_buffer_),
      desired_path_(settings_.path_max_points, settings_.path_min_spacing),
      estimated_path_(settings_.path_max_points, settings_.path_min_spacing),
      ground_truth_path_(settings_.path_max_points, settings_.path_min_spacing) {
  auto topic = [&pnh](const std::string& key) { return requireNonEmpty(pnh, "topics/" + key); };
  // Resolve every topic before subscribing, so that a missing one stops the node before it does anything.
  const std::string odom = topic("odom"), ground_truth = topic("ground_truth"), object = topic("object_pose"),
                    desired = topic("desired_state"), grf = topic("ground_forces"),
                    force = topic("manipulation_force"), markers = topic("markers");
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  odom_sub_ = nh.subscribe<nav_msgs::Odometry>(
      odom, 1, [this](const nav_msgs::Odometry::ConstPtr& m) { odom_ = *m; }, ros::VoidConstPtr(), hints);
  ground_truth_sub_ = nh.subscribe<nav_msgs::Odometry>(
      ground_truth, 1, [this](const nav_msgs::Odometry::ConstPtr& m) { ground_truth_ = *m; }, ros::VoidConstPtr(),
      hints);
  object_sub_ = nh.subscribe<geometry_msgs::PoseStamped>(
      object, 1, [this](const geometry_msgs::PoseStamped::ConstPtr& m) { object_ = *m; }, ros::VoidConstPtr(),
      hints);
  desired_sub_ = nh.subscribe<DesiredState>(
      desired, 1, [this](const DesiredState::ConstPtr& m) { desired_ = *m; }, ros::VoidConstPtr(), hints);
  grf_sub_ = nh.subscribe<GroundReactionForces>(
      grf, 1, [this](const GroundReactionForces::ConstPtr& m) { grf_ = *m; }, ros::VoidConstPtr(), hints);
  force_sub_ = nh.subscribe<geometry_msgs::WrenchStamped>(
      force, 1, [this](const geometry_msgs::WrenchStamped::ConstPtr& m) { force_ = *m; }, ros::VoidConstPtr(),
      hints);
  marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>(markers, 1);
  timer_ = nh.createTimer(ros::Duration(1.0 / settings_.publish_rate), &VisualizationNode::onTimer, this);
}

void VisualizationNode::onTimer(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  if (now < last_tick_) {  // sim restarted (or a bag looped): start the paths afresh
    desired_path_.clear();
    estimated_path_.clear();
    ground_truth_path_.clear();
    last_odom_tf_stamp_ = ros::Time();
  }
  last_tick_ = now;
  updatePaths();
  const ros::WallTime wall_now = ros::WallTime::now();
  if ((wall_now - last_publish_wall_).toSec() < kWallPeriodSlack / settings_.max_wall_rate) return;
  last_publish_wall_ = wall_now;
  if (settings_.publish_odom_tf) broadcastOdomTf();

  visualization_msgs::MarkerArray out;
  addGroundForceMarkers(&out);
  addManipulationForceMarkers(&out);
  addObjectMarker(&out);
  addPathMarkers(&out);
  if (!out.markers.empty()) marker_pub_.publish(out);
}

void VisualizationNode::broadcastOdomTf() {
  if (!odom_ || odom_->header.stamp <= last_odom_tf_stamp_) return;  // a repeated stamp makes tf2 warn
  last_odom_tf_stamp_ = odom_->header.stamp;
  geometry_msgs::TransformStamped t;
  t.header.stamp = odom_->header.stamp;
  t.header.frame_id = settings_.fixed_frame;
  t.child_frame_id = settings_.base_frame;
  t.transform.translation.x = odom_->pose.pose.position.x;
  t.transform.translation.y = odom_->pose.pose.position.y;
  t.transform.translation.z = odom_->pose.pose.position.z;
  t.transform.rotation = odom_->pose.pose.orientation;
  tf_broadcaster_.sendTransform(t);
}

void VisualizationNode::updatePaths() {
  if (desired_) desired_path_.add(toVec3(desired_->position));
  if (odom_) estimated_path_.add(toVec3(odom_->pose.pose.position));
  if (ground_truth_) ground_truth_path_.add(toVec3(ground_truth_->pose.pose.position));
}

visualization_msgs::Marker VisualizationNode::newMarker(const std::string& ns, int id, int type) const {
  visualization_msgs::Marker m;
  m.header.frame_id = settings_.fixed_frame;
  m.header.stamp = last_tick_;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

void VisualizationNode::addGroundForceMarkers(visualization_msgs::MarkerArray* out) {
  if (!grf_ || !odom_) return;
  const Vec3 trunk_pos = toVec3(odom_->pose.pose.position);
  const Quat trunk_quat = toQuat(odom_->pose.pose.orientation);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    visualization_msgs::Marker m = newMarker("ground_reaction_force", leg, visualization_msgs::Marker::ARROW);
    m.color = toColour(kGroundForceColour);
    const Vec3 arrow = settings_.grf_scale * toVec3(grf_->force[leg]);
    bool shown = grf_->contact[leg] && arrow.norm() > kMinArrowLength;
    if (shown) {
      // Foot from the kinematics (robot_state_publisher) placed on the estimated trunk pose, so the arrows
      // need no fixed_frame -> base_frame tf of their own.
      try {
        const geometry_msgs::TransformStamped t =
            tf_buffer_.lookupTransform(settings_.base_frame, settings_.foot_frames[leg], ros::Time(0));
        const Vec3 foot_in_trunk(t.transform.translation.x, t.transform.translation.y, t.transform.translation.z);
        const Vec3 foot = trunk_pos + trunk_quat * foot_in_trunk;
        setArrow(&m, foot, foot + arrow, kGroundForceArrow);
      } catch (const tf2::TransformException& e) {
        ROS_WARN_THROTTLE(kTfWarnPeriod, "visualization_node: no foot tf: %s", e.what());
        shown = false;
      }
    }
    if (!shown) m.action = visualization_msgs::Marker::DELETE;
    out->markers.push_back(m);
  }
}

void VisualizationNode::addManipulationForceMarkers(visualization_msgs::MarkerArray* out) {
  if (!force_ || !odom_) return;
  const Vec3 head = toVec3(odom_->pose.pose.position) +
                    toQuat(odom_->pose.pose.orientation) * Vec3(settings_.head_offset_x, 0.0, 0.0);
  const Vec3 force = toVec3(force_->wrench.force);
  const Vec3 arrow = settings_.manipulation_force_scale * force;

  visualization_msgs::Marker m = newMarker("manipulation_force", 0, visualization_msgs::Marker::ARROW);
  m.color = toColour(kManipulationForceColour);
  if (arrow.norm() > kMinArrowLength) {
    setArrow(&m, head, head + arrow, kManipulationForceArrow);
  } else {
    m.action = visualization_msgs::Marker::DELETE;
  }
  out->markers.push_back(m);

  visualization_msgs::Marker label = newMarker("manipulation_force", 1, visualization_msgs::Marker::TEXT_VIEW_FACING);
  label.color = toColour(kLabelColour);
  label.scale.z = kLabelHeight;
  label.pose.position = toPoint(head + Vec3(0.0, 0.0, kLabelRise));
  char text[64];
  std::snprintf(text, sizeof text, "Fb %.1f N", force.norm());  // rviz text drops "_"
  label.text = text;
  out->markers.push_back(label);
}

void VisualizationNode::addObjectMarker(visualization_msgs::MarkerArray* out) {
  if (!settings_.has_object || !object_) return;
  visualization_msgs::Marker m = newMarker("object", 0, visualization_msgs::Marker::CUBE);
  m.pose = object_->pose;
  m.scale.x = settings_.object_size.x();
  m.scale.y = settings_.object_size.y();
  m.scale.z = settings_.object_size.z();
  m.color = toColour(kObjectColour);
  out->markers.push_back(m);
}

void VisualizationNode::addPathMarkers(visualization_msgs::MarkerArray* out) {
  auto strip = [&](const std::string& ns, const PathTrace& path, const Rgba& colour) {
    if (path.points().size() < 2) return;
    visualization_msgs::Marker m = newMarker(ns, 0, visualization_msgs::Marker::LINE_STRIP);
    m.scale.x = kPathLineWidth;
    m.color = toColour(colour);
    m.points.reserve(path.points().size());
    for (const Vec3& p : path.points()) m.points.push_back(toPoint(p));
    out->markers.push_back(m);
  };
  auto dashed = [&](const std::string& ns, const PathTrace& path, const Rgba& colour) {
    const auto& pts = path.points();
    visualization_msgs::Marker m = newMarker(ns, 0, visualization_msgs::Marker::LINE_LIST);
    m.scale.x = kDesiredPathLineWidth;
    m.color = toColour(colour);
    // Dash phase from the index since the trace began, so dashes stay put when old points drop off.
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      if (((path.dropped() + i) / kDashPoints) % 2 != 0) continue;
      m.points.push_back(toPoint(pts[i]));
      m.points.push_back(toPoint(pts[i + 1]));
    }
    if (!m.points.empty()) out->markers.push_back(m);
  };
  dashed("path_desired", desired_path_, kDesiredColour);
  strip("path_estimated", estimated_path_, kEstimatedColour);
  strip("path_ground_truth", ground_truth_path_, kGroundTruthColour);

  if (desired_) {
    visualization_msgs::Marker m = newMarker("desired_position", 0, visualization_msgs::Marker::SPHERE);
    m.pose.position = desired_->position;
    m.scale.x = m.scale.y = m.scale.z = kDesiredMarkerDiameter;
    m.color = toColour(kDesiredColour);
    out->markers.push_back(m);
  }
}

}  // namespace adaptive_locomanip

int main(int argc, char** argv) {
  ros::init(argc, argv, "visualization_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    adaptive_locomanip::VisualizationNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("visualization_node: %s", e.what());
    return 1;
  }
  return 0;
}
