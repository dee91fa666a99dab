#!/usr/bin/python3
"""Faults of the lockstep process graph (scenario.launch nodelets:=false, trot), 1.5 s of sim time in (walking):
- kill -9 of a controller node: the graph does not vanish; the sim holds the robot with the safe stand from the
  next step on (fault_reaction_ms <= 20 of sim time) for fault_hold, the trunk stays up, the safe command asks no
  motor for more than its torque limit, and metrics.json has completed = false with the true cause: the input
  that stopped first, the node that published it, and that its process is gone.
- SIGSTOP of the sim: the controllers report it (one line naming the sim's state topic and the stopped sim), and
  metrics.json says the sim stalled (never that the controller was lost)."""
import os
import re
import signal
import subprocess
import sys
import time
import unittest

import graph_common as gc
import rospy
import rostest
from rosgraph_msgs.msg import Clock

OUT = os.path.join(os.environ.get("TMPDIR", "/tmp"), "adaptive_locomanip_rostest", "controller_killed")
FAULT_AT_SIM_S = 1.5       # trot: walking at 0.3 m/s from t = 1 s
STARTUP_WALL_S = 300.0     # the process graph comes up and runs 1.5 s of sim time well within this
END_WALL_S = 60.0          # after the fault: command_timeout (1 s) or input_timeout (3 s), the record, the shutdown
REACTION_MAX_MS = 20.0     # issue 11: damp or stand within 20 ms of sim time. Measured: 1 ms (the next step).
# Trunk height above the ground during the 0.5 s safe stand: the trot's nominal is 0.30 m, fell is < 0.15 m.
# Measured in every kill below (5 nodes): min 0.255-0.256 m, tilt max 0.037-0.049 rad (2 runs); the stand asked at most
# 14.5-21.8 N m of a motor (limit 33.5); the whole test 113-125 s on the shared 2-core machine.
TRUNK_MIN_M = 0.22
# How the controllers and metrics_node name the sim: its state topics and their publisher's process state.
SIM_TOPICS = ("/a1/imu", "/a1/joint_state", "/a1/foot_forces", "/ground_truth/odom", "/ground_truth/object",
              "/ground_truth/object_contact")

# node -> a topic it publishes (the one the fault report must name)
KILLED = {
    "gait_scheduler_node": ("/gait/schedule", "/desired/state"),
    "state_estimator_node": ("/state_estimator/body",),
    "adaptive_force_node": ("/adaptive/force", "/adaptive/state"),
    "mpc_node": ("/mpc/ground_forces",),
    "leg_controller_node": ("/a1/low_cmd",),
}


class ControllerKilled(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("controller_killed_test", anonymous=True)
        cls.sim_time = [0.0]
        rospy.Subscriber("/clock", Clock, lambda m: cls.sim_time.__setitem__(0, m.clock.to_sec()), queue_size=1)

    def run_fault(self, name, node, sig):
        """Runs trot through the process graph, sends `sig` to `node` at FAULT_AT_SIM_S; returns (metrics,
        launch log text)."""
        out_dir = os.path.join(OUT, name)
        metrics_path = os.path.join(out_dir, "metrics.json")
        if os.path.exists(metrics_path):
            os.remove(metrics_path)
        os.makedirs(OUT, exist_ok=True)
        self.sim_time[0] = 0.0
        log_path = out_dir.rstrip("/") + ".launch.log"
        cmd = ["roslaunch", "adaptive_locomanip", "scenario.launch", "scenario:=" + gc.scenario_path("trot"),
               "out:=" + out_dir, "nodelets:=false"]
        stopped = []
        with open(log_path, "w") as log:
            graph = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
            try:
                deadline = time.time() + STARTUP_WALL_S
                while self.sim_time[0] < FAULT_AT_SIM_S and time.time() < deadline and graph.poll() is None:
                    time.sleep(0.01)
                self.assertGreaterEqual(self.sim_time[0], FAULT_AT_SIM_S, "the graph did not reach the fault time")
                pids = gc.pids_of(node)
                self.assertTrue(pids, "no %s process" % node)
                for pid in pids:
                    os.kill(pid, sig)
                if sig == signal.SIGSTOP:
                    stopped = pids
                gc.wait_for_file(metrics_path, END_WALL_S)
            finally:
                gc.resume_and_wait(graph, stopped, END_WALL_S)
        with open(log_path) as f:
            text = f.read()
        self.assertTrue(os.path.exists(metrics_path), "no metrics.json after the fault; see " + log_path)
        return gc.read_metrics(out_dir), text

    def check_killed(self, node):
        m, _ = self.run_fault(node, node, signal.SIGKILL)
        print("kill -9 %s: %s | reaction %.1f ms, held %.3f s, trunk min %.3f m, tilt max %.3f rad, |tau| asked max "
              "%.1f N m (limit %.1f)" % (node, m.get("error"), m["fault_reaction_ms"], m["fault_held_s"],
                                        m["fault_trunk_height_min_m"], m["fault_tilt_max_rad"],
                                        m["fault_tau_command_max_nm"], m["fault_tau_limit_nm"]))
        self.assertFalse(m["completed"])
        error = m.get("error", "")
        self.assertIn("no LowCmd", error)
        self.assertIn("controller lost", error)
        # The true cause: the input that stopped first is this node's, and its process is gone.
        cause = error.split("; cause: ", 1)[-1]
        self.assertTrue(any(cause.startswith(t + " ") for t in KILLED[node]), cause)
        self.assertIn("/%s (pid " % node, cause)
        self.assertRegex(cause, r"/%s \(pid \d+: gone\)" % node)
        self.assertLessEqual(m["fault_reaction_ms"], REACTION_MAX_MS)
        self.assertGreater(m["fault_reaction_ms"], 0.0)
        self.assertAlmostEqual(m["fault_held_s"], 0.5, places=6)  # ros.yaml sim_node/fault_hold
        self.assertEqual(m["fault_fell"], 0)
        self.assertGreaterEqual(m["fault_trunk_height_min_m"], TRUNK_MIN_M)
        self.assertLessEqual(m["fault_tau_command_max_nm"], m["fault_tau_limit_nm"])
        self.assertFalse(m["fell"])

    def test_kill_mpc_node(self):
        self.check_killed("mpc_node")

    def test_kill_state_estimator_node(self):
        self.check_killed("state_estimator_node")

    def test_kill_leg_controller_node(self):
        self.check_killed("leg_controller_node")

    def test_kill_gait_scheduler_node(self):
        self.check_killed("gait_scheduler_node")

    def test_kill_adaptive_force_node(self):
        self.check_killed("adaptive_force_node")

    def test_stopped_sim_is_reported_not_blamed_on_the_controller(self):
        m, log = self.run_fault("sim_stopped", "sim_node", signal.SIGSTOP)
        print("SIGSTOP sim_node: %s" % m.get("error"))
        self.assertFalse(m["completed"])
        error = m.get("error", "")
        self.assertTrue(error.startswith("stalled: "), error)
        self.assertNotIn("controller lost", error)
        self.assertTrue(any(t + " " in error for t in SIM_TOPICS), error)
        self.assertRegex(error, r"/sim_node \(pid \d+: stopped\)")
        # Each controller node says so in one line naming the sim's state topic.
        lines = [l for l in log.splitlines() if "no input has advanced" in l and "/sim_node (pid" in l]
        self.assertTrue(any("/a1/imu" in l or "/a1/joint_state" in l for l in lines), "\n".join(lines))
        self.assertNotIn("controller lost", log)


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "controller_killed", ControllerKilled, sys.argv)
