<?xml version="1.0"?>
<!-- The shipped scenario config/scenarios/push_slope.yaml through the graph, in real time with rviz by default. -->
<launch>
  <arg name="controller" default="adaptive"/>
  <arg name="out" default=""/>
  <arg name="rviz" default="true"/>
  <arg name="nodelets" default="true"/>
  <arg name="real_time_factor" default="1.0"/>
  <include file="$(find adaptive_locomanip)/launch/sim.launch">
    <arg name="scenario" value="$(find adaptive_locomanip)/config/scenarios/push_slope.yaml"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
</launch>
