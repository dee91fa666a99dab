<?xml version="1.0"?>
<!-- One node of the graph: its topic names, and its thin executable when the graph runs as processes
     (as nodelets, sim.launch's graph_manager loads it). -->
<launch>
  <arg name="name"/>
  <arg name="nodelets"/>
  <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="$(arg name)"/>
  <node unless="$(arg nodelets)" pkg="adaptive_locomanip" type="$(arg name)" name="$(arg name)" output="screen"
        required="true"/>
</launch>
