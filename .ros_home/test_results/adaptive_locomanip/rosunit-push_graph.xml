<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="2" time="58.633"><testcase classname="__main__.PushGraph" name="test_adaptive_thresholds" time="0.0010" /><testcase classname="__main__.PushGraph" name="test_matches_runner" time="0.0004" /><system-out>&lt;![CDATA[
realtime_factor: graph (nodelets) 0.66, in-process runner 1.16
graph vs runner, differing non-wall-clock fields: {}

]]&gt;</system-out><system-err>&lt;![CDATA[

]]&gt;</system-err></testsuite>