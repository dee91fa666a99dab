#!/usr/bin/python3
"""A 5 kg box pushed up an unknown 10 deg slope through the graph (push_slope_short: 8 s of sim time, the
slope under the box from the start): no fall, tracking along the slope, the head on the box, and the same
metrics as the in-process runner."""
import os
import sys
import unittest

import rostest

import graph_common as gc

OUT = os.path.join(os.environ.get("TMPDIR", "/tmp"), "adaptive_locomanip_rostest", "push_slope_short")
# Measured through the runner (noise on, seed 1): vx_rmse 0.0079, pos_err_rmse 0.023, contact 0.90.
VX_RMSE_MAX = 0.06
POS_ERR_RMSE_MAX = 0.10
CONTACT_MIN = 0.85
RUNNER_VX_RMSE_TOL = 0.01


class SlopeGraph(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        scenario = os.path.join(os.path.dirname(os.path.abspath(__file__)), "push_slope_short.yaml")
        cls.graph = gc.run_graph(scenario, "adaptive", os.path.join(OUT, "graph"))
        cls.runner = gc.run_runner(scenario, "adaptive", os.path.join(OUT, "runner"))

    def test_adaptive_climbs_with_the_box(self):
        m = self.graph
        self.assertTrue(m["completed"], m.get("error"))
        self.assertFalse(m["fell"])
        self.assertLessEqual(m["vx_rmse"], VX_RMSE_MAX)
        self.assertLessEqual(m["pos_err_rmse"], POS_ERR_RMSE_MAX)
        self.assertGreaterEqual(m["object_contact_fraction"], CONTACT_MIN)
        self.assertGreater(m["theta_hat_final"][0], 0.0)

    def test_matches_runner(self):
        self.assertEqual(sorted(self.graph), sorted(self.runner), "metrics.json keys differ")
        self.assertLessEqual(abs(self.graph["vx_rmse"] - self.runner["vx_rmse"]), RUNNER_VX_RMSE_TOL)
        print("graph vs runner, differing non-wall-clock fields:",
              {k: (self.graph[k], self.runner[k]) for k in gc.differing_keys(self.graph, self.runner)})


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "slope_graph", SlopeGraph, sys.argv)
