#!/usr/bin/python3
"""mixed_friction (shortened) through the graph: the feet slip while pushing, the traction estimate lowers
mu_hat, and the graph (state_estimator_node's TractionStage on the previous tick's ground_forces, BodyEstimate
to adaptive_force_node and mpc_node) computes the same controller as the in-process runner: identical
metrics (wall-clock figures aside) and identical log.csv rows (traction columns included), in lockstep."""
import csv
import os
import sys
import unittest

import rostest

import graph_common as gc

OUT = os.path.join(os.environ.get("TMPDIR", "/tmp"), "adaptive_locomanip_rostest", "traction")
MU_NOMINAL = 0.5     # config/controller.yaml mpc.mu
# Traction acts: mu_hat drops well below the nominal mu within the run. Measured: min 0.234787 in both the
# graph's and the runner's log.csv (first below 0.5 at t ~ 1.9 s, when the push starts).
MU_HAT_MAX = 0.35
# The only columns that may differ: the graph's ground truth has no foot slip (RunLog.h: -1), and its log
# has no terrain pitch (the runner's controller internals; NaN, RunLog.h kNotKnown). The weight ratio is
# compared: BodyEstimate carries the weight estimate the MPC plans with.
GRAPH_UNKNOWN_PREFIXES = ("true_slip_", "terrain_pitch")


def read_log(out_dir):
    with open(os.path.join(out_dir, "log.csv")) as f:
        return list(csv.DictReader(f))


class TractionGraph(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        scenario = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "mixed_friction_6s.yaml")
        cls.graph = gc.run_graph(scenario, "adaptive", os.path.join(OUT, "graph"))
        cls.runner = gc.run_runner(scenario, "adaptive", os.path.join(OUT, "runner"))
        cls.graph_log = read_log(os.path.join(OUT, "graph"))
        cls.runner_log = read_log(os.path.join(OUT, "runner"))

    def test_no_fall_and_traction_acts(self):
        m = self.graph
        self.assertTrue(m["completed"], m.get("error"))
        self.assertFalse(m["fell"])
        mu = [float(r["traction_mu"]) for r in self.graph_log]
        self.assertAlmostEqual(mu[0], MU_NOMINAL)
        self.assertLess(min(mu), MU_HAT_MAX)

    def test_matches_runner(self):
        self.assertEqual(sorted(self.graph), sorted(self.runner), "metrics.json keys differ")
        self.assertEqual(gc.differing_keys(self.graph, self.runner), [])
        self.assertEqual(len(self.graph_log), len(self.runner_log))
        # Measured: every other column of all 600 rows identical (traction_mu, slip, slip_drift, weight_ratio
        # included).
        for g, r in zip(self.graph_log, self.runner_log):
            self.assertEqual({c: v for c, v in g.items() if not c.startswith(GRAPH_UNKNOWN_PREFIXES)},
                             {c: v for c, v in r.items() if not c.startswith(GRAPH_UNKNOWN_PREFIXES)}, "t=" + g["t"])


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "traction_graph", TractionGraph, sys.argv)
