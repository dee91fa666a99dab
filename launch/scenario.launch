<?xml version="1.0"?>
<!-- CONTRACT: roslaunch adaptive_locomanip scenario.launch scenario:=PATH [controller:=adaptive|baseline]
     [out:=DIR] [rviz:=false]. Runs the scenario through the ROS graph headless and in lockstep, as fast as
     possible, writes DIR/metrics.json (default results/<scenario>/) and shuts down at `duration`.
     Extensions (sim.launch): ns:=NAME (the robot's namespace and tf prefix), record:=true [bag:=PATH].
     A scenario with `robots:` needs robots:="NAME1 NAME2 ..." (its robot names, in order): then robots.launch
     runs it (one controller graph per robot in /NAME/); without it sim_node refuses, naming the list. -->
<launch>
  <arg name="scenario"/>
  <arg name="controller" default="adaptive"/>
  <arg name="out" default=""/>
  <arg name="rviz" default="false"/>
  <arg name="nodelets" default="true"/>
  <arg name="executor" default="single_thread"/>
  <arg name="real_time_factor" default="0.0"/>
  <arg name="ns" default=""/>
  <arg name="record" default="false"/>
  <arg name="bag" default=""/>
  <arg name="load_params" default="true"/>  <!-- false: the controller/ and a1/ params already on the server -->
  <arg name="robots" default=""/>
  <include if="$(eval arg('robots') != '')" file="$(find adaptive_locomanip)/launch/robots.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="robots" value="$(arg robots)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="executor" value="$(arg executor)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <include unless="$(eval arg('robots') != '')" file="$(find adaptive_locomanip)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="executor" value="$(arg executor)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="load_params" value="$(arg load_params)"/>
  </include>
</launch>
