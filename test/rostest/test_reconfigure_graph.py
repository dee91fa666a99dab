#!/usr/bin/python3
"""Live reconfiguration through dynamic_reconfigure, on push_5kg (8 s, a quarter of real time):
- a bad gain is refused with the core's reason and the previous values are kept and sent back;
- Gamma_f = Gamma_m = 0 before the box (the Python client, dynparam's library): theta_hat and m_hat stay
  where they were for the rest of the push, although s leaves the boundary layer (the laws would have
  moved them: theta_hat reaches ~5.5 kg by 7 s with the default gains, test_diagnostics_graph);
- `rosrun dynamic_reconfigure dynparam set /gait_scheduler_node '{max_abs_vx: 0.15}'` once the 0.3 m/s
  command is on: the command is capped to 0.15 and the desired velocity follows at control.max_accel."""
import os
import subprocess
import sys
import threading
import time
import unittest

import graph_common as gc  # also puts the package's generated messages on sys.path
import dynamic_reconfigure.client
import rospy
import rostest
from adaptive_locomanip.msg import AdaptiveStateStamped, DesiredState

BOUNDARY_LAYER = 0.07  # config/controller.yaml adaptive.boundary_layer (m/s)
LAMBDA = 2.0           # config/controller.yaml adaptive.lambda
COMMAND_AT = 1.0       # s: the scenario's 0.3 m/s command starts (push_5kg_8s.yaml)
NEW_MAX_VX = 0.15      # m/s, below the scenario's 0.3
MAX_ACCEL = 1.0        # config/controller.yaml control.max_accel (m/s^2): 0.3 -> 0.15 takes 0.15 s
END_AT = 7.3           # s of sim time: the last checks (the scenario ends at 8 s)
GRAPH_TIMEOUT_S = 180.0
# A quarter of real time: dynparam (a Python program) took 4-11 s of wall clock to start and set on this
# loaded 2-core machine (measured at 0.5: it landed 5.5 s of sim time after it was started), and the cap
# must land well before the end of the 8 s scenario.
REAL_TIME_FACTOR = 0.25
OUT = "/tmp/adaptive_locomanip_rostest/reconfigure_graph"


def start_graph():
    scenario = os.path.join(gc.package_dir(), "test", "rostest", "scenarios", "push_5kg_8s.yaml")
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    log = open(OUT + ".launch.log", "w")
    return subprocess.Popen(["roslaunch", "adaptive_locomanip", "sim.launch", "scenario:=" + scenario, "out:=" + OUT,
                             "rviz:=false", "real_time_factor:=%g" % REAL_TIME_FACTOR], stdout=log, stderr=subprocess.STDOUT)


def dynparam_set(node, values):
    """The user's command line: rosrun dynamic_reconfigure dynparam set NODE '{...}'. dynparam starts with
    `env python3`: Debian's python3 first (a pyenv python3 lacks the ROS modules), as the Makefile does."""
    env = dict(os.environ, PATH="/usr/bin:" + os.environ.get("PATH", ""))
    subprocess.run(["rosrun", "dynamic_reconfigure", "dynparam", "set", node, values], check=True, timeout=60, env=env)


