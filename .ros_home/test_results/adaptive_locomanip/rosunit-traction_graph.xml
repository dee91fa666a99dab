<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="2" time="47.529"><testcase classname="__main__.TractionGraph" name="test_matches_runner" time="0.0228" /><testcase classname="__main__.TractionGraph" name="test_no_fall_and_traction_acts" time="0.0003" /><system-out>&lt;![CDATA[

]]&gt;</system-out><system-err>&lt;![CDATA[

]]&gt;</system-err></testsuite>