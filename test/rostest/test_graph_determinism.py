#!/usr/bin/python3
"""Two graph runs of one scenario give identical metrics (wall-clock figures aside); a run with every node
as its own process gives them too (lockstep makes the result independent of scheduling)."""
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
        processes = gc.run_graph(scenario, "adaptive", os.path.join(OUT, "processes"), nodelets=False)
        print("realtime_factor: nodelets %.2f / %.2f, processes %.2f"
              % (first["realtime_factor"], second["realtime_factor"], processes["realtime_factor"]))
        self.assertTrue(first["completed"], first.get("error"))
        self.assertEqual(gc.differing_keys(first, second), [])
        self.assertEqual(gc.differing_keys(first, processes), [])


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "graph_determinism", GraphDeterminism, sys.argv)