class ReconfigureGraph(unittest.TestCase):
    def test_live_reconfigure_changes_behaviour(self):
        topics = rospy.get_param("~topics")
        lock = threading.Lock()
        adaptive, desired = [], []

        def on_adaptive(m):
            with lock:
                adaptive.append((m.header.stamp.to_sec(), m.m_hat, m.theta_hat.x, m.theta_hat.y, m.s.x))

        def on_desired(m):
            with lock:
                desired.append((m.header.stamp.to_sec(), m.command.x, m.heading_velocity.x))

        subs = [rospy.Subscriber(topics["adaptive_state"], AdaptiveStateStamped, on_adaptive, queue_size=100000),
                rospy.Subscriber(topics["desired_state"], DesiredState, on_desired, queue_size=100000)]

        def now():
            with lock:
                return adaptive[-1][0] if adaptive else -1.0

        graph = start_graph()
        self.addCleanup(graph.wait, GRAPH_TIMEOUT_S)
        deadline = time.monotonic() + GRAPH_TIMEOUT_S
        while now() < 0.0:
            self.assertLess(time.monotonic(), deadline, "no adaptive_state from the graph")
            time.sleep(0.01)

        # A refused request: the core's reason comes back, and the previous (loaded) values stay.
        client = dynamic_reconfigure.client.Client("/adaptive_force_node", timeout=30)
        loaded = client.get_configuration(timeout=30)
        self.assertEqual(loaded["lambda"], LAMBDA)
        reply = client.update_configuration({"lambda": -1.0, "K_D": 123.0})
        self.assertEqual(reply["lambda"], LAMBDA)
        self.assertEqual(reply["K_D"], loaded["K_D"])  # the whole request is refused, not only lambda
        self.assertTrue(reply["result"].startswith("refused: adaptive.lambda"), reply["result"])

        # The MPC's weights: a bad one refused by name, a good one applied (the solve is unit-tested).
        mpc = dynamic_reconfigure.client.Client("/mpc_node", timeout=30)
        mpc_loaded = mpc.get_configuration(timeout=30)
        reply = mpc.update_configuration({"R": 0.0})
        self.assertEqual(reply["R"], mpc_loaded["R"])
        self.assertTrue(reply["result"].startswith("refused: mpc.R"), reply["result"])
        reply = mpc.update_configuration({"Q_pz": mpc_loaded["Q_pz"] * 1.2})
        self.assertEqual(reply["result"], "applied")

        # Adaptation off before the box (reached at ~2 s), through the Python client (dynparam's own).
        reply = client.update_configuration({"Gamma_f": 0.0, "Gamma_m": 0.0})
        t_gains = now()
        self.assertEqual(reply["result"], "applied")
        self.assertLess(t_gains, 1.8, "the gains came too late to test a push without adaptation")

        # The velocity limit through the command line, once the 0.3 m/s command is on (t = 1 s). dynparam
        # is a Python program that takes seconds to start: it lands when it lands, t_limit.
        while now() < COMMAND_AT:
            self.assertLess(time.monotonic(), deadline)
            time.sleep(0.01)
        with lock:
            t_request = desired[-1][0]
        dynparam_set("/gait_scheduler_node", "{max_abs_vx: %g}" % NEW_MAX_VX)

        while now() < END_AT:
            self.assertLess(time.monotonic(), deadline)
            time.sleep(0.01)
        for s in subs:
            s.unregister()
        graph.wait(GRAPH_TIMEOUT_S)
        self.assertTrue(gc.read_metrics(OUT)["completed"])
        with lock:
            adaptive_after = [a for a in adaptive if a[0] > t_gains + 0.01]
            walking = [d for d in desired if d[0] > COMMAND_AT]

        # The estimates are frozen from the next tick on ...
        self.assertGreater(len(adaptive_after), 1000)
        first = adaptive_after[0]
        for a in adaptive_after:
            self.assertEqual(a[1:4], first[1:4], "m_hat/theta_hat moved at t=%.3f after Gamma = 0" % a[0])
        # ... although the push drives s beyond the boundary layer (the laws would have integrated it).
        max_s = max(abs(a[4]) for a in adaptive_after)
        self.assertGreater(max_s, BOUNDARY_LAYER)
        print("t_gains %.3f: m_hat %.4f theta_hat (%.4f, %.4f) kept; max |s_x| after %.3f m/s"
              % (t_gains, first[1], first[2], first[3], max_s))

        # The command was 0.3 and is capped to the new limit at one tick (t_limit), after the request; the
        # desired velocity follows at max_accel. (This node's stamps lag the graph's a little: the tick is
        # found in the data, not from the time dynparam returned.)
        capped = [i for i, d in enumerate(walking) if d[1] != 0.3]
        self.assertTrue(capped, "the command was never capped")
        t_limit = walking[capped[0]][0]
        self.assertGreaterEqual(t_limit, t_request)
        self.assertLess(t_limit, END_AT - 1.0, "dynparam came too late to see the cap")
        self.assertTrue(all(d[1] == 0.3 for d in walking[:capped[0]]))
        self.assertTrue(all(abs(d[1] - NEW_MAX_VX) < 1e-12 for d in walking[capped[0]:]),
                        "the command changed again after the cap")
        settled = [d for d in walking if d[0] > t_limit + (0.3 - NEW_MAX_VX) / MAX_ACCEL + 0.05]
        self.assertGreater(len(settled), 1000)
        self.assertTrue(all(abs(d[2] - NEW_MAX_VX) < 1e-9 for d in settled), max(d[2] for d in settled))
        print("requested at t=%.3f, capped at t=%.3f: command %.3f, heading velocity %.4f at t=%.3f"
              % (t_request, t_limit, walking[capped[0]][1], settled[-1][2], settled[-1][0]))

if __name__ == "__main__":
    rospy.init_node("test_reconfigure_graph")
    rostest.rosrun("adaptive_locomanip", "reconfigure_graph", ReconfigureGraph, sys.argv)
