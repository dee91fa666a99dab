#!/usr/bin/python3
"""two_robot_push (8 s) through the graph (robots.launch: one sim, one controller graph per robot namespace):
both robots walk and push the box, and the graph's per-robot metrics are the in-process runner's; and the
single-robot scenario.launch refuses a robots: scenario in one line naming robots.launch."""
import os
import subprocess
import sys
import unittest

import rostest

import graph_common as gc

OUT = "/tmp/adaptive_locomanip_rostest/two_robot_push_8s"
ROBOTS = ["a1_left", "a1_right"]
# Measured (graph = runner): vx_rmse 0.0040 (a1_left) / 0.0052 (a1_right), object_displacement_m 1.565 (over the
# run: 0.25 m/s from t = 1 s would be 1.75 m), no fall; graph realtime factor 0.25 on the loaded 2-core machine.
VX_RMSE_MAX = 0.06
OBJECT_DISPLACEMENT_MIN = 1.0   # m


def scenario():
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "two_robot_push_8s.yaml")


def run_robots_graph(out_dir, robots):
    cmd = ["roslaunch", "adaptive_locomanip", "robots.launch", "scenario:=" + scenario(),
           "robots:=" + " ".join(robots), "out:=" + out_dir]
    os.makedirs(os.path.dirname(out_dir.rstrip("/")), exist_ok=True)
    with open(out_dir.rstrip("/") + ".launch.log", "w") as log:
        subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, timeout=gc.GRAPH_TIMEOUT_S, check=False)
    return gc.read_metrics(out_dir)


class TwoRobotGraph(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.graph = run_robots_graph(os.path.join(OUT, "graph"), ROBOTS)
        cls.runner = gc.run_runner(scenario(), "adaptive", os.path.join(OUT, "runner"))
        print("realtime_factor: graph %.2f, in-process runner %.2f"
              % (cls.graph["realtime_factor"], cls.runner["realtime_factor"]))

    def test_both_push(self):
        self.assertEqual(sorted(self.graph["robots"]), sorted(ROBOTS))
        for name in ROBOTS:
            m = self.graph["robots"][name]
            self.assertTrue(m["completed"], m.get("error"))
            self.assertFalse(m["fell"], name)
            self.assertLessEqual(m["vx_rmse"], VX_RMSE_MAX, name)
            self.assertGreaterEqual(m["object_displacement_m"], OBJECT_DISPLACEMENT_MIN, name)

    def test_top_level_is_first_robot(self):
        first = self.graph["robots"][ROBOTS[0]]
        for k, v in first.items():
            if k != "robot":
                self.assertEqual(self.graph[k], v, k)

    def test_matches_runner(self):
        # Lockstep (every message stamped t_k, the sim steps once both robots' low_cmd of t_k are in) computes
        # exactly what the runner computes: every figure but the wall clock's is equal (measured: none differs;
        # log.csv and log_a1_right.csv byte-identical).
        self.assertEqual(sorted(self.graph), sorted(self.runner), "metrics.json keys differ")
        for name in ROBOTS:
            g, r = self.graph["robots"][name], self.runner["robots"][name]
            self.assertEqual(sorted(g), sorted(r), name + ": keys differ")
            self.assertEqual({k: (g.get(k), r.get(k)) for k in gc.differing_keys(g, r)}, {}, name)

    def test_scenario_launch_refuses(self):
        out = os.path.join(OUT, "refused")
        res = subprocess.run(["roslaunch", "adaptive_locomanip", "scenario.launch", "scenario:=" + scenario(),
                              "out:=" + out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                             timeout=gc.GRAPH_TIMEOUT_S)
        self.assertIn("robots.launch", res.stdout)
        self.assertFalse(os.path.exists(os.path.join(out, "metrics.json")))


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "two_robot_graph", TwoRobotGraph, sys.argv)
