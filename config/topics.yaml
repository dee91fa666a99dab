# Every topic name of the node graph, in one place (quad-sdk style). Nodes read them as ~topics/<key>. All are
# relative: a node resolves them in its namespace (/a1/imu at the root; /<ns>/a1/imu under sim.launch ns:=<ns>).
# /clock is the one global topic (one clock for every robot, as ROS requires), published by sim_node.
topics:
  imu: a1/imu                          # sensor_msgs/Imu
  joint_state: a1/joint_state          # sensor_msgs/JointState (q, dq, tau; URDF names, read by name)
  foot_forces: a1/foot_forces          # adaptive_locomanip/FootForces
  low_cmd: a1/low_cmd                  # adaptive_locomanip/LowCmdStamped
  estop: a1/estop                      # std_msgs/Empty: the bridge damps at once, latched until ~set_mode passive
  bridge_mode: bridge/mode             # std_msgs/String (latched): the bridge's mode and its last safety action
  ground_truth: ground_truth/odom      # nav_msgs/Odometry — metrics and rviz only, never a controller
  object_pose: ground_truth/object     # geometry_msgs/PoseStamped
  object_contact: ground_truth/object_contact  # adaptive_locomanip/ObjectContact: the head touches the object
  cmd_vel: cmd_vel                     # geometry_msgs/Twist, heading frame
  cmd_vel_ack: cmd_vel_ack            # geometry_msgs/Twist, echo of the last cmd_vel the gait node took (lockstep)
  metrics_ready: metrics/ready         # std_msgs/Empty, latched: metrics_node is connected to every input
  sim_status: sim/status               # std_msgs/String, latched: empty while running, else why the sim stopped
  body_estimate: state_estimator/body  # adaptive_locomanip/BodyEstimate (full estimator output)
  odom: state_estimator/odom           # nav_msgs/Odometry, odom -> trunk
  joint_states: joint_states           # sensor_msgs/JointState (names, for robot_state_publisher)
  gait_schedule: gait/schedule         # adaptive_locomanip/GaitSchedule
  desired_state: desired/state         # adaptive_locomanip/DesiredState
  manipulation_force: adaptive/force   # geometry_msgs/WrenchStamped, F_b on the object, odom frame
  adaptive_state: adaptive/state       # adaptive_locomanip/AdaptiveStateStamped
  ground_forces: mpc/ground_forces     # adaptive_locomanip/GroundReactionForces (real time: those the leg loop applied)
  mpc_plan: mpc/plan                   # adaptive_locomanip/MpcPlanStamped, real time: the MPC's plan over its horizon
  control_stats: control/stats         # adaptive_locomanip/ControlLoopStats, real time: the leg loop's period, plan age
  bridge_stats: bridge/stats           # adaptive_locomanip/ControlLoopStats, real time: the bridge loop's period, damped periods
  markers: visualization/markers       # visualization_msgs/MarkerArray
