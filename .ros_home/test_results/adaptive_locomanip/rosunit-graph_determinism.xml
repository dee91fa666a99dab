<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="1" time="97.950"><testcase classname="__main__.GraphDeterminism" name="test_identical_runs" time="97.9495" /><system-out>&lt;![CDATA[
realtime_factor: nodelets (one thread) 0.80 / 0.93, nodelets (worker pool) 1.03, processes 0.29

]]&gt;</system-out><system-err>&lt;![CDATA[

]]&gt;</system-err></testsuite>