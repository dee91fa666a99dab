<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="1" time="50.353"><testcase classname="rostest.runner.RosTest" name="testtraction_graph" time="50.3517" /><system-out>&lt;![CDATA[
[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/traction_graph.test] run_id[7a11acfe-f990-11f1-9560-02fc00000001] starting
&amp;#x001B;[1mstarted roslaunch server http://vm:41977/&amp;#x001B;[0m

SUMMARY
========

PARAMETERS
 * /rosdistro: Debian
 * /rosversion: 1.15.15

NODES

[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/traction_graph.test] run_id[7a11acfe-f990-11f1-9560-02fc00000001] done
[ROSTEST]Running test [traction_graph]
&amp;#x001B;[1mROS_MASTER_URI=http://localhost:11742&amp;#x001B;[0m
[ROSTEST]running test traction_graph
&amp;#x001B;[1mprocess[traction_graph-1]: started with pid [19961]&amp;#x001B;[0m
&amp;#x001B;[1m[traction_graph-1] process has finished cleanly
log file: /work/wt/tractiongraph/.ros_home/log/7a11acfe-f990-11f1-9560-02fc00000001/traction_graph-1*.log&amp;#x001B;[0m
[ROSTEST]test [traction_graph] finished
[ROSTEST]test [traction_graph] results are in [/work/wt/tractiongraph/.ros_home/test_results/adaptive_locomanip/rosunit-traction_graph.xml]
[ROSTEST]test [traction_graph] results summary: 0 errors, 0 failures, 2 tests
[ROSTEST][ROSTEST] test [traction_graph] done
[ROSTEST]tearDown[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/traction_graph.test]
shutting down processing monitor...
... shutting down processing monitor complete
[ROSTEST]rostest teardown /work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/traction_graph.test complete

]]&gt;</system-out><system-err>&lt;![CDATA[

]]&gt;</system-err></testsuite>