#!/usr/bin/python3
"""two_robot_push (8 s) through the graph (robots.launch: one sim, one controller graph per robot namespace):
both robots walk and push the box, and the graph's per-robot metrics are the in-process runner's; and the
plain scenario.launch (as nodelets) runs a robots: scenario the same way; as processes it refuses in one line
naming robots.launch."""
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
import unittest

import rosgraph
import rospy
import rostest
import yaml
from rosgraph_msgs.msg import Clock

import graph_common as gc

OUT = os.path.join(os.environ.get("TMPDIR", "/tmp"), "adaptive_locomanip_rostest", "two_robot_push_8s")
ROBOTS = ["a1_left", "a1_right"]
# Measured (graph = runner): vx_rmse 0.0040 (a1_left) / 0.0052 (a1_right), object_displacement_m 1.565 (over the
# run: 0.25 m/s from t = 1 s would be 1.75 m), no fall; graph realtime factor 0.25 on the loaded 2-core machine.
VX_RMSE_MAX = 0.06
OBJECT_DISPLACEMENT_MIN = 1.0   # m
POLL_S = 0.2
FAULT_AT_SIM_S = 1.5       # walking from t = 1 s
END_WALL_S = 60.0          # after the fault: command_timeout (1 s), the 0.5 s hold, the record, the shutdown
REACTION_MAX_MS = 20.0     # as test_controller_killed (issue 11)
TRUNK_MIN_M = 0.22         # as test_controller_killed: nominal 0.30 m, fell < 0.15 m
# Measured (kill at t = 1.51): both robots held 0.5 s from the next step (reaction 1 ms), trunk min 0.2547 /
# 0.2548 m, tilt max 0.048 / 0.047 rad, |tau| asked max 16.3 / 16.0 N m; cause /a1_right/desired/state. The
# whole test 60 s on the shared 2-core machine.
# Each robot's lockstep topics (config/topics.yaml keys); metrics_ready and sim_status are the root's.
ROBOT_KEYS = ["imu", "joint_state", "foot_forces", "low_cmd", "ground_truth", "object_pose", "object_contact",
              "cmd_vel", "cmd_vel_ack", "body_estimate", "odom", "joint_states", "gait_schedule", "desired_state",
              "manipulation_force", "adaptive_state", "ground_forces"]


def scenario():
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "two_robot_push_8s.yaml")


class RobotsRun:
    """roslaunch scenario.launch robots:=... (robots.launch) in the background, watching the master and /tf."""

    def __init__(self, out_dir, robots):
        self.topics, self.tf_pairs = set(), set()
        self.lock = threading.Lock()
        self.tf_cache = {}
        sub = rospy.Subscriber("/tf", rospy.AnyMsg, self.on_tf, queue_size=10)
        cmd = ["roslaunch", "adaptive_locomanip", "scenario.launch", "scenario:=" + scenario(),
               "robots:=" + " ".join(robots), "out:=" + out_dir]
        os.makedirs(os.path.dirname(out_dir.rstrip("/")), exist_ok=True)
        master = rosgraph.Master("/test_two_robot_graph")
        with open(out_dir.rstrip("/") + ".launch.log", "w") as log:
            proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
            deadline = time.time() + gc.GRAPH_TIMEOUT_S
            while proc.poll() is None and time.time() < deadline:
                try:
                    self.topics.update(t for t, _ in master.getPublishedTopics(""))
                except Exception:  # the master is the test's own: only a transient error while polling
                    pass
                time.sleep(POLL_S)
            if proc.poll() is None:
                proc.kill()
        sub.unregister()
        self.metrics = gc.read_metrics(out_dir)

    def on_tf(self, raw):
        with self.lock:
            self.tf_pairs.update((t.header.frame_id, t.child_frame_id) for t in gc.tf_transforms(raw, self.tf_cache))


