<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="1" time="94.289"><testcase classname="rostest.runner.RosTest" name="testbag_replay" time="94.2812" /><system-out>&lt;![CDATA[
[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/bag_replay.test] run_id[7a11acfe-f990-11f1-9560-02fc00000001] starting
&amp;#x001B;[1mstarted roslaunch server http://vm:40127/&amp;#x001B;[0m

SUMMARY
========

PARAMETERS
 * /rosdistro: Debian
 * /rosversion: 1.15.15

NODES

[ROSTEST]setup[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/bag_replay.test] run_id[7a11acfe-f990-11f1-9560-02fc00000001] done
[ROSTEST]Running test [bag_replay]
&amp;#x001B;[1mROS_MASTER_URI=http://localhost:11742&amp;#x001B;[0m
[ROSTEST]running test bag_replay
&amp;#x001B;[1mprocess[bag_replay-1]: started with pid [22089]&amp;#x001B;[0m
[ROSTEST]test [bag_replay] finished
[ROSTEST]test [bag_replay] results are in [/work/wt/tractiongraph/.ros_home/test_results/adaptive_locomanip/rosunit-bag_replay.xml]
[ROSTEST]test [bag_replay] results summary: 0 errors, 1 failures, 2 tests
[ROSTEST][ROSTEST] test [bag_replay] done
[ROSTEST]tearDown[/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/bag_replay.test]
shutting down processing monitor...
... shutting down processing monitor complete
[ROSTEST]rostest teardown /work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/bag_replay.test complete

]]&gt;</system-out><system-err>&lt;![CDATA[
&amp;#x001B;[31m[bag_replay-1] process has died [pid 22089, exit code 1, cmd /work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/test_bag_replay.py --gtest_output=xml:/work/wt/tractiongraph/.ros_home/test_results/adaptive_locomanip/rosunit-bag_replay.xml __name:=bag_replay __log:=/work/wt/tractiongraph/.ros_home/log/7a11acfe-f990-11f1-9560-02fc00000001/bag_replay-1.log].
log file: /work/wt/tractiongraph/.ros_home/log/7a11acfe-f990-11f1-9560-02fc00000001/bag_replay-1*.log&amp;#x001B;[0m

]]&gt;</system-err></testsuite>