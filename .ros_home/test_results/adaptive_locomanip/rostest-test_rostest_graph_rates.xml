<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="1" time="7.905"><testcase classname="rostest.runner.RosTest" name="testgraph_rates" time="7.8969" /><system-out>&lt;![CDATA[
[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/graph_rates.test] run_id[7a153d88-f990-11f1-ba25-02fc00000001] starting
&amp;#x001B;[1mstarted roslaunch server http://vm:43351/&amp;#x001B;[0m

SUMMARY
========

PARAMETERS
 * /adaptive_force_node/topics/adaptive_state: adaptive/state
 * /adaptive_force_node/topics/body_estimate: state_estimator/body
 * /adaptive_force_node/topics/bridge_mode: bridge/mode
 * /adaptive_force_node/topics/bridge_stats: bridge/stats
 * /adaptive_force_node/topics/cmd_vel: cmd_vel
 * /adaptive_force_node/topics/cmd_vel_ack: cmd_vel_ack
 * /adaptive_force_node/topics/control_stats: control/stats
 * /adaptive_force_node/topics/desired_state: desired/state
 * /adaptive_force_node/topics/estop: a1/estop
 * /adaptive_force_node/topics/foot_forces: a1/foot_forces
 * /adaptive_force_node/topics/gait_schedule: gait/schedule
 * /adaptive_force_node/topics/ground_forces: mpc/ground_forces
 * /adaptive_force_node/topics/ground_truth: ground_truth/odom
 * /adaptive_force_node/topics/imu: a1/imu
 * /adaptive_force_node/topics/joint_state: a1/joint_state
 * /adaptive_force_node/topics/joint_states: joint_states
 * /adaptive_force_node/topics/low_cmd: a1/low_cmd
 * /adaptive_force_node/topics/manipulation_force: adaptive/force
 * /adaptive_force_node/topics/markers: visualization/mar...
 * /adaptive_force_node/topics/metrics_ready: metrics/ready
 * /adaptive_force_node/topics/mpc_plan: mpc/plan
 * /adaptive_force_node/topics/object_contact: ground_truth/obje...
 * /adaptive_force_node/topics/object_pose: ground_truth/object
 * /adaptive_force_node/topics/odom: state_estimator/odom
 * /adaptive_force_node/topics/sim_status: sim/status
 * /gait_scheduler_node/topics/adaptive_state: adaptive/state
 * /gait_scheduler_node/topics/body_estimate: state_estimator/body
 * /gait_scheduler_node/topics/bridge_mode: bridge/mode
 * /gait_scheduler_node/topics/bridge_stats: bridge/stats
 * /gait_scheduler_node/topics/cmd_vel: cmd_vel
 * /gait_scheduler_node/topics/cmd_vel_ack: cmd_vel_ack
 * /gait_scheduler_node/topics/control_stats: control/stats
 * /gait_scheduler_node/topics/desired_state: desired/state
 * /gait_scheduler_node/topics/estop: a1/estop
 * /gait_scheduler_node/topics/foot_forces: a1/foot_forces
 * /gait_scheduler_node/topics/gait_schedule: gait/schedule
 * /gait_scheduler_node/topics/ground_forces: mpc/ground_forces
 * /gait_scheduler_node/topics/ground_truth: ground_truth/odom
 * /gait_scheduler_node/topics/imu: a1/imu
 * /gait_scheduler_node/topics/joint_state: a1/joint_state
 * /gait_scheduler_node/topics/joint_states: joint_states
 * /gait_scheduler_node/topics/low_cmd: a1/low_cmd
 * /gait_scheduler_node/topics/manipulation_force: adaptive/force
 * /gait_scheduler_node/topics/markers: visualization/mar...
 * /gait_scheduler_node/topics/metrics_ready: metrics/ready
 * /gait_scheduler_node/topics/mpc_plan: mpc/plan
 * /gait_scheduler_node/topics/object_contact: ground_truth/obje...
 * /gait_scheduler_node/topics/object_pose: ground_truth/object
 * /gait_scheduler_node/topics/odom: state_estimator/odom
 * /gait_scheduler_node/topics/sim_status: sim/status
 * /graph/controller: adaptive
 * /graph/controller_config: /work/wt/traction...
 * /graph/controller_overrides: /work/wt/traction...
 * /graph/gait: trot
 * /graph/robot_params: /work/wt/traction...
 * /graph/scenario: /work/wt/traction...
 * /graph/sim_config: /work/wt/traction...
 * /graph_manager/executor: single_thread
 * /graph_manager/nodelets: ['sim_node/SimNod...
 * /graph_manager/num_worker_threads: 2
 * /graph_manager/spin_wait: 0.0002
 * /graph_rates/topics/adaptive_state: adaptive/state
 * /graph_rates/topics/body_estimate: state_estimator/body
 * /graph_rates/topics/bridge_mode: bridge/mode
 * /graph_rates/topics/bridge_stats: bridge/stats
 * /graph_rates/topics/cmd_vel: cmd_vel
 * /graph_rates/topics/cmd_vel_ack: cmd_vel_ack
 * /graph_rates/topics/control_stats: control/stats
 * /graph_rates/topics/desired_state: desired/state
 * /graph_rates/topics/estop: a1/estop
 * /graph_rates/topics/foot_forces: a1/foot_forces
 * /graph_rates/topics/gait_schedule: gait/schedule
 * /graph_rates/topics/ground_forces: mpc/ground_forces
 * /graph_rates/topics/ground_truth: ground_truth/odom
 * /graph_rates/topics/imu: a1/imu
 * /graph_rates/topics/joint_state: a1/joint_state
 * /graph_rates/topics/joint_states: joint_states
 * /graph_rates/topics/low_cmd: a1/low_cmd
 * /graph_rates/topics/manipulation_force: adaptive/force
 * /graph_rates/topics/markers: visualization/mar...
 * /graph_rates/topics/metrics_ready: metrics/ready
 * /graph_rates/topics/mpc_plan: mpc/plan
 * /graph_rates/topics/object_contact: ground_truth/obje...
 * /graph_rates/topics/object_pose: ground_truth/object
 * /graph_rates/topics/odom: state_estimator/odom
 * /graph_rates/topics/sim_status: sim/status
 * /leg_controller_node/realtime: False
 * /leg_controller_node/topics/adaptive_state: adaptive/state
 * /leg_controller_node/topics/body_estimate: state_estimator/body
 * /leg_controller_node/topics/bridge_mode: bridge/mode
 * /leg_controller_node/topics/bridge_stats: bridge/stats
 * /leg_controller_node/topics/cmd_vel: cmd_vel
 * /leg_controller_node/topics/cmd_vel_ack: cmd_vel_ack
 * /leg_controller_node/topics/control_stats: control/stats
 * /leg_controller_node/topics/desired_state: desired/state
 * /leg_controller_node/topics/estop: a1/estop
 * /leg_controller_node/topics/foot_forces: a1/foot_forces
 * /leg_controller_node/topics/gait_schedule: gait/schedule
 * /leg_controller_node/topics/ground_forces: mpc/ground_forces
 * /leg_controller_node/topics/ground_truth: ground_truth/odom
 * /leg_controller_node/topics/imu: a1/imu
 * /leg_controller_node/topics/joint_state: a1/joint_state
 * /leg_controller_node/topics/joint_states: joint_states
 * /leg_controller_node/topics/low_cmd: a1/low_cmd
 * /leg_controller_node/topics/manipulation_force: adaptive/force
 * /leg_controller_node/topics/markers: visualization/mar...
 * /leg_controller_node/topics/metrics_ready: metrics/ready
 * /leg_controller_node/topics/mpc_plan: mpc/plan
 * /leg_controller_node/topics/object_contact: ground_truth/obje...
 * /leg_controller_node/topics/object_pose: ground_truth/object
 * /leg_controller_node/topics/odom: state_estimator/odom
 * /leg_controller_node/topics/sim_status: sim/status
 * /metrics_node/input_timeout: 4.0
 * /metrics_node/log_every: 10
 * /metrics_node/out_dir: /tmp/adaptive_loc...
 * /metrics_node/realtime: False
 * /metrics_node/topics/adaptive_state: adaptive/state
 * /metrics_node/topics/body_estimate: state_estimator/body
 * /metrics_node/topics/bridge_mode: bridge/mode
 * /metrics_node/topics/bridge_stats: bridge/stats
 * /metrics_node/topics/cmd_vel: cmd_vel
 * /metrics_node/topics/cmd_vel_ack: cmd_vel_ack
 * /metrics_node/topics/control_stats: control/stats
 * /metrics_node/topics/desired_state: desired/state
 * /metrics_node/topics/estop: a1/estop
 * /metrics_node/topics/foot_forces: a1/foot_forces
 * /metrics_node/topics/gait_schedule: gait/schedule
 * /metrics_node/topics/ground_forces: mpc/ground_forces
 * /metrics_node/topics/ground_truth: ground_truth/odom
 * /metrics_node/topics/imu: a1/imu
 * /metrics_node/topics/joint_state: a1/joint_state
 * /metrics_node/topics/joint_states: joint_states
 * /metrics_node/topics/low_cmd: a1/low_cmd
 * /metrics_node/topics/manipulation_force: adaptive/force
 * /metrics_node/topics/markers: visualization/mar...
 * /metrics_node/topics/metrics_ready: metrics/ready
 * /metrics_node/topics/mpc_plan: mpc/plan
 * /metrics_node/topics/object_contact: ground_truth/obje...
 * /metrics_node/topics/object_pose: ground_truth/object
 * /metrics_node/topics/odom: state_estimator/odom
 * /metrics_node/topics/sim_status: sim/status
 * /mpc_node/mpc_thread_nice: 5
 * /mpc_node/mpc_thread_priority: 60
 * /mpc_node/realtime: False
 * /mpc_node/topics/adaptive_state: adaptive/state
 * /mpc_node/topics/body_estimate: state_estimator/body
 * /mpc_node/topics/bridge_mode: bridge/mode
 * /mpc_node/topics/bridge_stats: bridge/stats
 * /mpc_node/topics/cmd_vel: cmd_vel
 * /mpc_node/topics/cmd_vel_ack: cmd_vel_ack
 * /mpc_node/topics/control_stats: control/stats
 * /mpc_node/topics/desired_state: desired/state
 * /mpc_node/topics/estop: a1/estop
 * /mpc_node/topics/foot_forces: a1/foot_forces
 * /mpc_node/topics/gait_schedule: gait/schedule
 * /mpc_node/topics/ground_forces: mpc/ground_forces
 * /mpc_node/topics/ground_truth: ground_truth/odom
 * /mpc_node/topics/imu: a1/imu
 * /mpc_node/topics/joint_state: a1/joint_state
 * /mpc_node/topics/joint_states: joint_states
 * /mpc_node/topics/low_cmd: a1/low_cmd
 * /mpc_node/topics/manipulation_force: adaptive/force
 * /mpc_node/topics/markers: visualization/mar...
 * /mpc_node/topics/metrics_ready: metrics/ready
 * /mpc_node/topics/mpc_plan: mpc/plan
 * /mpc_node/topics/object_contact: ground_truth/obje...
 * /mpc_node/topics/object_pose: ground_truth/object
 * /mpc_node/topics/odom: state_estimator/odom
 * /mpc_node/topics/sim_status: sim/status
 * /robot_description: &lt;!-- generated by...
 * /rosdistro: Debian
 * /rosversion: 1.15.15
 * /sim_node/command_timeout: 1.0
 * /sim_node/fault_hold: 0.5
 * /sim_node/real_time_factor: 0.0
 * /sim_node/resend_period: 0.5
 * /sim_node/spin_wait: 0.0002
 * /sim_node/startup_timeout: 60.0
 * /sim_node/topics/adaptive_state: adaptive/state
 * /sim_node/topics/body_estimate: state_estimator/body
 * /sim_node/topics/bridge_mode: bridge/mode
 * /sim_node/topics/bridge_stats: bridge/stats
 * /sim_node/topics/cmd_vel: cmd_vel
 * /sim_node/topics/cmd_vel_ack: cmd_vel_ack
 * /sim_node/topics/control_stats: control/stats
 * /sim_node/topics/desired_state: desired/state
 * /sim_node/topics/estop: a1/estop
 * /sim_node/topics/foot_forces: a1/foot_forces
 * /sim_node/topics/gait_schedule: gait/schedule
 * /sim_node/topics/ground_forces: mpc/ground_forces
 * /sim_node/topics/ground_truth: ground_truth/odom
 * /sim_node/topics/imu: a1/imu
 * /sim_node/topics/joint_state: a1/joint_state
 * /sim_node/topics/joint_states: joint_states
 * /sim_node/topics/low_cmd: a1/low_cmd
 * /sim_node/topics/manipulation_force: adaptive/force
 * /sim_node/topics/markers: visualization/mar...
 * /sim_node/topics/metrics_ready: metrics/ready
 * /sim_node/topics/mpc_plan: mpc/plan
 * /sim_node/topics/object_contact: ground_truth/obje...
 * /sim_node/topics/object_pose: ground_truth/object
 * /sim_node/topics/odom: state_estimator/odom
 * /sim_node/topics/sim_status: sim/status
 * /sim_node/wait_for_metrics: True
 * /state_estimator_node/publish_tf: True
 * /state_estimator_node/topics/adaptive_state: adaptive/state
 * /state_estimator_node/topics/body_estimate: state_estimator/body
 * /state_estimator_node/topics/bridge_mode: bridge/mode
 * /state_estimator_node/topics/bridge_stats: bridge/stats
 * /state_estimator_node/topics/cmd_vel: cmd_vel
 * /state_estimator_node/topics/cmd_vel_ack: cmd_vel_ack
 * /state_estimator_node/topics/control_stats: control/stats
 * /state_estimator_node/topics/desired_state: desired/state
 * /state_estimator_node/topics/estop: a1/estop
 * /state_estimator_node/topics/foot_forces: a1/foot_forces
 * /state_estimator_node/topics/gait_schedule: gait/schedule
 * /state_estimator_node/topics/ground_forces: mpc/ground_forces
 * /state_estimator_node/topics/ground_truth: ground_truth/odom
 * /state_estimator_node/topics/imu: a1/imu
 * /state_estimator_node/topics/joint_state: a1/joint_state
 * /state_estimator_node/topics/joint_states: joint_states
 * /state_estimator_node/topics/low_cmd: a1/low_cmd
 * /state_estimator_node/topics/manipulation_force: adaptive/force
 * /state_estimator_node/topics/markers: visualization/mar...
 * /state_estimator_node/topics/metrics_ready: metrics/ready
 * /state_estimator_node/topics/mpc_plan: mpc/plan
 * /state_estimator_node/topics/object_contact: ground_truth/obje...
 * /state_estimator_node/topics/object_pose: ground_truth/object
 * /state_estimator_node/topics/odom: state_estimator/odom
 * /state_estimator_node/topics/sim_status: sim/status
 * /state_estimator_node/wait_for_forces: True
 * /unitree_bridge_node/hardware_config: 
 * /unitree_bridge_node/realtime_priority: 80
 * /unitree_bridge_node/resend_period: 0.02
 * /unitree_bridge_node/sim_command_timeout: 0.0
 * /unitree_bridge_node/start_mode: passive
 * /unitree_bridge_node/startup_timeout: 60.0
 * /unitree_bridge_node/wait_for_metrics: False
 * /use_sim_time: True

NODES
  /
    graph_manager (adaptive_locomanip/graph_manager_node)
    robot_state_publisher (robot_state_publisher/robot_state_publisher)

[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/graph_rates.test] run_id[7a153d88-f990-11f1-ba25-02fc00000001] done
[ROSTEST]Running test [graph_rates]
&amp;#x001B;[1mROS_MASTER_URI=http://localhost:11744&amp;#x001B;[0m
&amp;#x001B;[1mprocess[graph_manager-1]: started with pid [22106]&amp;#x001B;[0m
&amp;#x001B;[1mprocess[robot_state_publisher-2]: started with pid [22108]&amp;#x001B;[0m
[ROSTEST]running test graph_rates
&amp;#x001B;[1mprocess[graph_rates-3]: started with pid [22109]&amp;#x001B;[0m
[ROSTEST]test [graph_rates] finished
[ROSTEST]test [graph_rates] results are in [/work/wt/tractiongraph/.ros_home/test_results/adaptive_locomanip/rosunit-graph_rates.xml]
[ROSTEST]test [graph_rates] results summary: 0 errors, 1 failures, 1 tests
[ROSTEST][ROSTEST] test [graph_rates] done
[ROSTEST]tearDown[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/graph_rates.test]
shutting down processing monitor...
[robot_state_publisher-2] killing on exit
[graph_manager-1] killing on exit
... shutting down processing monitor complete
[ROSTEST]rostest teardown /work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/graph_rates.test complete

]]&gt;</system-out><system-err>&lt;![CDATA[
&amp;#x001B;[31m[graph_rates-3] process has died [pid 22109, exit code 1, cmd /work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/test_graph_rates.py --gtest_output=xml:/work/wt/tractiongraph/.ros_home/test_results/adaptive_locomanip/rosunit-graph_rates.xml __name:=graph_rates __log:=/work/wt/tractiongraph/.ros_home/log/7a153d88-f990-11f1-ba25-02fc00000001/graph_rates-3.log].
log file: /work/wt/tractiongraph/.ros_home/log/7a153d88-f990-11f1-ba25-02fc00000001/graph_rates-3*.log&amp;#x001B;[0m

]]&gt;</system-err></testsuite>