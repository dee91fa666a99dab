<?xml version="1.0"?>
<!-- One robot's controller graph for launch/robots.launch: gait_scheduler_node, state_estimator_node,
     adaptive_force_node, mpc_node, leg_controller_node (nodelets of its own graph_manager, or processes with
     nodelets:=false) and robot_state_publisher, all in the namespace /<ns>/ with tf_prefix <ns>. It knows
     nothing of the other robots: sim_node (global) publishes its state and cmd_vel under /<ns>/. -->
<launch>
  <arg name="ns"/>
  <arg name="scenario_path"/>
  <arg name="controller"/>
  <arg name="controller_config"/>
  <arg name="robot_params"/>
  <arg name="sim_config"/>
  <arg name="nodelets"/>
  <arg name="executor"/>
  <group ns="$(arg ns)">
    <param name="tf_prefix" value="$(arg ns)"/>
    <group ns="graph">
      <param name="scenario" value="$(arg scenario_path)"/>
      <param name="controller" value="$(arg controller)"/>
      <param name="sim_config" value="$(arg sim_config)"/>
      <param name="gait" value="trot"/>
      <param name="controller_overrides" value="$(arg scenario_path)"/>
    </group>
    <!-- controller/... and a1/... on the parameter server (GraphConfig.h reads them there). -->
    <rosparam command="load" file="$(arg controller_config)" ns="controller"/>
    <rosparam command="load" file="$(arg robot_params)"/>
    <rosparam command="load" file="$(find adaptive_locomanip)/config/ros.yaml"/>
    <node if="$(arg nodelets)" pkg="adaptive_locomanip" type="graph_manager_node" name="graph_manager"
          output="screen">
      <param name="executor" value="$(arg executor)"/>
      <param name="num_worker_threads" value="2"/>
      <param name="nodelets" type="yaml" value="['gait_scheduler_node/GaitSchedulerNodelet',
        'state_estimator_node/StateEstimatorNodelet', 'adaptive_force_node/AdaptiveForceNodelet',
        'mpc_node/MpcNodelet', 'leg_controller_node/LegControllerNodelet']"/>
    </node>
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
    <param name="robot_description" textfile="$(find adaptive_locomanip)/urdf/a1.urdf"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  </group>
</launch>
