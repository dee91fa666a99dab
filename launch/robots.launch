<?xml version="1.0"?>
<!-- A scenario with `robots:` through the ROS graph: roslaunch adaptive_locomanip robots.launch scenario:=PATH
     robots:="NAME1 NAME2 ..." (the scenario's robot names, in its order; sim_node refuses any other list)
     [controller:=adaptive|baseline] [out:=DIR] [nodelets:=false] [real_time_factor:=0]. Headless, lockstep:
     one global sim_node (the one MuJoCo scene, /clock) publishes each robot's state under /<name>/ and steps
     once every robot's low_cmd of the tick is in; each robot runs its own controller graph in /<name>/
     (tf prefix <name>, include/robot_graph.launch.xml); one global metrics_node writes DIR/metrics.json
     (the first robot's keys at the top, every robot's under "robots", as run_scenario) and ends the run. -->
<launch>
  <arg name="scenario"/>
  <arg name="robots"/>
  <arg name="controller" default="adaptive"/>
  <arg name="out" default=""/>
  <arg name="nodelets" default="true"/>
  <arg name="executor" default="single_thread"/>
  <arg name="real_time_factor" default="0.0"/>
  <arg name="controller_config" default="$(find adaptive_locomanip)/config/controller.yaml"/>
  <arg name="robot_params" default="$(find adaptive_locomanip)/config/a1.yaml"/>
  <arg name="sim_config" default="$(find adaptive_locomanip)/config/sim.yaml"/>

  <arg name="scenario_path" value="$(eval arg('scenario') if arg('scenario').startswith('/') else env('PWD') + '/' + arg('scenario'))"/>
  <arg name="scenario_stem" value="$(eval arg('scenario').split('/')[-1].rsplit('.', 1)[0])"/>
  <arg name="out_dir" value="$(eval (arg('out') if arg('out').startswith('/') else env('PWD') + '/' + arg('out')) if arg('out') != '' else env('PWD') + '/results/' + arg('scenario_stem'))"/>

  <param name="/use_sim_time" value="true"/>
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
  <param name="sim_node/real_time_factor" value="$(arg real_time_factor)"/>
  <param name="sim_node/robot_graphs" value="true"/>
  <param name="sim_node/robots" value="$(arg robots)"/>
  <param name="metrics_node/robot_graphs" value="true"/>
  <param name="metrics_node/out_dir" value="$(arg out_dir)"/>

  <node if="$(arg nodelets)" pkg="adaptive_locomanip" type="graph_manager_node" name="graph_manager" output="screen"
        required="true">
    <param name="executor" value="$(arg executor)"/>
    <param name="num_worker_threads" value="2"/>
    <param name="nodelets" type="yaml" value="['sim_node/SimNodelet', 'metrics_node/MetricsNodelet']"/>
  </node>
  <include file="$(find adaptive_locomanip)/launch/include/graph_node.launch.xml">
    <arg name="name" value="sim_node"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
  </include>
  <include file="$(find adaptive_locomanip)/launch/include/graph_node.launch.xml">
    <arg name="name" value="metrics_node"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="required" value="true"/>
  </include>

  <include file="$(find adaptive_locomanip)/launch/include/robot_graphs.launch.xml">
    <arg name="robots" value="$(arg robots)"/>
    <arg name="scenario_path" value="$(arg scenario_path)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="controller_config" value="$(arg controller_config)"/>
    <arg name="robot_params" value="$(arg robot_params)"/>
    <arg name="sim_config" value="$(arg sim_config)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="executor" value="$(arg executor)"/>
  </include>
</launch>
