#!/usr/bin/python3
"""load_unload (shortened) through the graph: the box's removal and return show in the graph's metrics as in
the runner's (events, object contact), and the adaptive controller keeps tracking."""
import os
import sys
import unittest

import rostest

import graph_common as gc

OUT = os.path.join(os.environ.get("TMPDIR", "/tmp"), "adaptive_locomanip_rostest", "load_unload")
VX_RMSE_MAX = 0.06          # runner: 0.046 (the unloaded surge after the removal and the re-contact)
RUNNER_VX_RMSE_TOL = 0.01
# Window 3-8 s, box away from 4 s until 6 s (not counted: MetricsRecorder), placed 5 cm ahead at 6 s and
# reached at 0.3 m/s about 0.2 s later: contact in about 93 % of the 3 s in play (runner: 0.951, vx_rmse 0.043, efaab58 + this change).
CONTACT_MIN = 0.9


class LoadUnloadGraph(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        scenario = os.path.join(gc.package_dir(), "test", "rostest", "load_unload_short.yaml")
        cls.graph = gc.run_graph(scenario, "adaptive", os.path.join(OUT, "graph"))
        cls.runner = gc.run_runner(scenario, "adaptive", os.path.join(OUT, "runner"))

    def test_adaptive_tracks_through_the_events(self):
        m = self.graph
        self.assertTrue(m["completed"], m.get("error"))
        self.assertFalse(m["fell"])
        self.assertLessEqual(m["vx_rmse"], VX_RMSE_MAX)
        self.assertGreaterEqual(m["object_contact_fraction"], CONTACT_MIN)
        self.assertEqual([e["kind"] for e in m["events"]], ["remove", "place_ahead"])

    def test_matches_runner(self):
        self.assertEqual(sorted(self.graph), sorted(self.runner), "metrics.json keys differ")
        self.assertLessEqual(abs(self.graph["vx_rmse"] - self.runner["vx_rmse"]), RUNNER_VX_RMSE_TOL)
        self.assertLessEqual(abs(self.graph["object_contact_fraction"] - self.runner["object_contact_fraction"]), 0.02)
        print("graph:", {k: self.graph[k] for k in ("vx_rmse", "object_contact_fraction", "events")})
        print("runner:", {k: self.runner[k] for k in ("vx_rmse", "object_contact_fraction", "events")})


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "load_unload_graph", LoadUnloadGraph, sys.argv)
