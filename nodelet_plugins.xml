<library path="lib/libadaptive_locomanip_ros">
  <class name="adaptive_locomanip/BagRecorderNodelet" type="adaptive_locomanip::ros_nodes::BagRecorderNodelet" base_class_type="nodelet::Nodelet">
    <description>Every topic of the graph into a rosbag, from the nodelet manager's queue (nothing dropped).</description>
  </class>
  <class name="adaptive_locomanip/SimNodelet" type="adaptive_locomanip::ros_nodes::SimNodelet" base_class_type="nodelet::Nodelet">
    <description>MuJoCo A1 sim in lockstep: low-level state, ground truth, object pose, /clock, scenario cmd_vel.</description>
  </class>
  <class name="adaptive_locomanip/StateEstimatorNodelet" type="adaptive_locomanip::ros_nodes::StateEstimatorNodelet" base_class_type="nodelet::Nodelet">
    <description>EstimationStage: body estimate, odometry, tf odom to trunk, joint_states.</description>
  </class>
  <class name="adaptive_locomanip/GaitSchedulerNodelet" type="adaptive_locomanip::ros_nodes::GaitSchedulerNodelet" base_class_type="nodelet::Nodelet">
    <description>GaitStage: cmd_vel to contact schedule and desired trajectory.</description>
  </class>
  <class name="adaptive_locomanip/AdaptiveForceNodelet" type="adaptive_locomanip::ros_nodes::AdaptiveForceNodelet" base_class_type="nodelet::Nodelet">
    <description>AdaptiveStage: manipulation force F_b and the adaptive law's state.</description>
  </class>
  <class name="adaptive_locomanip/MpcNodelet" type="adaptive_locomanip::ros_nodes::MpcNodelet" base_class_type="nodelet::Nodelet">
    <description>MpcStage: unified 16-state MPC (13-state baseline) ground reaction forces.</description>
  </class>
  <class name="adaptive_locomanip/LegControllerNodelet" type="adaptive_locomanip::ros_nodes::LegControllerNodelet" base_class_type="nodelet::Nodelet">
    <description>LegStage: low-level joint command every tick.</description>
  </class>
  <class name="adaptive_locomanip/MetricsNodelet" type="adaptive_locomanip::ros_nodes::MetricsNodelet" base_class_type="nodelet::Nodelet">
    <description>Metrics of a graph run (runner's MetricsRecorder), metrics.json and log.csv, ends the graph.</description>
  </class>
  <class name="adaptive_locomanip/UnitreeBridgeNodelet" type="adaptive_locomanip::ros_nodes::UnitreeBridgeNodelet" base_class_type="nodelet::Nodelet">
    <description>The robot side of the real-time graph: 1 kHz wall-clock loop over a RobotIo link (MuJoCo sim, or unitree_legged_sdk in an SDK build), command gate.</description>
  </class>
  <class name="adaptive_locomanip/ScenarioPlaybackNodelet" type="adaptive_locomanip::ros_nodes::ScenarioPlaybackNodelet" base_class_type="nodelet::Nodelet">
    <description>Simulation only: a scenario's command on cmd_vel by the robot's clock (real-time graph).</description>
  </class>
</library>
