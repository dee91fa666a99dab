<?xml version="1.0"?>
<!-- The whole node graph: sim_node (MuJoCo, lockstep) + state_estimator_node + gait_scheduler_node +
     adaptive_force_node + mpc_node + leg_controller_node + metrics_node, by default as nodelets in one
     manager (zero-copy), or as separate processes with nodelets:=false; robot_state_publisher; with
     record:=true bag_recorder. Ends when the scenario does. -->
<launch>
  <!-- Scenario file (the runner's YAML); a relative path is taken from the folder roslaunch runs in. -->
  <arg name="scenario" default="$(find adaptive_locomanip)/config/scenarios/push_5kg.yaml"/>
  <arg name="controller" default="adaptive"/>  <!-- adaptive | baseline -->
  <!-- Output folder of metrics.json and log.csv; default results/<scenario file name> in the current folder. -->
  <arg name="out" default=""/>
  <arg name="rviz" default="true"/>
  <arg name="nodelets" default="true"/>
  <!-- single_thread: all nodelets on one thread (lockstep sim: fastest); nodelet: nodelet's worker pool -->
  <arg name="executor" default="single_thread"/>
  <arg name="real_time_factor" default="1.0"/>  <!-- 0 = as fast as possible -->
  <arg name="controller_config" default="$(find adaptive_locomanip)/config/controller.yaml"/>
  <arg name="robot_params" default="$(find adaptive_locomanip)/config/a1.yaml"/>
  <!-- false: use the controller/ and a1/ params already on the server (e.g. `rosparam load
       config/controller.yaml controller`, `rosparam load config/a1.yaml`, then `rosparam set ...`). -->
  <arg name="load_params" default="true"/>
  <!-- /diagnostics_agg: this robot's group (config/diagnostics_agg.yaml). -->
  <arg name="diagnostics_robot" default="A1"/>
  <arg name="diagnostics_prefix" default=""/>
  <!-- The simulated A1's sensor noise, seed, command latency and motor limits (a scenario's sim: overrides it). -->
  <arg name="sim_config" default="$(find adaptive_locomanip)/config/sim.yaml"/>

  <arg name="scenario_path" value="$(eval arg('scenario') if arg('scenario').startswith('/') else env('PWD') + '/' + arg('scenario'))"/>
  <arg name="scenario_stem" value="$(eval arg('scenario').split('/')[-1].rsplit('.', 1)[0])"/>
  <arg name="out_dir" value="$(eval (arg('out') if arg('out').startswith('/') else env('PWD') + '/' + arg('out')) if arg('out') != '' else env('PWD') + '/results/' + arg('scenario_stem'))"/>

  <!-- The robot's namespace: "" (default) keeps the global names (/a1/imu, /graph/..., frames odom, base, ...);
       ns:=NAME puts every node, topic and param under /NAME/ and prefixes the frames with NAME/ (tf_prefix,
       as robot_state_publisher applies it). /clock and /use_sim_time stay global: one clock for all. -->
  <arg name="ns" default=""/>
  <!-- record:=true: every topic of the graph into the rosbag `bag` (bag_recorder, in the nodelet manager). -->
  <arg name="record" default="false"/>
  <arg name="bag" default=""/>  <!-- "": OUT_DIR/graph.bag; relative: from the current folder -->
  <arg name="bag_path" value="$(eval arg('out_dir') + '/graph.bag' if arg('bag') == '' else (arg('bag') if arg('bag').startswith('/') else env('PWD') + '/' + arg('bag')))"/>

  <param name="/use_sim_time" value="true"/>
  <group ns="$(eval arg('ns') if arg('ns') else '/')">  <!-- roslaunch refuses ns="": "/" is the root -->
  <param name="tf_prefix" value="$(arg ns)" if="$(eval arg('ns') != '')"/>
  <group ns="graph">
    <param name="scenario" value="$(arg scenario_path)"/>
    <param name="controller" value="$(arg controller)"/>
    <param name="sim_config" value="$(arg sim_config)"/>
    <!-- The controllers read only the scenario's controller: overrides and gait: (GraphConfig.h). -->
    <param name="gait" value="trot"/>
    <param name="controller_overrides" value="$(arg scenario_path)"/>
  </group>
  <!-- The controller's settings (controller/...) and the robot's parameters (a1/...) on the parameter
       server: the controller nodes read them there (GraphConfig.h), so `rosparam set` before start applies. -->
  <rosparam if="$(arg load_params)" command="load" file="$(arg controller_config)" ns="controller"/>
  <rosparam if="$(arg load_params)" command="load" file="$(arg robot_params)"/>
  <rosparam command="load" file="$(find adaptive_locomanip)/config/ros.yaml"/>
  <param name="sim_node/real_time_factor" value="$(arg real_time_factor)"/>
  <param name="metrics_node/out_dir" value="$(arg out_dir)"/>

  <node pkg="diagnostic_aggregator" type="aggregator_node" name="diagnostic_aggregator">
    <param name="pub_rate" value="1.0"/>
    <rosparam command="load" file="$(find adaptive_locomanip)/config/diagnostics_agg.yaml" subst_value="true"
              ns="analyzers/$(arg diagnostics_robot)"/>
  </node>

  <node if="$(arg nodelets)" pkg="adaptive_locomanip" type="graph_manager_node" name="graph_manager" output="screen"
        required="true">
    <param name="executor" value="$(arg executor)"/>
    <param name="num_worker_threads" value="2"/>  <!-- executor nodelet only -->
    <!-- A scenario with robots: one set of controller nodelets per robot under /<robot>/ (graph_manager_node.cpp). -->
    <param name="expand_robots" value="true"/>
    <!-- bag_recorder before metrics_node: subscribed before the sim starts (it waits for metrics_node). -->
    <param name="nodelets" type="yaml" value="$(eval str(['sim_node/SimNodelet', 'gait_scheduler_node/GaitSchedulerNodelet',
      'state_estimator_node/StateEstimatorNodelet', 'adaptive_force_node/AdaptiveForceNodelet', 'mpc_node/MpcNodelet',
      'leg_controller_node/LegControllerNodelet'] + (['bag_recorder/BagRecorderNodelet'] if arg('record') else [])
      + ['metrics_node/MetricsNodelet']))"/>
  </node>

  <include file="$(find adaptive_locomanip)/launch/include/graph_node.launch.xml">
    <arg name="name" value="sim_node"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
  </include>
  <include file="$(find adaptive_locomanip)/launch/include/graph_node.launch.xml">
    <arg name="name" value="gait_scheduler_node"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
  </include>
  <include file="$(find adaptive_locomanip)/launch/include/graph_node.launch.xml">
    <arg name="name" value="state_estimator_node"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
  </include>
  <include file="$(find adaptive_locomanip)/launch/include/graph_node.launch.xml">
    <arg name="name" value="adaptive_force_node"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
  </include>
  <include file="$(find adaptive_locomanip)/launch/include/graph_node.launch.xml">
    <arg name="name" value="mpc_node"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
  </include>
  <include file="$(find adaptive_locomanip)/launch/include/graph_node.launch.xml">
    <arg name="name" value="leg_controller_node"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
  </include>
  <include file="$(find adaptive_locomanip)/launch/include/graph_node.launch.xml">
    <arg name="name" value="metrics_node"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="required" value="true"/>
  </include>

  <!-- The robot's tf tree (base -> trunk -> legs, feet, imu_link) from the estimator's joint_states, always:
       bags and remote tools get the links too, not only rviz. -->
  <param name="robot_description" textfile="$(find adaptive_locomanip)/urdf/a1.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <group if="$(arg record)">
    <param name="bag_recorder/bag" value="$(arg bag_path)"/>
    <include file="$(find adaptive_locomanip)/launch/include/graph_node.launch.xml">
      <arg name="name" value="bag_recorder"/>
      <arg name="nodelets" value="$(arg nodelets)"/>
    </include>
  </group>

  <include file="$(find adaptive_locomanip)/launch/rviz.launch" if="$(arg rviz)">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="robot_state_publisher" value="false"/>
    <arg name="tf_prefix" value="$(arg ns)"/>
  </include>
  </group>
</launch>
