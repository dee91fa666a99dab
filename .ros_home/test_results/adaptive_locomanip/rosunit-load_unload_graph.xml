<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="2" time="45.613"><testcase classname="__main__.LoadUnloadGraph" name="test_adaptive_tracks_through_the_events" time="0.0002" /><testcase classname="__main__.LoadUnloadGraph" name="test_matches_runner" time="0.0001" /><system-out>&lt;![CDATA[
graph: {'vx_rmse': 0.0459986, 'object_contact_fraction': 0.570686, 'events': [{'t': 4, 'kind': 'remove', 'vx_min': 0.279967, 'vx_max': 0.420333, 'recovery_time_s': 0.991}, {'t': 6, 'kind': 'place_ahead', 'vx_min': 0.200191, 'vx_max': 0.311506, 'recovery_time_s': None}]}
runner: {'vx_rmse': 0.0459986, 'object_contact_fraction': 0.570686, 'events': [{'t': 4, 'kind': 'remove', 'vx_min': 0.279967, 'vx_max': 0.420333, 'recovery_time_s': 0.991}, {'t': 6, 'kind': 'place_ahead', 'vx_min': 0.200191, 'vx_max': 0.311506, 'recovery_time_s': None}]}

]]&gt;</system-out><system-err>&lt;![CDATA[

]]&gt;</system-err></testsuite>