<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="1" time="62.831"><testcase classname="rostest.runner.RosTest" name="testpush_graph" time="62.8300" /><system-out>&lt;![CDATA[
[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/push_graph.test] run_id[7a0fab48-f990-11f1-ba59-02fc00000001] starting
&amp;#x001B;[1mstarted roslaunch server http://vm:42517/&amp;#x001B;[0m

SUMMARY
========

PARAMETERS
 * /rosdistro: Debian
 * /rosversion: 1.15.15

NODES

[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/push_graph.test] run_id[7a0fab48-f990-11f1-ba59-02fc00000001] done
[ROSTEST]Running test [push_graph]
&amp;#x001B;[1mROS_MASTER_URI=http://localhost:11743&amp;#x001B;[0m
[ROSTEST]running test push_graph
&amp;#x001B;[1mprocess[push_graph-1]: started with pid [19984]&amp;#x001B;[0m
&amp;#x001B;[1m[push_graph-1] process has finished cleanly
log file: /work/wt/tractiongraph/.ros_home/log/7a0fab48-f990-11f1-ba59-02fc00000001/push_graph-1*.log&amp;#x001B;[0m
[ROSTEST]test [push_graph] finished
[ROSTEST]test [push_graph] results are in [/work/wt/tractiongraph/.ros_home/test_results/adaptive_locomanip/rosunit-push_graph.xml]
[ROSTEST]test [push_graph] results summary: 0 errors, 0 failures, 2 tests
[ROSTEST][ROSTEST] test [push_graph] done
[ROSTEST]tearDown[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/push_graph.test]
shutting down processing monitor...
... shutting down processing monitor complete
[ROSTEST]rostest teardown /work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/push_graph.test complete

]]&gt;</system-out><system-err>&lt;![CDATA[

]]&gt;</system-err></testsuite>