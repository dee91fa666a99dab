#!/usr/bin/python3
"""Record a short push through the graph (scenario.launch record:=true), replay the bag into
state_estimator_node and adaptive_force_node alone (launch/replay.launch), and compare: every tick's
replayed body_estimate and adaptive_state equal the recorded ones exactly (same code, same settings, same
inputs, float64 end to end: the replay is deterministic, so the tolerance is zero). The bag must hold every
tick from the first (bag_recorder runs in the graph's nodelet manager: nothing is dropped)."""
import os
import subprocess
import sys
import time
import unittest
from io import BytesIO

import rosbag
import rospy
import rostest
import yaml

import graph_common as gc

OUT = os.path.join(os.environ.get("TMPDIR", "/tmp"), "adaptive_locomanip_rostest", "bag_replay")
SCENARIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "push_5kg_8s.yaml")
TICK_S = 0.001            # controller.yaml dt: one state per ms of sim time
# The run ends when metrics_node has the last state and stops the manager: the recorder's callbacks for the last
# ticks can still be queued then and are lost. Measured: 0-1 ticks at a load of 1.5-7, 7 at a load of 9-10.
END_CUT_MAX_TICKS = 50
# rosbag play rate (of the recording's wall clock): half the speed the graph ran at while recording, for the
# replay's manager on a loaded machine (its inputs come over TCP, 100 messages queued per topic); a dropped
# input shows as a missing tick, never passes unnoticed.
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
        # The replay's outputs recorded inside its nodelet manager (nothing dropped on the way to this test).
        replay_bag = os.path.join(OUT, "replay.bag")
        if os.path.exists(replay_bag):
            os.remove(replay_bag)
        start = time.time()
        with open(os.path.join(OUT, "replay.launch.log"), "w") as log:
            subprocess.run(["roslaunch", "adaptive_locomanip", "replay.launch", "bag:=" + cls.bag_path,
                            "scenario:=" + SCENARIO, "rate:=%g" % REPLAY_RATE, "record_to:=" + replay_bag],
                           stdout=log, stderr=subprocess.STDOUT, timeout=REPLAY_TIMEOUT_S, check=False)
        cls.replay_wall_s = time.time() - start
        cls.replayed = {"body_estimate": {}, "adaptive_state": {}}
        cls.replayed_inputs = 0
        with rosbag.Bag(replay_bag) as bag:
            for topic, msg, _ in bag.read_messages(topics=list(cls.names.values())):
                if topic == cls.names["imu"]:
                    cls.replayed_inputs += 1
                    continue
                key = "body_estimate" if topic == cls.names["body_estimate"] else "adaptive_state"
                cls.replayed[key].setdefault(msg.header.stamp.to_nsec(), content(msg))

    def test_recording_holds_every_tick_from_the_first(self):
        self.assertTrue(self.metrics["completed"], self.metrics.get("error"))
        self.assertFalse(self.metrics["fell"])
        ticks = sorted(set(self.imu_stamps))
        duration = yaml.safe_load(open(SCENARIO))["duration"]
        # Every tick from t = 0, 1 ms apart, up to the end but for what shutdown cuts (END_CUT_MAX_TICKS).
        self.assertEqual(ticks[0], 0)
        self.assertEqual(sorted(set(b - a for a, b in zip(ticks, ticks[1:]))), [round(TICK_S * 1e9)])
        self.assertGreaterEqual(len(ticks), round(duration / TICK_S) + 1 - END_CUT_MAX_TICKS)
        for key in ("body_estimate", "adaptive_state"):
            self.assertGreaterEqual(len(self.recorded[key]), len(ticks) - 1, key)
        print("[metrics] recorded %d states (t = 0 to %.3f s of %.3f)" % (len(ticks), ticks[-1] * 1e-9, duration))

    def test_replay_equals_the_recording(self):
        ticks = round(yaml.safe_load(open(SCENARIO))["duration"] / TICK_S) + 1
        for key in ("body_estimate", "adaptive_state"):
            rec, rep = self.recorded[key], self.replayed[key]
            # a short bag would make the comparison empty
            self.assertGreaterEqual(len(rec), ticks - 1 - END_CUT_MAX_TICKS, key)
            missing = sorted(set(rec) - set(rep))
            self.assertEqual(missing[:5], [], "%s: %d of %d ticks not replayed (the replay got %d of %d imu states)"
                             % (key, len(missing), len(rec), self.replayed_inputs, len(self.imu_stamps)))
            differing = [s for s in rec if rec[s] != rep[s]]
            self.assertEqual(differing[:5], [], "%s: %d ticks differ" % (key, len(differing)))
        print("[metrics] replay: %d body_estimate and %d adaptive_state ticks equal to the recording, byte for "
              "byte (%.1f s wall at rate %g)" % (len(self.recorded["body_estimate"]),
                                                 len(self.recorded["adaptive_state"]), self.replay_wall_s,
                                                 REPLAY_RATE))


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "bag_replay", BagReplay, sys.argv)
