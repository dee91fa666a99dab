<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="1" time="99.959"><testcase classname="rostest.runner.RosTest" name="testgraph_determinism" time="99.9570" /><system-out>&lt;![CDATA[
[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/determinism.test] run_id[7a0fab48-f990-11f1-ba59-02fc00000001] starting
&amp;#x001B;[1mstarted roslaunch server http://vm:43157/&amp;#x001B;[0m

SUMMARY
========

PARAMETERS
 * /rosdistro: Debian
 * /rosversion: 1.15.15

NODES

[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/determinism.test] run_id[7a0fab48-f990-11f1-ba59-02fc00000001] done
[ROSTEST]Running test [graph_determinism]
&amp;#x001B;[1mROS_MASTER_URI=http://localhost:11743&amp;#x001B;[0m
[ROSTEST]removing previous test results file [/work/wt/tractiongraph/.ros_home/test_results/adaptive_locomanip/rosunit-graph_determinism.xml]
[ROSTEST]running test graph_determinism
&amp;#x001B;[1mprocess[graph_determinism-1]: started with pid [22096]&amp;#x001B;[0m
&amp;#x001B;[1m[graph_determinism-1] process has finished cleanly
log file: /work/wt/tractiongraph/.ros_home/log/7a0fab48-f990-11f1-ba59-02fc00000001/graph_determinism-1*.log&amp;#x001B;[0m
[ROSTEST]test [graph_determinism] finished
[ROSTEST]test [graph_determinism] results are in [/work/wt/tractiongraph/.ros_home/test_results/adaptive_locomanip/rosunit-graph_determinism.xml]
[ROSTEST]test [graph_determinism] results summary: 0 errors, 0 failures, 1 tests
[ROSTEST][ROSTEST] test [graph_determinism] done
[ROSTEST]tearDown[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/determinism.test]
shutting down processing monitor...
... shutting down processing monitor complete
[ROSTEST]rostest teardown /work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/determinism.test complete

]]&gt;</system-out><system-err>&lt;![CDATA[

]]&gt;</system-err></testsuite>