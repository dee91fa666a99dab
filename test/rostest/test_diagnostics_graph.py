#!/usr/bin/python3
"""/diagnostics and /diagnostics_agg on a normal push (push_5kg, 8 s, lockstep): every node of the graph
reports, and at the end of the run every controller status is OK: the input rates (one message per 1 ms
tick of sim time), the estimator, the adaptive estimates (no saturation) and the MPC (no failed solve in any
window, solve times reported); the aggregator shows the robot's group with its parts."""
import sys
import threading
import time
import unittest

import graph_common  # noqa: F401
import rospy
import rostest
import rosgraph_msgs.msg
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

NODES = ["sim_node", "gait_scheduler_node", "state_estimator_node", "adaptive_force_node", "mpc_node",
         "leg_controller_node", "metrics_node"]
END_AT = 7.0  # s of sim time: the scenario ends at 8 s and stops the graph
GRAPH_TIMEOUT_S = 180.0


class DiagnosticsGraph(unittest.TestCase):
    def test_every_node_reports_and_the_run_is_healthy(self):
        lock = threading.Lock()
        statuses = {}   # name -> list of (sim time, level, message, values)
        agg = {}        # name -> last level
        clock = [0.0]

        def on_diag(m):
            with lock:
                for s in m.status:
                    statuses.setdefault(s.name, []).append(
                        (m.header.stamp.to_sec(), s.level, s.message, {kv.key: kv.value for kv in s.values}))

        def on_agg(m):
            with lock:
                for s in m.status:
                    agg[s.name] = (s.level, s.message)

        def on_clock(m):
            clock[0] = m.clock.to_sec()

        subs = [rospy.Subscriber("/diagnostics", DiagnosticArray, on_diag, queue_size=1000),
                rospy.Subscriber("/diagnostics_agg", DiagnosticArray, on_agg, queue_size=100),
                rospy.Subscriber("/clock", rosgraph_msgs.msg.Clock, on_clock, queue_size=10)]
        deadline = time.monotonic() + GRAPH_TIMEOUT_S
        while clock[0] < END_AT:
            self.assertLess(time.monotonic(), deadline, "the graph did not reach t=%.1f" % END_AT)
            time.sleep(0.02)
        for s in subs:
            s.unregister()

        with lock:
            names = sorted(statuses)
            for node in NODES:
                self.assertTrue(any(n.startswith(node + ":") for n in names), "%s never reported: %s" % (node, names))
            # The last report of every controller status is OK.
            for name in names:
                if name.split(":")[0] in NODES:
                    t, level, message, _ = statuses[name][-1]
                    self.assertEqual(level, DiagnosticStatus.OK, "%s at t=%.1f: %s" % (name, t, message))
            mpc = statuses["mpc_node: MPC solve"]
            self.assertGreaterEqual(len(mpc), 3)
            for t, level, message, values in mpc:
                self.assertEqual(level, DiagnosticStatus.OK, "MPC at t=%.1f: %s" % (t, message))
            last = mpc[-1][3]
            self.assertEqual(int(last["failures"]), 0)
            self.assertGreater(int(last["solves"]), 500)  # every 10 ms of sim time for ~7 s
            self.assertGreater(float(last["solve ms p99"]), 0.0)
            print("MPC at t=%.1f: %s" % (mpc[-1][0], last))
            est = statuses["state_estimator_node: estimator health"]
            print("estimator: %s; velocity std max over the run %s m/s" % (
                est[-1][3], max(float(e[3].get("velocity std (m/s)", 0.0)) for e in est)))
            print("adaptive: %s" % statuses["adaptive_force_node: adaptive estimates"][-1][3])
            for part in ["/A1", "/A1/Controller", "/A1/Robot", "/A1/Scenario"]:
                self.assertIn(part, agg, sorted(agg))
            self.assertEqual(agg["/A1/Controller"][0], DiagnosticStatus.OK, agg["/A1/Controller"])
            print("aggregated:", {k: v for k, v in agg.items() if k.count("/") <= 2})


if __name__ == "__main__":
    rospy.init_node("test_diagnostics_graph")
    rostest.rosrun("adaptive_locomanip", "diagnostics_graph", DiagnosticsGraph, sys.argv)
