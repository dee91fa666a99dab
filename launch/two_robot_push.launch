<?xml version="1.0"?>
<!-- config/scenarios/two_robot_push.yaml through the graph (robots.launch with its two robots). -->
<launch>
  <arg name="controller" default="adaptive"/>
  <arg name="out" default=""/>
  <arg name="nodelets" default="true"/>
  <arg name="real_time_factor" default="0.0"/>
  <include file="$(find adaptive_locomanip)/launch/robots.launch">
    <arg name="scenario" value="$(find adaptive_locomanip)/config/scenarios/two_robot_push.yaml"/>
    <arg name="robots" value="a1_left a1_right"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
</launch>