class TwoRobotGraph(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_two_robot_graph", anonymous=True)
        cls.watched = RobotsRun(os.path.join(OUT, "graph"), ROBOTS)
        cls.graph = cls.watched.metrics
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

    def test_topics_and_frames_per_robot(self):
        topics = yaml.safe_load(open(os.path.join(gc.package_dir(), "config", "topics.yaml")))["topics"]
        for key in ROBOT_KEYS:
            self.assertNotIn("/" + topics[key], self.watched.topics, "a robot's topic at the root")
            for name in ROBOTS:
                self.assertIn("/%s/%s" % (name, topics[key]), self.watched.topics)
        for key in ["metrics_ready", "sim_status"]:
            self.assertIn("/" + topics[key], self.watched.topics)
        for name in ROBOTS:
            self.assertIn((name + "/odom", name + "/base"), self.watched.tf_pairs)
            self.assertIn((name + "/trunk", name + "/FR_hip"), self.watched.tf_pairs)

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

    def test_one_controller_killed(self):
        """kill -9 of a1_right's graph_manager 1.5 s into the run: the sim holds both robots with the safe stand
        (the lockstep run is over for all), and metrics.json says why, with a1_right's low_cmd as the cause."""
        out = os.path.join(OUT, "killed")
        metrics_path = os.path.join(out, "metrics.json")
        if os.path.exists(metrics_path):
            os.remove(metrics_path)
        sim_time = [0.0]
        sub = rospy.Subscriber("/clock", Clock, lambda m: sim_time.__setitem__(0, m.clock.to_sec()), queue_size=1)
        cmd = ["roslaunch", "adaptive_locomanip", "robots.launch", "scenario:=" + scenario(),
               "robots:=" + " ".join(ROBOTS), "out:=" + out]
        with open(out.rstrip("/") + ".launch.log", "w") as log:
            graph = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
            try:
                deadline = time.time() + gc.GRAPH_TIMEOUT_S
                while sim_time[0] < FAULT_AT_SIM_S and time.time() < deadline and graph.poll() is None:
                    time.sleep(0.01)
                self.assertGreaterEqual(sim_time[0], FAULT_AT_SIM_S, "the graph did not reach the fault time")
                # roslaunch names the process' log after its namespace and name: a1_right-graph_manager-N.log.
                # Only this launch's own children (-P): another graph on the machine may run the same names.
                pids = subprocess.run(["pgrep", "-P", str(graph.pid), "-f", "%s-graph_manager" % ROBOTS[1]],
                                      capture_output=True, text=True).stdout.split()
                self.assertTrue(pids, "no %s graph_manager process" % ROBOTS[1])
                for pid in pids:
                    os.kill(int(pid), signal.SIGKILL)
                graph.wait(timeout=END_WALL_S)
            finally:
                sub.unregister()
                if graph.poll() is None:
                    graph.kill()
                    graph.wait()
        m = gc.read_metrics(out)
        self.assertFalse(m["completed"])
        self.assertIn("controller lost", m.get("error", ""))
        self.assertIn("/%s/" % ROBOTS[1], m["error"].split("; cause: ", 1)[-1])
        for name in ROBOTS:
            r = m["robots"][name]
            print("kill -9 %s/graph_manager: %s held %.3f s, reaction %.1f ms, trunk min %.3f m" % (
                ROBOTS[1], name, r["fault_held_s"], r["fault_reaction_ms"], r["fault_trunk_height_min_m"]))
            self.assertAlmostEqual(r["fault_held_s"], 0.5, places=6)  # ros.yaml sim_node/fault_hold
            self.assertLessEqual(r["fault_reaction_ms"], REACTION_MAX_MS)
            self.assertGreaterEqual(r["fault_trunk_height_min_m"], TRUNK_MIN_M, name)

    def test_scenario_launch_runs_robots_without_the_arg(self):
        # As nodelets, graph_manager reads the scenario and loads one set of controller nodelets per robot
        # (graph_manager_node.cpp ~expand_robots): the same run as robots.launch, so the runner's figures.
        # Measured: no figure differs; log.csv equal but for the true_slip_* columns (ground truth the graph
        # does not publish).
        out = os.path.join(OUT, "expanded")
        shutil.rmtree(out, ignore_errors=True)  # no metrics.json of an earlier run
        subprocess.run(["roslaunch", "adaptive_locomanip", "scenario.launch", "scenario:=" + scenario(),
                        "out:=" + out], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                       timeout=gc.GRAPH_TIMEOUT_S)
        with open(os.path.join(out, "metrics.json")) as f:
            m = json.load(f)
        self.assertEqual(sorted(m["robots"]), sorted(ROBOTS))
        for name in ROBOTS:
            g, r = m["robots"][name], self.runner["robots"][name]
            self.assertTrue(g["completed"], g.get("error"))
            self.assertFalse(g["fell"], name)
            self.assertEqual({k: (g.get(k), r.get(k)) for k in gc.differing_keys(g, r)}, {}, name)

    def test_processes_refuse_without_the_arg(self):
        # One process per node: roslaunch cannot read the scenario, so robots:= must be given (one line says so).
        out = os.path.join(OUT, "refused")
        shutil.rmtree(out, ignore_errors=True)
        res = subprocess.run(["roslaunch", "adaptive_locomanip", "scenario.launch", "scenario:=" + scenario(),
                              "nodelets:=false", "out:=" + out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, timeout=gc.GRAPH_TIMEOUT_S)
        self.assertIn("robots.launch", res.stdout)
        self.assertFalse(os.path.exists(os.path.join(out, "metrics.json")))


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "two_robot_graph", TwoRobotGraph, sys.argv)
