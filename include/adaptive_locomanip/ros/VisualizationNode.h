#pragma once
// rviz markers for a loco-manipulation run: the MPC's ground reaction forces at the stance feet, the
// manipulation force F_b at the robot's head, the object box, and the desired / estimated / ground-truth
// trunk paths. Subscribers only store the latest message; markers are built on a timer (sim time), so
// the node never holds up the lockstep graph.
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "adaptive_locomanip/DesiredState.h"
#include "adaptive_locomanip/GroundReactionForces.h"
#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

struct VisualizationSettings {
  std::string fixed_frame;                 // odom
  std::string base_frame;                  // trunk
  std::vector<std::string> foot_frames;    // one per leg, FR FL RR RL
  bool publish_odom_tf = false;            // broadcast fixed_frame -> base_frame from the estimate
  double publish_rate = 0.0;               // Hz of ROS (sim) time
  double max_wall_rate = 0.0;              // Hz of wall time: caps it when the sim runs faster than real time
  double grf_scale = 0.0;                  // m of arrow per N of ground reaction force
  double manipulation_force_scale = 0.0;   // m of arrow per N of F_b
  double head_offset_x = 0.0;              // m, trunk origin to the head's front face
  bool has_object = false;
  Vec3 object_size = Vec3::Zero();         // full box sizes, m
  int path_max_points = 0;
  double path_min_spacing = 0.0;           // m between stored path points

  // Reads every ~param; throws ConfigError naming the first missing or invalid one.
  static VisualizationSettings load(const ros::NodeHandle& pnh);
};

// A bounded polyline that only grows when the point has moved by at least min_spacing.
class PathTrace {
 public:
  PathTrace(std::size_t max_points, double min_spacing) : max_points_(max_points), min_spacing_(min_spacing) {}
  void add(const Vec3& p);
  void clear() {
    points_.clear();
    dropped_ = 0;
  }
  const std::deque<Vec3>& points() const { return points_; }
  // Points dropped from the front so far: the index of points()[0] since the trace began.
  std::size_t dropped() const { return dropped_; }

 private:
  std::size_t max_points_;
  double min_spacing_;
  std::deque<Vec3> points_;
  std::size_t dropped_ = 0;
};

class VisualizationNode {
 public:
  // Throws ConfigError naming a missing or invalid parameter.
  VisualizationNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  void onTimer(const ros::TimerEvent& event);
  void broadcastOdomTf();
  void updatePaths();
  void addGroundForceMarkers(visualization_msgs::MarkerArray* out);
  void addManipulationForceMarkers(visualization_msgs::MarkerArray* out);
  void addObjectMarker(visualization_msgs::MarkerArray* out);
  void addPathMarkers(visualization_msgs::MarkerArray* out);
  visualization_msgs::Marker newMarker(const std::string& ns, int id, int type) const;

  VisualizationSettings settings_;
  ros::Subscriber odom_sub_, ground_truth_sub_, object_sub_, desired_sub_, grf_sub_, force_sub_;
  ros::Publisher marker_pub_;
  ros::Timer timer_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;

  std::optional<nav_msgs::Odometry> odom_, ground_truth_;
  std::optional<geometry_msgs::PoseStamped> object_;
  std::optional<DesiredState> desired_;
  std::optional<GroundReactionForces> grf_;
  std::optional<geometry_msgs::WrenchStamped> force_;

  PathTrace desired_path_, estimated_path_, ground_truth_path_;
  ros::Time last_tick_;
  ros::WallTime last_publish_wall_;
  ros::Time last_odom_tf_stamp_;
};

}  // namespace adaptive_locomanip
