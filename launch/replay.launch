<?xml version="1.0"?>
<!-- Offline debugging: a bag of the graph (sim.launch record:=true, or scripts/record_graph) played into
     state_estimator_node and adaptive_force_node only, on the bag's clock (use_sim_time):
       roslaunch adaptive_locomanip replay.launch bag:=results/push_5kg/graph.bag scenario:=config/scenarios/push_5kg.yaml
     The bag gives their inputs (imu, joint_state, foot_forces, gait_schedule, desired_state); they publish
     body_estimate, odom, tf odom -> base, joint_states, manipulation_force and adaptive_state afresh on the
     usual names, which the bag's own copies of those topics are not played over. Same code, same settings,
     same inputs: the same estimate (test/rostest/bag_replay.test: equal to the recorded one, exactly).
     The launch ends 2 s after the bag (scripts/play_graph), so that the nodes finish the last messages. -->
<launch>
  <arg name="bag"/>
  <!-- The recorded run's scenario: the controllers read its controller: overrides and gait: (as in
       sim.launch). "" for none: controller.yaml and the gait `gait`. -->
  <arg name="scenario" default=""/>
  <arg name="controller" default="adaptive"/>  <!-- adaptive | baseline: as recorded -->
  <arg name="gait" default="trot"/>
  <arg name="controller_config" default="$(find adaptive_locomanip)/config/controller.yaml"/>
  <arg name="robot_params" default="$(find adaptive_locomanip)/config/a1.yaml"/>
  <!-- The namespace the bag was recorded in (sim.launch ns:=): the nodes run there, so the names match. -->
  <arg name="ns" default=""/>
  <arg name="rate" default="1.0"/>   <!-- rosbag play -r: 1 = as fast as the graph ran when recording -->
  <arg name="delay" default="3.0"/>  <!-- s (wall) rosbag play waits after advertising: the nodes connect -->
  <!-- true: the launch ends when the bag does; false: the nodes stay up (a test collects their last output). -->
  <arg name="exit_at_end" default="true"/>
  <!-- A bag path: the replay's topics (its inputs as received, its outputs) recorded in the manager
       (bag_recorder, nothing dropped); "" none. -->
  <arg name="record_to" default=""/>

  <arg name="bag_path" value="$(eval arg('bag') if arg('bag').startswith('/') else env('PWD') + '/' + arg('bag'))"/>
  <arg name="scenario_path" value="$(eval '' if arg('scenario') == '' else (arg('scenario') if arg('scenario').startswith('/') else env('PWD') + '/' + arg('scenario')))"/>

  <param name="/use_sim_time" value="true"/>
  <group ns="$(eval arg('ns') if arg('ns') else '/')">  <!-- roslaunch refuses ns="": "/" is the root -->
    <param name="tf_prefix" value="$(arg ns)" if="$(eval arg('ns') != '')"/>
    <group ns="graph">
      <param name="controller" value="$(arg controller)"/>
      <param name="gait" value="$(arg gait)"/>
      <param name="controller_overrides" value="$(arg scenario_path)"/>
    </group>
    <!-- The trees the two nodes read (GraphConfig.h), as sim.launch loads them: a replay on a fresh master
         (not the one that recorded) finds them too. -->
    <rosparam command="load" file="$(arg controller_config)" ns="controller"/>
    <rosparam command="load" file="$(arg robot_params)"/>
    <rosparam command="load" file="$(find adaptive_locomanip)/config/ros.yaml"/>
    <!-- Tick k+1 waits for tick k's ground_forces from the bag, as in the lockstep graph: the traction stage
         (whose friction ceiling follows the commanded load) sees the recorded forces in the recorded order. -->
    <param name="state_estimator_node/wait_for_forces" value="true"/>
    <node pkg="adaptive_locomanip" type="graph_manager_node" name="replay_manager" output="screen" required="true">
      <param name="nodelets" type="yaml" value="$(eval str(['state_estimator_node/StateEstimatorNodelet',
        'adaptive_force_node/AdaptiveForceNodelet'] + (['bag_recorder/BagRecorderNodelet'] if arg('record_to') else [])))"/>
    </node>
    <group if="$(eval arg('record_to') != '')">
      <param name="bag_recorder/bag" value="$(eval arg('record_to') if arg('record_to').startswith('/') else env('PWD') + '/' + arg('record_to'))"/>
      <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="bag_recorder"/>
    </group>
    <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="state_estimator_node"/>
    <rosparam command="load" file="$(find adaptive_locomanip)/config/topics.yaml" ns="adaptive_force_node"/>
    <param name="robot_description" textfile="$(find adaptive_locomanip)/urdf/a1.urdf"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

    <!-- Only the two nodes' inputs (scripts/play_graph: config/topics.yaml's names in this namespace). -->
    <node pkg="adaptive_locomanip" type="play_graph" name="player" required="$(arg exit_at_end)" output="screen"
          args="$(arg bag_path) --clock -r $(arg rate) -d $(arg delay)"/>
  </group>
</launch>
