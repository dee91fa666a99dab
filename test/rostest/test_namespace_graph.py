#!/usr/bin/python3
"""The graph in a namespace (sim.launch ns:=a1, nodelets; the thin processes get their namespace from roslaunch
itself, and a run of them under this machine's load has hit the sim's 1 s command_timeout): every topic of config/topics.yaml it uses and every graph
param live under /a1/, the frames carry the prefix a1/ (tf_prefix, as robot_state_publisher applies it),
/clock stays global, and the metrics equal those of the run at the root, key for key (lockstep is
deterministic: the namespace changes names only)."""
import os
import subprocess
import sys
import threading
import time
import unittest

import rosgraph
import rospy
import rostest
import yaml

import graph_common as gc

import sensor_msgs.msg

OUT = "/tmp/adaptive_locomanip_rostest/namespace"
NS = "a1"
# Topics outside the namespace a namespaced graph may use: one clock for all robots, tf (frames prefixed
# instead), and the logging of every ROS node.
# /diagnostics is diagnostic_updater's absolute topic (statuses carry the node's namespaced name) and the
# aggregator's outputs are global by convention: one health view for every robot.
GLOBAL_TOPICS = {"/clock", "/tf", "/tf_static", "/rosout", "/rosout_agg", "/diagnostics", "/diagnostics_agg",
                 "/diagnostics_toplevel_state"}
# The lockstep graph's topics (config/topics.yaml keys); the others are real time or rviz only.
LOCKSTEP_KEYS = ["imu", "joint_state", "foot_forces", "low_cmd", "ground_truth", "object_pose", "object_contact",
                 "cmd_vel", "cmd_vel_ack", "metrics_ready", "sim_status", "body_estimate", "odom", "joint_states",
                 "gait_schedule", "desired_state", "manipulation_force", "adaptive_state", "ground_forces"]
POLL_S = 0.2


class NamespacedRun:
    """roslaunch scenario.launch ns:=NS in the background, watching the master, tf and the imu meanwhile."""

    def __init__(self, scenario, out_dir, nodelets):
        self.topics, self.params, self.tf_pairs, self.imu_frames = set(), set(), set(), set()
        self.lock = threading.Lock()
        imu_topic = "/%s/%s" % (NS, yaml.safe_load(open(os.path.join(gc.package_dir(), "config", "topics.yaml")))
                                ["topics"]["imu"])
        self.tf_cache = {}
        subs = [rospy.Subscriber("/tf", rospy.AnyMsg, self.on_tf, queue_size=10),
                rospy.Subscriber("/tf_static", rospy.AnyMsg, self.on_tf, queue_size=10),
                rospy.Subscriber(imu_topic, sensor_msgs.msg.Imu, self.on_imu, queue_size=1)]
        cmd = ["roslaunch", "adaptive_locomanip", "scenario.launch", "scenario:=" + scenario, "out:=" + out_dir,
               "ns:=" + NS, "nodelets:=" + ("true" if nodelets else "false")]
        os.makedirs(os.path.dirname(out_dir), exist_ok=True)
        master = rosgraph.Master("/test_namespace_graph")
        with open(out_dir + ".launch.log", "w") as log:
            proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
            deadline = time.time() + gc.GRAPH_TIMEOUT_S
            while proc.poll() is None and time.time() < deadline:
                try:
                    self.topics.update(t for t, _ in master.getPublishedTopics(""))
                    self.params.update(master.getParamNames())
                except Exception:  # the master is the test's own: only a transient error while polling
                    pass
                time.sleep(POLL_S)
            if proc.poll() is None:
                proc.kill()
        for s in subs:
            s.unregister()
        self.metrics = gc.read_metrics(out_dir)

    def on_tf(self, raw):
        with self.lock:
            self.tf_pairs.update((t.header.frame_id, t.child_frame_id) for t in gc.tf_transforms(raw, self.tf_cache))

    def on_imu(self, msg):
        with self.lock:
            self.imu_frames.add(msg.header.frame_id)


class NamespaceGraph(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_namespace_graph")
        scenario = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "push_5kg_8s.yaml")
        cls.topic_names = yaml.safe_load(open(os.path.join(gc.package_dir(), "config", "topics.yaml")))["topics"]
        # The root run last: roslaunch leaves its params (/graph/...) on the master.
        cls.ns = NamespacedRun(scenario, os.path.join(OUT, "ns_nodelets"), nodelets=True)
        cls.root = gc.run_graph(scenario, "adaptive", os.path.join(OUT, "root"))

    def test_config_names_are_relative(self):
        for key, name in self.topic_names.items():
            self.assertFalse(name.startswith("/"), "config/topics.yaml %s: %s is absolute" % (key, name))

    def test_topics_live_under_the_namespace(self):
        run = self.ns
        outside = sorted(t for t in run.topics if not t.startswith("/%s/" % NS) and t not in GLOBAL_TOPICS)
        self.assertEqual(outside, [], "topics outside /%s/" % NS)
        for key in LOCKSTEP_KEYS:
            self.assertIn("/%s/%s" % (NS, self.topic_names[key]), run.topics, key)
        self.assertIn("/clock", run.topics)

    def test_graph_params_live_under_the_namespace(self):
        params = self.ns.params
        self.assertFalse(any(p.startswith("/graph/") for p in params), "a /graph/ param at the root")
        for key in ("controller", "gait", "controller_overrides", "scenario", "sim_config", "robot_mass_sim_kg"):
            self.assertIn("/%s/graph/%s" % (NS, key), params)
        # The controller's settings and the robot's parameters, as trees (GraphConfig.h).
        self.assertIn("/%s/controller/adaptive/K_D" % NS, params)
        self.assertIn("/%s/a1/trunk/mass" % NS, params)
        self.assertFalse(any(p.startswith("/controller/") for p in params), "a controller/ tree at the root")
        self.assertIn("/%s/tf_prefix" % NS, params)

    def test_frames_carry_the_prefix(self):
        pairs = self.ns.tf_pairs
        self.assertIn(("a1/odom", "a1/base"), pairs)      # the estimator
        self.assertIn(("a1/base", "a1/trunk"), pairs)     # robot_state_publisher, /tf_static (URDF)
        self.assertIn(("a1/trunk", "a1/imu_link"), pairs)
        self.assertIn(("a1/FR_calf", "a1/FR_foot"), pairs)  # robot_state_publisher, /tf_static
        self.assertIn(("a1/trunk", "a1/RL_hip"), pairs)     # robot_state_publisher, /tf from joint_states
        unprefixed = sorted(p for p in pairs if not (p[0].startswith("a1/") and p[1].startswith("a1/")))
        self.assertEqual(unprefixed, [])
        self.assertEqual(self.ns.imu_frames, {"a1/imu_link"})

    def test_metrics_equal_the_run_at_the_root(self):
        self.assertTrue(self.root["completed"], self.root.get("error"))
        self.assertFalse(self.root["fell"])
        self.assertEqual(gc.differing_keys(self.root, self.ns.metrics), [])
        print("[metrics] root vs ns:=a1: vx_rmse %.6f / %.6f, object moved %.4f / %.4f m"
              % (self.root["vx_rmse"], self.ns.metrics["vx_rmse"], self.root["object_displacement_m"],
                 self.ns.metrics["object_displacement_m"]))


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "namespace_graph", NamespaceGraph, sys.argv)
