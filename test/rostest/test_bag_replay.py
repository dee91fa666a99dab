#!/usr/bin/python3
"""Record a short push through the graph (scenario.launch record:=true), replay the bag into
state_estimator_node and adaptive_force_node alone (launch/replay.launch), and compare: every tick's
replayed body_estimate and adaptive_state equal the recorded ones exactly (same code, same settings, same
inputs, float64 end to end: the replay is deterministic, so the tolerance is zero). The bag must hold every
tick from the first (bag_recorder runs in the graph's nodelet manager: nothing is dropped)."""
import os
import subprocess
import sys
import threading
import time
import unittest
from io import BytesIO

import rosbag
import rospy
import rostest
import yaml

import graph_common as gc

from adaptive_locomanip.msg import AdaptiveStateStamped, BodyEstimate

OUT = "/tmp/adaptive_locomanip_rostest/bag_replay"
SCENARIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "push_5kg_8s.yaml")
TICK_S = 0.001            # controller.yaml dt: one state per ms of sim time
# rosbag play rate: the graph ran at several times real time while recording; half that rate leaves this
# test's Python subscribers room (a dropped message would show as a missing tick, never pass unnoticed).
REPLAY_RATE = 0.5
REPLAY_TIMEOUT_S = 300


def content(msg):
    """The message's bytes without its header's seq (a publisher's counter)."""
    msg.header.seq = 0
    buf = BytesIO()
    msg.serialize(buf)
    return buf.getvalue()


class BagReplay(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_bag_replay")
        topics = yaml.safe_load(open(os.path.join(gc.package_dir(), "config", "topics.yaml")))["topics"]
        cls.names = {k: "/" + topics[k] for k in ("imu", "body_estimate", "adaptive_state")}
        out = os.path.join(OUT, "record")
        cls.bag_path = os.path.join(out, "graph.bag")
        if os.path.exists(cls.bag_path):
            os.remove(cls.bag_path)
        os.makedirs(OUT, exist_ok=True)
        with open(out + ".launch.log", "w") as log:
            subprocess.run(["roslaunch", "adaptive_locomanip", "scenario.launch", "scenario:=" + SCENARIO,
                            "out:=" + out, "record:=true"], stdout=log, stderr=subprocess.STDOUT,
                           timeout=gc.GRAPH_TIMEOUT_S, check=False)
        cls.metrics = gc.read_metrics(out)
        cls.recorded = {"body_estimate": {}, "adaptive_state": {}}
        cls.imu_stamps = []
        with rosbag.Bag(cls.bag_path) as bag:
            for topic, msg, _ in bag.read_messages(topics=list(cls.names.values())):
                stamp = msg.header.stamp.to_nsec()
                if topic == cls.names["imu"]:
                    cls.imu_stamps.append(stamp)
                    continue
                key = "body_estimate" if topic == cls.names["body_estimate"] else "adaptive_state"
                cls.recorded[key].setdefault(stamp, content(msg))  # a repeated first tick: the same content
        cls.replayed = {"body_estimate": {}, "adaptive_state": {}}
        lock = threading.Lock()

        def keep(key):
            def cb(msg):
                with lock:
                    cls.replayed[key].setdefault(msg.header.stamp.to_nsec(), content(msg))
            return cb
        subs = [rospy.Subscriber(cls.names["body_estimate"], BodyEstimate, keep("body_estimate"), queue_size=None),
                rospy.Subscriber(cls.names["adaptive_state"], AdaptiveStateStamped, keep("adaptive_state"),
                                 queue_size=None)]
        want = {k: len(v) for k, v in cls.recorded.items()}
        start = time.time()
        with open(os.path.join(OUT, "replay.launch.log"), "w") as log:
            proc = subprocess.Popen(["roslaunch", "adaptive_locomanip", "replay.launch", "bag:=" + cls.bag_path,
                                     "scenario:=" + SCENARIO, "rate:=%g" % REPLAY_RATE, "exit_at_end:=false"],
                                    stdout=log, stderr=subprocess.STDOUT)
            while time.time() - start < REPLAY_TIMEOUT_S:
                with lock:
                    if all(len(cls.replayed[k]) >= n for k, n in want.items()):
                        break
                time.sleep(0.5)
            time.sleep(1.0)  # anything still in flight
            proc.terminate()
            proc.wait(timeout=30)
        cls.replay_wall_s = time.time() - start
        for s in subs:
            s.unregister()

    def test_recording_holds_every_tick_from_the_first(self):
        self.assertTrue(self.metrics["completed"], self.metrics.get("error"))
        self.assertFalse(self.metrics["fell"])
        ticks = sorted(set(self.imu_stamps))
        duration = yaml.safe_load(open(SCENARIO))["duration"]
        self.assertEqual(ticks[0], 0)
        self.assertEqual(len(ticks), round(duration / TICK_S) + 1)
        # the last state closes the metrics and the graph ends: its outputs may not reach the bag
        self.assertGreaterEqual(len(self.recorded["body_estimate"]), len(ticks) - 1)
        self.assertGreaterEqual(len(self.recorded["adaptive_state"]), len(ticks) - 1)

    def test_replay_equals_the_recording(self):
        ticks = round(yaml.safe_load(open(SCENARIO))["duration"] / TICK_S) + 1
        for key in ("body_estimate", "adaptive_state"):
            rec, rep = self.recorded[key], self.replayed[key]
            self.assertGreaterEqual(len(rec), ticks - 1, key)  # a short bag would make the comparison empty
            missing = sorted(set(rec) - set(rep))
            self.assertEqual(missing[:5], [], "%s: %d of %d ticks not replayed" % (key, len(missing), len(rec)))
            differing = [s for s in rec if rec[s] != rep[s]]
            self.assertEqual(differing[:5], [], "%s: %d ticks differ" % (key, len(differing)))
        print("[metrics] replay: %d body_estimate and %d adaptive_state ticks equal to the recording, byte for "
              "byte (%.1f s wall at rate %g)" % (len(self.recorded["body_estimate"]),
                                                 len(self.recorded["adaptive_state"]), self.replay_wall_s,
                                                 REPLAY_RATE))


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "bag_replay", BagReplay, sys.argv)
