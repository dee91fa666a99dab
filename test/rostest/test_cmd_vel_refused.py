#!/usr/bin/python3
"""cmd_vel on the gait scheduler: a NaN, an infinite or an out-of-limits command is refused and not echoed
on cmd_vel_ack (which carries only the commands the node took); a valid command is echoed, and after a
refused one the next valid one still is."""
import math
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist

WAIT_S = 2.0          # for an echo that must come (or must not)
CONNECT_S = 60.0      # the node comes up and subscribes


def twist(vx, vy=0.0, yaw_rate=0.0):
    t = Twist()
    t.linear.x, t.linear.y, t.angular.z = vx, vy, yaw_rate
    return t


class CmdVelRefused(unittest.TestCase):
    def setUp(self):
        rospy.init_node("cmd_vel_refused_test", anonymous=True)
        self.acks = []
        rospy.Subscriber("/cmd_vel_ack", Twist, self.acks.append, queue_size=10)
        self.pub = rospy.Publisher("/cmd_vel", Twist, queue_size=10)
        deadline = time.time() + CONNECT_S
        while self.pub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)
        self.assertGreater(self.pub.get_num_connections(), 0, "gait_scheduler_node did not subscribe to /cmd_vel")

    def send(self, msg):
        """Publishes msg; returns the acks that arrived within WAIT_S (beyond a latched one already there)."""
        del self.acks[:]
        self.pub.publish(msg)
        deadline = time.time() + WAIT_S
        while time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.05)
        return list(self.acks)

    def test_bad_commands_are_not_echoed(self):
        acks = self.send(twist(0.3))
        self.assertTrue(any(a.linear.x == 0.3 for a in acks), "a valid command was not echoed")
        for bad in (twist(float("nan")), twist(0.0, float("inf")), twist(0.0, 0.0, -float("inf")),
                    twist(1.4)):  # 1.4 m/s: inside the old limits, beyond the measured ones
            acks = self.send(bad)
            self.assertEqual(acks, [], "refused command echoed: %s" % bad)
        acks = self.send(twist(0.2, 0.1))
        self.assertTrue(any(a.linear.x == 0.2 and a.linear.y == 0.1 for a in acks),
                        "a valid command after refused ones was not echoed")
        self.assertFalse(any(math.isnan(a.linear.x) for a in acks))


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "cmd_vel_refused", CmdVelRefused)
