<?xml version="1.0"?>
<!-- One node of the graph: its topic names, and its thin executable when the graph runs as processes
     (as nodelets, sim.launch's graph_manager loads it). -->
<launch>
  <arg name="name"/>
  <arg name="nodelets"/>
  <!-- Only the node whose end is the graph's end (metrics_node) is required: a lost controller or sim must
       leave the others running, so that the sim holds the robot safely and metrics_node writes why. -->
  <arg name="required" default="false"/>
  <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="$(arg name)"/>
  <node unless="$(arg nodelets)" pkg="adaptive_locomanip" type="$(arg name)" name="$(arg name)" output="screen"
        required="$(arg required)"/>
</launch>
