<?xml version="1.0"?>
<!-- CONTRACT: roslaunch adaptive_locomanip a1_hardware.launch [link:=sdk|sim] [robot_ip:=ADDRESS] [scenario:=PATH]
     [out:=DIR] [ns:=NAME]. The controller nodes in real time (wall clock, no lockstep: the MPC on its own thread, the leg
     controller applying its newest plan) against unitree_bridge_node, whose 1 kHz loop drives the robot link:
       link:=sdk (default): a real A1 through unitree_legged_sdk 3.3.x. Needs robot_ip:= (no default, so that
                 no command goes to a robot by accident) and a build made with UNITREE_SDK_DIR; refuses otherwise.
       link:=sim: a MuJoCo A1 stepped at 1 kHz of wall clock behind the same interface. With scenario:=, its
                 terrain and object, its command played on cmd_vel (scenario_playback_node), DIR/metrics.json
                 (default results/<scenario>/, with control_period_p99_ms) and the end at `duration`.
     Stamps are ROS time: link:=sim publishes /clock (/use_sim_time true), link:=sdk stamps the robot's tick + an offset
     fixed at its first state (wall clock, /use_sim_time false); README, "Stamps". -->
<launch>
  <arg name="link" default="sdk"/>  <!-- sdk | sim -->
  <!-- The A1's address (e.g. 192.168.123.10 on its own network); only link:=sdk reads it, and it has no default. -->
  <arg name="robot_ip" doc="REQUIRED with link:=sdk: the A1's IP address (no default: no command is sent to a robot by accident)"/>
  <arg name="scenario" default=""/>  <!-- link:=sim only: a scenario file (relative: from the current folder) -->
  <arg name="out" default=""/>
  <arg name="controller" default="adaptive"/>  <!-- adaptive | baseline -->
  <arg name="gait" default="trot"/>  <!-- a key of controller.yaml's gaits: (a scenario's gait: wins) -->
  <!-- single_thread: every callback of the graph on one thread, the MPC solve and the bridge loop on their own. -->
  <arg name="executor" default="single_thread"/>
  <!-- SCHED_FIFO for the bridge loop, the callback thread and the MPC thread where the system allows it;
       false: normal scheduling (the MPC thread at nice +5), as on a system that refuses it. -->
  <arg name="fifo" default="true"/>
  <!-- s wall: each time the graph's callback thread runs no callback for this long, one warning (at most one
       a second) says what it was doing: waiting for input, or inside a callback and on what (graph_manager,
       StallWatch). 0: off. -->
  <arg name="stall_trace" default="0.02"/>
  <!-- true: mpc_node as a process of its own (e.g. to stop it and see the leg loop stand, rostest a1_sim),
       respawned when it dies: the leg loop stands on the stale plan meanwhile and walks on with the new
       process' plans (rostest a1_sim test_mpc_killed_respawns_and_walks_on). -->
  <arg name="mpc_process" default="false"/>
  <!-- Further nodes as processes of their own (not respawned), comma-separated, from gait_scheduler_node,
       state_estimator_node, adaptive_force_node, leg_controller_node, unitree_bridge_node: to kill or stop one
       and see the rest of the graph react (rostest a1_faults). Default: all in graph_manager's process. -->
  <arg name="processes" default=""/>
  <!-- Such a process runs all its threads at SCHED_FIFO 70 with fifo:=true (as the callback thread it left; at
       normal scheduling the start-up left 16-80 ms gaps between commands at load 10, which the command watchdog
       turned into damping): this needs the right to SCHED_FIFO (chrt), else use fifo:=false. -->
  <arg name="own_process_prefix" value="$(eval 'chrt -f 70' if arg('fifo') else '')"/>
  <!-- The bridge's first mode: passive on a real robot (step it with
       `rosservice call /unitree_bridge_node/set_mode stand_up`, then `walk`); a simulated A1 is reset standing
       and starts in walk (start_mode:=passive to rehearse the real procedure in the sim). -->
  <arg name="start_mode" default="$(eval 'walk' if arg('link') == 'sim' else 'passive')"/>
  <arg name="hardware_config" default="$(find adaptive_locomanip)/config/hardware.yaml"/>
  <!-- link:=sim: the bridge's command watchdog in s (0 = hardware.yaml's 10 ms, as on the robot). 50 ms by
       default because this graph has shown single 11-14 ms gaps between commands on a 2-core development
       machine without a real-time kernel, which the latched 10 ms watchdog turns into a fall. -->
  <arg name="sim_command_timeout" default="$(eval 0.05 if arg('link') == 'sim' else 0.0)"/>
  <arg name="controller_config" default="$(find adaptive_locomanip)/config/controller.yaml"/>
  <arg name="robot_params" default="$(find adaptive_locomanip)/config/a1.yaml"/>
  <!-- false: use the controller/ and a1/ params already on the server (e.g. `rosparam load
       config/controller.yaml controller`, `rosparam load config/a1.yaml`, then `rosparam set ...`). -->
  <arg name="load_params" default="true"/>
  <!-- /diagnostics_agg: this robot's group (config/diagnostics_agg.yaml). -->
  <arg name="diagnostics_robot" default="A1"/>
  <arg name="diagnostics_prefix" default=""/>
  <arg name="sim_config" default="$(find adaptive_locomanip)/config/sim.yaml"/>

  <arg name="has_scenario" value="$(eval arg('scenario') != '')"/>
  <arg name="scenario_path" value="$(eval '' if arg('scenario') == '' else (arg('scenario') if arg('scenario').startswith('/') else env('PWD') + '/' + arg('scenario')))"/>
  <arg name="scenario_stem" value="$(eval arg('scenario').split('/')[-1].rsplit('.', 1)[0])"/>
  <arg name="out_dir" value="$(eval (arg('out') if arg('out').startswith('/') else env('PWD') + '/' + arg('out')) if arg('out') != '' else env('PWD') + '/results/' + arg('scenario_stem') + '_realtime')"/>

  <!-- The robot's namespace, as sim.launch's: "" (default) keeps the global names (/a1/imu, /mpc/plan, frames odom,
       base, ...); ns:=NAME puts every node, topic and param under /NAME/ and prefixes the frames with NAME/
       (tf_prefix). /use_sim_time and /clock stay global. -->
  <arg name="ns" default=""/>

  <!-- ROS time: link:=sim is a simulator, whose bridge publishes /clock with the sim's time every period and stamps
       with it (as Gazebo, and sim.launch); link:=sdk is a real robot, stamped on the wall clock (its tick + an offset
       fixed at its first state). The bridge refuses the other combination. Every wait, timeout and period
       measurement of the graph is on the wall (steady) clock, so a stalled sim, which stops ROS time, is still seen. -->
  <param name="/use_sim_time" value="$(eval arg('link') == 'sim')"/>
  <group ns="$(eval arg('ns') if arg('ns') else '/')">  <!-- roslaunch refuses ns="": "/" is the root -->
  <param name="tf_prefix" value="$(arg ns)" if="$(eval arg('ns') != '')"/>
  <!-- link:=sdk: robot_ip is read here, so roslaunch refuses to start without it ("requires the 'robot_ip' arg to be set"). -->
  <group if="$(eval arg('link') == 'sdk')">
    <param name="unitree_bridge_node/robot_ip" value="$(arg robot_ip)"/>
  </group>
  <group ns="graph">
    <param name="scenario" value="$(arg scenario_path)"/>
    <param name="controller" value="$(arg controller)"/>
    <param name="sim_config" value="$(arg sim_config)"/>
    <param name="gait" value="$(arg gait)"/>
    <param name="controller_overrides" value="$(arg scenario_path)"/>
    <!-- The nodes' diagnostics on the wall clock (NodeDiagnostics): they still report while a stalled sim stops ROS time. -->
    <param name="realtime" value="true"/>
  </group>
  <!-- The controller's settings (controller/...) and the robot's parameters (a1/...) on the parameter
       server: the controller nodes read them there (GraphConfig.h), so `rosparam set` before start applies. -->
  <rosparam if="$(arg load_params)" command="load" file="$(arg controller_config)" ns="controller"/>
  <rosparam if="$(arg load_params)" command="load" file="$(arg robot_params)"/>
  <rosparam command="load" file="$(find adaptive_locomanip)/config/ros.yaml"/>
  <param name="unitree_bridge_node/link" value="$(arg link)"/>
  <param name="unitree_bridge_node/start_mode" value="$(arg start_mode)"/>
  <param name="unitree_bridge_node/hardware_config" value="$(arg hardware_config)"/>
  <param name="unitree_bridge_node/sim_command_timeout" value="$(arg sim_command_timeout)"/>
  <param name="unitree_bridge_node/wait_for_metrics" value="$(arg has_scenario)"/>
  <param name="mpc_node/realtime" value="true"/>
  <param name="state_estimator_node/wait_for_forces" value="false"/>
  <param name="leg_controller_node/realtime" value="true"/>
  <param name="metrics_node/realtime" value="true"/>
  <param name="metrics_node/out_dir" value="$(arg out_dir)"/>
  <param unless="$(arg fifo)" name="unitree_bridge_node/realtime_priority" value="0"/>
  <param unless="$(arg fifo)" name="mpc_node/mpc_thread_priority" value="0"/>

  <node pkg="diagnostic_aggregator" type="aggregator_node" name="diagnostic_aggregator">
    <param name="pub_rate" value="1.0"/>
    <rosparam command="load" file="$(find adaptive_locomanip)/config/diagnostics_agg.yaml" subst_value="true"
              ns="analyzers/$(arg diagnostics_robot)"/>
  </node>

  <!-- With processes:= or mpc_process:=true, graph_manager's own threads too (roscpp's network threads now carry the commands between
       processes; at normal scheduling they were late by 16-80 ms at load 10). -->
  <node pkg="adaptive_locomanip" type="graph_manager_node" name="graph_manager" output="screen" required="true"
        launch-prefix="$(eval arg('own_process_prefix') if arg('processes') != '' or arg('mpc_process') else '')">
    <param name="executor" value="$(arg executor)"/>
    <param name="num_worker_threads" value="2"/>  <!-- executor nodelet only -->
    <!-- SCHED_FIFO for the callback thread (the controller chain) where allowed: below the bridge loop's 80. -->
    <param name="realtime_priority" value="$(eval 70 if arg('executor') == 'single_thread' and arg('fifo') else 0)"/>
    <param name="stall_trace" value="$(eval arg('stall_trace') if arg('executor') == 'single_thread' else 0)"/>
    <!-- (arg() is not visible inside a comprehension's condition under eval: zipped in.) -->
    <param name="nodelets" type="yaml" value="$(eval str([n for n, own in zip(['unitree_bridge_node/UnitreeBridgeNodelet',
      'gait_scheduler_node/GaitSchedulerNodelet', 'state_estimator_node/StateEstimatorNodelet',
      'adaptive_force_node/AdaptiveForceNodelet', 'leg_controller_node/LegControllerNodelet'],
      [str(arg('processes')).split(',')] * 5) if n.split('/')[0] not in own]
      + ([] if arg('mpc_process') else ['mpc_node/MpcNodelet'])
      + (['scenario_playback_node/ScenarioPlaybackNodelet', 'metrics_node/MetricsNodelet'] if arg('has_scenario') else [])))"/>
  </node>
  <!-- Its plans cross processes on roscpp's network threads: at normal scheduling (its own and graph_manager's)
       they came late enough for 36 stands on plans 20 ms old (control.max_plan_age) in an 8 s push without a
       fault (rostest a1_sim, 2026-12-22); SCHED_FIFO 70 as the other processes (the MPC thread sets its own 60). -->
  <node if="$(arg mpc_process)" pkg="adaptive_locomanip" type="mpc_node" name="mpc_node" output="screen"
        respawn="true" launch-prefix="$(arg own_process_prefix)"/>
  <node if="$(eval 'gait_scheduler_node' in str(arg('processes')).split(','))" pkg="adaptive_locomanip"
        type="gait_scheduler_node" name="gait_scheduler_node" output="screen"
        launch-prefix="$(arg own_process_prefix)"/>
  <node if="$(eval 'state_estimator_node' in str(arg('processes')).split(','))" pkg="adaptive_locomanip"
        type="state_estimator_node" name="state_estimator_node" output="screen"
        launch-prefix="$(arg own_process_prefix)"/>
  <node if="$(eval 'adaptive_force_node' in str(arg('processes')).split(','))" pkg="adaptive_locomanip"
        type="adaptive_force_node" name="adaptive_force_node" output="screen"
        launch-prefix="$(arg own_process_prefix)"/>
  <node if="$(eval 'leg_controller_node' in str(arg('processes')).split(','))" pkg="adaptive_locomanip"
        type="leg_controller_node" name="leg_controller_node" output="screen"
        launch-prefix="$(arg own_process_prefix)"/>
  <node if="$(eval 'unitree_bridge_node' in str(arg('processes')).split(','))" pkg="adaptive_locomanip"
        type="unitree_bridge_node" name="unitree_bridge_node" output="screen"
        launch-prefix="$(arg own_process_prefix)"/>

  <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="unitree_bridge_node"/>
  <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="gait_scheduler_node"/>
  <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="state_estimator_node"/>
  <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="adaptive_force_node"/>
  <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="mpc_node"/>
  <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="leg_controller_node"/>
  <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="scenario_playback_node"/>
  <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="metrics_node"/>

  <!-- The robot's tf tree from the estimator's joint_states (as in sim.launch). -->
  <param name="robot_description" textfile="$(find adaptive_locomanip)/urdf/a1.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  </group>
</launch>
