# One robot's group in /diagnostics_agg (diagnostic_aggregator's aggregator_node). The launch files load
# it with subst_value into the aggregator's analyzers/<robot>, so that each robot of a graph gets its own
# group: $(arg diagnostics_robot) is the group's name (the robot: A1 by default) and
# $(arg diagnostics_prefix) what its nodes' status names start with ("" for a graph outside any
# namespace; "robot1/" for one in /robot1). diagnostic_updater names a status "<node>: <task>".
type: diagnostic_aggregator/AnalyzerGroup
path: $(arg diagnostics_robot)
analyzers:
  controller:   # input rates, estimator health, adaptive estimates and saturation, MPC solves, the leg loop
    type: diagnostic_aggregator/GenericAnalyzer
    path: Controller
    startswith: ['$(arg diagnostics_prefix)gait_scheduler_node', '$(arg diagnostics_prefix)state_estimator_node',
                 '$(arg diagnostics_prefix)adaptive_force_node', '$(arg diagnostics_prefix)mpc_node',
                 '$(arg diagnostics_prefix)leg_controller_node']
    timeout: 5.0   # s without a status: stale (the nodes report every second)
  robot:        # the robot side: the lockstep sim, or the bridge's mode and loop
    type: diagnostic_aggregator/GenericAnalyzer
    path: Robot
    startswith: ['$(arg diagnostics_prefix)sim_node', '$(arg diagnostics_prefix)unitree_bridge_node']
    timeout: 5.0
  scenario:     # simulation-only tools: the metrics recorder and the scenario's command playback
    type: diagnostic_aggregator/GenericAnalyzer
    path: Scenario
    startswith: ['$(arg diagnostics_prefix)metrics_node', '$(arg diagnostics_prefix)scenario_playback_node']
    timeout: 5.0
