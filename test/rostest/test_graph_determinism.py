#!/usr/bin/python3
"""Two graph runs of one scenario give identical metrics (wall-clock figures aside); so do a run on nodelet's
worker pool (executor:=nodelet) and a run with every node as its own process (lockstep makes the result
independent of scheduling)."""
import os
import sys
import unittest

import rostest

import graph_common as gc

OUT = "/tmp/adaptive_locomanip_rostest/determinism"


class GraphDeterminism(unittest.TestCase):
    def test_identical_runs(self):
        scenario = gc.scenario_path("trot")
        first = gc.run_graph(scenario, "adaptive", os.path.join(OUT, "nodelets_1"))
        second = gc.run_graph(scenario, "adaptive", os.path.join(OUT, "nodelets_2"))
        pool = gc.run_graph(scenario, "adaptive", os.path.join(OUT, "worker_pool"), executor="nodelet")
        processes = gc.run_graph(scenario, "adaptive", os.path.join(OUT, "processes"), nodelets=False)
        print("realtime_factor: nodelets (one thread) %.2f / %.2f, nodelets (worker pool) %.2f, processes %.2f"
              % (first["realtime_factor"], second["realtime_factor"], pool["realtime_factor"],
                 processes["realtime_factor"]))
        self.assertTrue(first["completed"], first.get("error"))
        self.assertEqual(gc.differing_keys(first, second), [])
        self.assertEqual(gc.differing_keys(first, pool), [])
        self.assertEqual(gc.differing_keys(first, processes), [])


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "graph_determinism", GraphDeterminism, sys.argv)
