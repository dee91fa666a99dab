#!/usr/bin/python3
"""The graph comes up and every periodic topic publishes once per 1 ms tick of sim time."""
import sys
import threading
import time
import unittest

import graph_common  # noqa: F401  (puts the package's generated messages on sys.path)
import rospy
import rostest
import rosgraph_msgs.msg
import geometry_msgs.msg
import nav_msgs.msg
import sensor_msgs.msg
from adaptive_locomanip.msg import (AdaptiveStateStamped, BodyEstimate, DesiredState, FootForces, GaitSchedule,
                                    GroundReactionForces, LowCmdStamped, ObjectContact)

TICK_HZ = 1000.0        # control.dt = 1 ms
MIN_RATE_FRACTION = 0.99
WINDOW_DELAY = 0.2      # s of sim time after every subscription of this node is connected
WINDOW_LENGTH = 0.5     # s of sim time measured
TOPICS = {
    "imu": sensor_msgs.msg.Imu, "joint_state": sensor_msgs.msg.JointState, "foot_forces": FootForces,
    "ground_truth": nav_msgs.msg.Odometry, "object_pose": geometry_msgs.msg.PoseStamped,
    "object_contact": ObjectContact,
    "body_estimate": BodyEstimate, "odom": nav_msgs.msg.Odometry, "joint_states": sensor_msgs.msg.JointState,
    "gait_schedule": GaitSchedule, "desired_state": DesiredState,
    "manipulation_force": geometry_msgs.msg.WrenchStamped, "adaptive_state": AdaptiveStateStamped,
    "ground_forces": GroundReactionForces, "low_cmd": LowCmdStamped,
}


class GraphRates(unittest.TestCase):
    def test_every_topic_at_tick_rate(self):
        names = rospy.get_param("~topics")
        stamps = {k: set() for k in TOPICS}
        lock = threading.Lock()  # the callbacks run on rospy's threads while the counts are taken
        subs = []
        for key, msg_type in TOPICS.items():
            def cb(m, key=key):
                with lock:
                    stamps[key].add(m.header.stamp.to_nsec())
            subs.append(rospy.Subscriber(names[key], msg_type, cb, queue_size=100000, tcp_nodelay=True))
        clock = []
        subs.append(rospy.Subscriber("/clock", rosgraph_msgs.msg.Clock, lambda m: clock.append(m.clock.to_sec()),
                                     queue_size=100000))
        deadline = time.monotonic() + 120.0
        while not rospy.is_shutdown() and not clock:
            self.assertLess(time.monotonic(), deadline, "no /clock from the graph")
            time.sleep(0.01)
        # The graph runs as fast as it can: measure only once every subscription is connected, so that a
        # topic whose connection came up late is not counted as silent.
        while not rospy.is_shutdown() and any(sub.get_num_connections() == 0 for sub in subs):
            self.assertLess(time.monotonic(), deadline, "not every topic has a publisher")
            time.sleep(0.01)
        start = clock[-1]
        window = (start + WINDOW_DELAY, start + WINDOW_DELAY + WINDOW_LENGTH)
        while not rospy.is_shutdown() and clock[-1] < window[1] + 0.1:
            self.assertLess(time.monotonic(), deadline, "the graph did not reach sim time %.2f s" % window[1])
            time.sleep(0.01)
        time.sleep(0.5)
        expected = WINDOW_LENGTH * TICK_HZ
        lo, hi = int(window[0] * 1e9), int(window[1] * 1e9)
        for key in TOPICS:
            with lock:
                n = sum(1 for s in stamps[key] if lo <= s < hi)
            print("%-20s %s: %.0f Hz of sim time" % (key, names[key], n / WINDOW_LENGTH))
            self.assertGreaterEqual(n, MIN_RATE_FRACTION * expected, "%s (%s): %d stamps in the window, expected %.0f"
                                    % (key, names[key], n, expected))


if __name__ == "__main__":
    rospy.init_node("test_graph_rates")
    rostest.rosrun("adaptive_locomanip", "graph_rates", GraphRates, sys.argv)
