<?xml version="1.0"?>
<!-- robot_graph.launch.xml once per name of `robots` (space-separated): roslaunch cannot loop, so this file
     takes the first name and includes itself with the rest. -->
<launch>
  <arg name="robots"/>
  <arg name="scenario_path"/>
  <arg name="controller"/>
  <arg name="controller_config"/>
  <arg name="robot_params"/>
  <arg name="sim_config"/>
  <arg name="nodelets"/>
  <arg name="executor"/>
  <arg name="first" value="$(eval (arg('robots').split() + [''])[0])"/>
  <arg name="rest" value="$(eval ' '.join(arg('robots').split()[1:]))"/>
  <include if="$(eval arg('first') != '')" file="$(find adaptive_locomanip)/launch/include/robot_graph.launch.xml">
    <arg name="ns" value="$(arg first)"/>
    <arg name="scenario_path" value="$(arg scenario_path)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="controller_config" value="$(arg controller_config)"/>
    <arg name="robot_params" value="$(arg robot_params)"/>
    <arg name="sim_config" value="$(arg sim_config)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="executor" value="$(arg executor)"/>
  </include>
  <include if="$(eval arg('rest') != '')" file="$(find adaptive_locomanip)/launch/include/robot_graphs.launch.xml">
    <arg name="robots" value="$(arg rest)"/>
    <arg name="scenario_path" value="$(arg scenario_path)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="controller_config" value="$(arg controller_config)"/>
    <arg name="robot_params" value="$(arg robot_params)"/>
    <arg name="sim_config" value="$(arg sim_config)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="executor" value="$(arg executor)"/>
  </include>
</launch>
