<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="1" name="unittest.suite.TestSuite" tests="2" time="88.664"><testcase classname="__main__.BagReplay" name="test_recording_holds_every_tick_from_the_first" time="0.0271" /><testcase classname="__main__.BagReplay" name="test_replay_equals_the_recording" time="0.0175"><failure type="AssertionError">Lists differ: [1971000000, 1972000000, 1973000000, 1974000000, 1975000000] != []

First list contains 5 additional elements.
First extra element 0:
1971000000

- [1971000000, 1972000000, 1973000000, 1974000000, 1975000000]
+ [] : body_estimate: 65 of 8000 ticks not replayed (the replay got 8001 of 8001 imu states)
  File "/usr/lib/python3.11/unittest/case.py", line 57, in testPartExecutor
    yield
  File "/usr/lib/python3.11/unittest/case.py", line 623, in run
    self._callTestMethod(testMethod)
  File "/usr/lib/python3.11/unittest/case.py", line 579, in _callTestMethod
    if method() is not None:
       ^^^^^^^^
  File "/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/test_bag_replay.py", line 108, in test_replay_equals_the_recording
    self.assertEqual(missing[:5], [], "%s: %d of %d ticks not replayed (the replay got %d of %d imu states)"
</failure></testcase><system-out>&lt;![CDATA[
[metrics] recorded 8001 states (t = 0 to 8.000 s of 8.000)

]]&gt;</system-out><system-err>&lt;![CDATA[

]]&gt;</system-err></testsuite>