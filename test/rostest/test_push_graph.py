#!/usr/bin/python3
"""push_5kg through the graph: the adaptive thresholds, the same metrics as the in-process runner, and the
nodelet manager's clean exit (status 0) after the completed run. Also reports the graph's realtime factor (a benchmark figure, not a test)."""
import os
import sys
import unittest

import rostest

import graph_common as gc

OUT = os.path.join(os.environ.get("TMPDIR", "/tmp"), "adaptive_locomanip_rostest", "push_5kg")
VX_RMSE_MAX = 0.05
POS_ERR_RMSE_MAX = 0.10
RUNNER_VX_RMSE_TOL = 0.01


class PushGraph(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        scenario = gc.scenario_path("push_5kg")
        cls.graph = gc.run_graph(scenario, "adaptive", os.path.join(OUT, "graph"))
        cls.manager_exit = gc.required_exit_status(gc.launch_output(os.path.join(OUT, "graph")))
        cls.runner = gc.run_runner(scenario, "adaptive", os.path.join(OUT, "runner"))
        print("realtime_factor: graph (nodelets) %.2f, in-process runner %.2f"
              % (cls.graph["realtime_factor"], cls.runner["realtime_factor"]))

    def test_adaptive_thresholds(self):
        m = self.graph
        self.assertTrue(m["completed"], m.get("error"))
        self.assertFalse(m["fell"])
        self.assertLessEqual(m["vx_rmse"], VX_RMSE_MAX)
        self.assertLessEqual(m["pos_err_rmse"], POS_ERR_RMSE_MAX)

    def test_manager_exits_cleanly(self):
        # metrics_node ends the run (ros::shutdown): graph_manager must then unload its nodelets and exit 0, not
        # abort while tearing them down (as the real-time graph did, test_a1_sim).
        self.assertEqual(self.manager_exit, 0, "graph_manager's exit status after a completed run; launch output in "
                         + os.path.join(OUT, "graph.launch.log"))

    def test_matches_runner(self):
        self.assertEqual(sorted(self.graph), sorted(self.runner), "metrics.json keys differ")
        self.assertLessEqual(abs(self.graph["vx_rmse"] - self.runner["vx_rmse"]), RUNNER_VX_RMSE_TOL)
        print("graph vs runner, differing non-wall-clock fields:",
              {k: (self.graph[k], self.runner[k]) for k in gc.differing_keys(self.graph, self.runner)})


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "push_graph", PushGraph, sys.argv)
