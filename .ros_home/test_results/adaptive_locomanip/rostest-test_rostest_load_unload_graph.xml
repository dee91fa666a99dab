<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="1" time="48.967"><testcase classname="rostest.runner.RosTest" name="testload_unload_graph" time="48.9652" /><system-out>&lt;![CDATA[
[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/load_unload_graph.test] run_id[7a153d88-f990-11f1-ba25-02fc00000001] starting
&amp;#x001B;[1mstarted roslaunch server http://vm:39675/&amp;#x001B;[0m

SUMMARY
========

PARAMETERS
 * /rosdistro: Debian
 * /rosversion: 1.15.15

NODES

[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/load_unload_graph.test] run_id[7a153d88-f990-11f1-ba25-02fc00000001] done
[ROSTEST]Running test [load_unload_graph]
&amp;#x001B;[1mROS_MASTER_URI=http://localhost:11744&amp;#x001B;[0m
[ROSTEST]running test load_unload_graph
&amp;#x001B;[1mprocess[load_unload_graph-1]: started with pid [19967]&amp;#x001B;[0m
&amp;#x001B;[1m[load_unload_graph-1] process has finished cleanly
log file: /work/wt/tractiongraph/.ros_home/log/7a153d88-f990-11f1-ba25-02fc00000001/load_unload_graph-1*.log&amp;#x001B;[0m
[ROSTEST]test [load_unload_graph] finished
[ROSTEST]test [load_unload_graph] results are in [/work/wt/tractiongraph/.ros_home/test_results/adaptive_locomanip/rosunit-load_unload_graph.xml]
[ROSTEST]test [load_unload_graph] results summary: 0 errors, 0 failures, 2 tests
[ROSTEST][ROSTEST] test [load_unload_graph] done
[ROSTEST]tearDown[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/load_unload_graph.test]
shutting down processing monitor...
... shutting down processing monitor complete
[ROSTEST]rostest teardown /work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/load_unload_graph.test complete

]]&gt;</system-out><system-err>&lt;![CDATA[

]]&gt;</system-err></testsuite>