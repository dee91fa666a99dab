<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="1" name="unittest.suite.TestSuite" tests="1" time="2.511"><testcase classname="__main__.GraphRates" name="test_every_topic_at_tick_rate" time="2.5108"><failure type="AssertionError">459 not greater than or equal to 495.0 : imu (a1/imu): 459 stamps in the window, expected 500
  File "/usr/lib/python3.11/unittest/case.py", line 57, in testPartExecutor
    yield
  File "/usr/lib/python3.11/unittest/case.py", line 623, in run
    self._callTestMethod(testMethod)
  File "/usr/lib/python3.11/unittest/case.py", line 579, in _callTestMethod
    if method() is not None:
       ^^^^^^^^
  File "/work/wt/tractiongraph/.ws/src/adaptive_locomanip/test/rostest/test_graph_rates.py", line 68, in test_every_topic_at_tick_rate
    self.assertGreaterEqual(n, MIN_RATE_FRACTION * expected, "%s (%s): %d stamps in the window, expected %.0f"
</failure></testcase><system-out>&lt;![CDATA[
imu                  a1/imu: 918 Hz of sim time

]]&gt;</system-out><system-err>&lt;![CDATA[

]]&gt;</system-err></testsuite>