<?xml version="1.0"?>
<!-- The A1 in rviz: robot_description, robot_state_publisher (trunk -> links from joint_states),
     visualization_node (markers) and rviz. Included by sim.launch with rviz:=true; on its own it shows
     whatever the running graph (or scripts/fake_state_publisher.py) publishes. -->
<launch>
  <!-- The scenario file, for the object's box size (empty: take ~object_size / a global `scenario` param). -->
  <arg name="scenario" default=""/>
  <!-- Broadcast odom -> trunk from the estimator's odometry. state_estimator_node already does (its
       ~publish_tf); set true only without it, e.g. with scripts/fake_state_publisher.py or a bag without tf. -->
  <arg name="publish_odom_tf" default="false"/>
  <!-- Markers per second of ROS (sim) time. -->
  <arg name="marker_rate" default="30.0"/>
  <!-- ... and at most this many per second of wall time, when the sim runs faster than real time. -->
  <arg name="max_wall_rate" default="30.0"/>
  <!-- Start the rviz window (false: only robot_description, tf and markers, e.g. for a bag or a remote rviz). -->
  <arg name="gui" default="true"/>
  <arg name="rviz_config" default="$(find adaptive_locomanip)/rviz/adaptive_locomanip.rviz"/>
  <!-- robot_description and robot_state_publisher here (sim.launch runs its own: false). -->
  <arg name="robot_state_publisher" default="true"/>
  <!-- The robot's tf prefix (sim.launch ns:=NAME passes NAME): frames NAME/odom, NAME/trunk, ... -->
  <arg name="tf_prefix" default=""/>
  <arg name="frame_prefix" value="$(eval arg('tf_prefix').strip('/') + '/' if arg('tf_prefix').strip('/') else '')"/>

  <group if="$(arg robot_state_publisher)">
    <param name="robot_description" textfile="$(find adaptive_locomanip)/urdf/a1.urdf"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
      <param name="publish_frequency" value="$(arg marker_rate)"/>
    </node>
  </group>

  <node pkg="adaptive_locomanip" type="visualization_node" name="visualization_node" output="screen" required="false">
    <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml"/>
    <param name="scenario" value="$(arg scenario)" if="$(eval arg('scenario') != '')"/>
    <!-- Only without a running graph (no `a1` tree in this namespace, e.g. a bag alone): the graph's tree wins. -->
    <param name="robot_params" value="$(find adaptive_locomanip)/config/a1.yaml"/>
    <param name="fixed_frame" value="$(arg frame_prefix)odom"/>
    <param name="base_frame" value="$(arg frame_prefix)base"/>  <!-- the URDF root (odom -> base tf) -->
    <rosparam param="foot_frames" subst_value="true">[$(arg frame_prefix)FR_foot, $(arg frame_prefix)FL_foot,
      $(arg frame_prefix)RR_foot, $(arg frame_prefix)RL_foot]</rosparam>
    <param name="publish_odom_tf" value="$(arg publish_odom_tf)"/>
    <param name="publish_rate" value="$(arg marker_rate)"/>
    <param name="max_wall_rate" value="$(arg max_wall_rate)"/>
    <param name="grf_scale" value="0.005"/>                <!-- m per N: 1 m per 200 N -->
    <param name="manipulation_force_scale" value="0.01"/>  <!-- m per N: 1 m per 100 N (F_b is smaller) -->
    <param name="path_max_points" value="2000"/>
    <param name="path_min_spacing" value="0.01"/>          <!-- m: 2000 points cover >= 20 m of path -->
  </node>

  <!-- rviz on a copy of the config with the frames prefixed (its topics are relative: this namespace's). -->
  <node pkg="adaptive_locomanip" type="rviz_for_robot" name="rviz" if="$(arg gui)"
        args="--config $(arg rviz_config) --tf-prefix '$(arg tf_prefix)' -f $(arg frame_prefix)odom"/>
</launch>
