#!/usr/bin/python3
"""Faults of the real-time graph (a1_hardware.launch link:=sim, push_5kg_8s), each node under test as a process
of its own (processes:=NODE), kill -9 or SIGSTOP 2.5 s in (walking, against the box). The MPC's own faults are
rostest a1_sim's (its plan ages: the leg loop stands, a respawned MPC walks on).
- The leg controller, the estimator, the gait scheduler: no LowCmd reaches the bridge, whose command watchdog
  (sim_command_timeout 18 ms here) damps the robot; the damping is recorded for fault_hold (0.5 s) and the run
  ends: completed false, "controller lost", the cause (the input that stopped first, its node, that node's
  process gone or stopped), the reaction <= 20 ms of robot time, the trunk up, no torque asked over the limit.
- The adaptive force estimator: the MPC waits for its force, so plans stop and the leg loop stands on the
  stale plan once its observation is control.max_plan_age (20 ms) old: the stand comes <= 20 ms of robot time
  after the adaptive node's last F_b (issue 11; no plan is solved from a later observation). The bridge keeps
  getting commands; the run ends when nothing advances after the scenario's end (metrics_node input_timeout):
  "stalled:", naming the adaptive node's topic and process.
- The sim link (unitree_bridge_node, the robot side): the controllers get no state; the record says the robot
  side stalled, naming its process, never a lost controller. (A stopped or killed sim cannot be asked about
  its trunk: nothing is asserted about the robot.)
Measured (commit of this test, 2-core machine at load 6-10, two runs, all 10 cases in 109 s and 103 s, 7-17 s wall
each): reaction 18-19 ms, trunk >= 0.198 m over the 0.5 s of damping, tilt <= 0.157 rad, |tau| asked <= 13.3 N m
(limit 33.5);
adaptive node lost: 5239-5310 stand ticks, no fall (both at max_plan_age 0.1 s). At 20 ms (2026-12-22, three runs): the
stand 20.0 / 17.0 and 16.0 / 16.0 ms after the last F_b (kill / stop, load 5, 10/10 passed) and 17.0 / 1.0 ms (load 10; that run
failed three command-lost cases: two late commands before the fault, two causes named /a1/foot_forces). With the nodes at normal scheduling (no chrt) and a 15 ms
watchdog the start-up alone damped the robot in 3 of 3 tries (16-80 ms gaps between commands)."""
import os
import re
import signal
import subprocess
import sys
import time
import unittest

import graph_common as gc  # first: puts the devel space's messages on the path
import rospy
import rostest
from adaptive_locomanip.msg import ControlLoopStats, GroundReactionForces
from geometry_msgs.msg import WrenchStamped
from std_msgs.msg import String

OUT = os.path.join(os.environ.get("TMPDIR", "/tmp"), "adaptive_locomanip_rostest", "a1_faults")
SCENARIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "push_5kg_8s.yaml")
FAULT_AFTER_PERIODS = 2500   # bridge periods (2.5 s of robot time): walking from 1 s, the box met at about 1.5 s
STARTUP_WALL_S = 300.0
END_WALL_S = 90.0            # after the fault: the hold (0.5 s) or the scenario's end + input_timeout (4 s), the shutdown
# The bridge's command watchdog for these runs: the reaction is this plus one or two periods (measured with
# 15 ms: 17 ms), under issue 11's 20 ms.
COMMAND_TIMEOUT_S = 0.018
# Runs of one case when the bridge damps before the fault (see run_fault); the second attempt's damping fails.
PRE_FAULT_ATTEMPTS = 2
REACTION_MAX_MS = 20.0
# Trunk height above the ground while the bridge damps for 0.5 s (nominal 0.30 m; fell is < 0.15 m). Damping
# (kd 3) lets the robot fold slowly: measured 0.198-0.226 m at the end of the 0.5 s. Known limit: how far it
# folds depends on the gait phase at the fault; on wip/rtstall (2026-12-22, load ~7 with other graphs running)
# one run killed the estimator late (fault at t=3.565 instead of ~2.6) and the trunk reached 0.142 m (fell);
# the same branch's next run: 10/10, 0.196-0.227 m.
TRUNK_MIN_M = 0.15

# node -> the topics the cause may name (any of them: the first that stopped, ties to the earliest stage)
COMMAND_LOST = {
    "leg_controller_node": ("/a1/low_cmd", "/mpc/ground_forces"),
    "state_estimator_node": ("/state_estimator/body",),
    "gait_scheduler_node": ("/gait/schedule", "/desired/state"),
}
ADAPTIVE_TOPICS = ("/adaptive/force", "/adaptive/state")
ROBOT_SIDE_TOPICS = ("/a1/imu", "/a1/joint_state", "/a1/foot_forces", "/ground_truth/odom", "/ground_truth/object",
                     "/ground_truth/object_contact")


class A1Faults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("a1_faults_test", anonymous=True)
        cls.periods = [0]
        cls.modes = []
        rospy.Subscriber("/bridge/stats", ControlLoopStats, lambda m: cls.periods.__setitem__(0, m.ticks), queue_size=1)
        rospy.Subscriber("/bridge/mode", String, lambda m: cls.modes.append(m.data), queue_size=10)

    def run_fault(self, node, sig, extra_args=(), on_attempt=lambda: None):
        """run_fault_once, again once when the bridge damped before the fault: with the short watchdog
        (COMMAND_TIMEOUT_S) a loaded, non-real-time host can leave one late command before the fault, and such
        a run says nothing about the fault's handling. A second damping before the fault fails the test. A graph
        that never reaches the fault fails at once (see run_fault_once)."""
        for attempt in range(PRE_FAULT_ATTEMPTS):
            on_attempt()  # a record of the run the result comes from
            result = self.run_fault_once(node, sig, extra_args, last=attempt + 1 == PRE_FAULT_ATTEMPTS)
            if result is not None:
                return result
            print("%s: the bridge damped before the fault (attempt %d); running it again" % (node, attempt + 1))
        self.fail("unreachable")

    def run_fault_once(self, node, sig, extra_args, last):
        """a1_hardware.launch link:=sim with `node` in its own process, `sig` to it after FAULT_AFTER_PERIODS;
        returns (metrics, launch log text, wall seconds of the run), or None when the bridge damped before the
        fault and this is not the last attempt."""
        name = "%s_%s" % (node, "killed" if sig == signal.SIGKILL else "stopped")
        out_dir = os.path.join(OUT, name)
        metrics_path = os.path.join(out_dir, "metrics.json")
        if os.path.exists(metrics_path):
            os.remove(metrics_path)
        os.makedirs(OUT, exist_ok=True)
        self.periods[0] = 0
        del self.modes[:]
        log_path = out_dir + ".launch.log"
        cmd = ["roslaunch", "adaptive_locomanip", "a1_hardware.launch", "link:=sim", "scenario:=" + SCENARIO,
               "out:=" + out_dir, "processes:=" + node] + list(extra_args)
        stopped = []
        started = time.monotonic()
        with open(log_path, "w") as log:
            graph = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
            try:
                deadline = time.monotonic() + STARTUP_WALL_S
                while self.periods[0] < FAULT_AFTER_PERIODS and time.monotonic() < deadline and graph.poll() is None:
                    time.sleep(0.005)
                # A graph that never reached the fault is not run again: with the leg controller in its own
                # process it had, rarely, not started at all ("no LowCmd for the first state within
                # startup_timeout", /mpc/ground_forces never came; 3 times in about 40 runs on 2026-12-22). The
                # cause: the MPC's one plan for the re-sent first state was published before that process'
                # mpc_plan subscription had connected, and lost; the plan is latched since (mpc_node).
                if not last and [x for x in self.modes if x.startswith("mode: damping")]:
                    print("%s: the bridge damped before the fault (modes %s)" % (node, self.modes[-1:]))
                    graph.send_signal(signal.SIGINT)
                    return None
                self.assertFalse([x for x in self.modes if x.startswith("mode: damping")],
                                 "the bridge damped before the fault (a late command?); see " + log_path)
                self.assertGreaterEqual(self.periods[0], FAULT_AFTER_PERIODS, "the bridge did not reach the fault; see "
                                        + log_path)
                pids = gc.pids_of(node)
                self.assertTrue(pids, "no %s process" % node)
                for pid in pids:
                    os.kill(pid, sig)
                if sig == signal.SIGSTOP:
                    stopped = pids
                gc.wait_for_file(metrics_path, END_WALL_S)
            finally:
                gc.resume_and_wait(graph, stopped, END_WALL_S)
        wall = time.monotonic() - started
        with open(log_path) as f:
            text = f.read()
        self.assertTrue(os.path.exists(metrics_path), "no metrics.json after the fault; see " + log_path)
        return gc.read_metrics(out_dir), text, wall

    def check_command_lost(self, node, sig):
        m, _, wall = self.run_fault(node, sig, ["sim_command_timeout:=%g" % COMMAND_TIMEOUT_S])
        state = "gone" if sig == signal.SIGKILL else "stopped"
        print("%s %s: %s | reaction %.1f ms, held %.3f s, trunk min %.3f m, tilt max %.3f rad, |tau| asked max %.1f "
              "N m (limit %.1f); %.0f s wall" % (
                  "kill -9" if sig == signal.SIGKILL else "SIGSTOP", node, m.get("error"), m["fault_reaction_ms"],
                  m["fault_held_s"], m["fault_trunk_height_min_m"], m["fault_tilt_max_rad"],
                  m["fault_tau_command_max_nm"], m["fault_tau_limit_nm"], wall))
        self.assertFalse(m["completed"])
        error = m.get("error", "")
        self.assertIn("controller lost", error)
        self.assertIn("no LowCmd", error)
        cause = error.split("; cause: ", 1)[-1]
        self.assertTrue(any(cause.startswith(t + " ") for t in COMMAND_LOST[node]), cause)
        self.assertRegex(cause, r"/%s \(pid \d+: %s\)" % (node, state))
        self.assertGreater(m["fault_reaction_ms"], 0.0)
        self.assertLessEqual(m["fault_reaction_ms"], REACTION_MAX_MS)
        self.assertGreaterEqual(m["fault_held_s"], 0.5 - 1e-6)  # ros.yaml unitree_bridge_node/fault_hold
        self.assertEqual(m["fault_fell"], 0)
        self.assertGreaterEqual(m["fault_trunk_height_min_m"], TRUNK_MIN_M)
        self.assertLessEqual(m["fault_tau_command_max_nm"], m["fault_tau_limit_nm"])
        self.assertFalse(m["fell"])

    def check_adaptive_lost(self, sig):
        node = "adaptive_force_node"
        # Subscribed for these two cases only: two more 1 kHz TCP subscribers of the graph's callback thread.
        f_b, stands, newest = [], [], [0.0]

        def clear():
            del f_b[:], stands[:]
            newest[0] = 0.0

        def on_forces(msg):
            t = msg.header.stamp.to_sec()
            newest[0] = max(newest[0], t)
            if msg.safe_stand:
                stands.append(t)
        subs = [rospy.Subscriber("/adaptive/force", WrenchStamped, lambda msg: f_b.append(msg.header.stamp.to_sec()),
                                 queue_size=5000, tcp_nodelay=True),
                rospy.Subscriber("/mpc/ground_forces", GroundReactionForces, on_forces, queue_size=5000,
                                 tcp_nodelay=True)]
        try:
            m, _, wall = self.run_fault(node, sig, on_attempt=clear)
        finally:
            for sub in subs:
                sub.unregister()
        state = "gone" if sig == signal.SIGKILL else "stopped"
        t_stop, reaction = gc.stand_reaction(f_b, stands, newest[0])
        print("%s %s: %s | stale_plan_ticks %d, fell %s, last F_b t=%s, stood %s ms after it; %.0f s wall" % (
            "kill -9" if sig == signal.SIGKILL else "SIGSTOP", node, m.get("error"), m["stale_plan_ticks"], m["fell"],
            "%.3f" % t_stop if t_stop is not None else "none",
            "%.1f" % (reaction * 1e3) if reaction is not None else "never", wall))
        self.assertIsNotNone(reaction, "the leg loop never stood after the adaptive node's F_b stopped")
        self.assertLessEqual(reaction, gc.STAND_REACTION_MAX_S + gc.STAMP_TOLERANCE_S)
        self.assertFalse(m["completed"])
        error = m.get("error", "")
        self.assertTrue(error.startswith("stalled: "), error)
        self.assertTrue(any(t + " " in error for t in ADAPTIVE_TOPICS), error)
        self.assertRegex(error, r"/%s \(pid \d+: %s\)" % (node, state))
        self.assertGreater(m["stale_plan_ticks"], 0, "the leg loop never stood on the stale plan")
        self.assertFalse(m["fell"])

    def check_robot_side_lost(self, sig):
        node = "unitree_bridge_node"
        m, log, wall = self.run_fault(node, sig)
        state = "gone" if sig == signal.SIGKILL else "stopped"
        print("%s %s: %s; %.0f s wall" % ("kill -9" if sig == signal.SIGKILL else "SIGSTOP", node, m.get("error"), wall))
        self.assertFalse(m["completed"])
        error = m.get("error", "")
        self.assertTrue(error.startswith("stalled: "), error)
        self.assertNotIn("controller lost", error)
        self.assertTrue(any(t + " " in error for t in ROBOT_SIDE_TOPICS), error)
        self.assertRegex(error, r"/%s \(pid \d+: %s\)" % (node, state))

    def test_kill_leg_controller_node(self):
        self.check_command_lost("leg_controller_node", signal.SIGKILL)

    def test_stop_leg_controller_node(self):
        self.check_command_lost("leg_controller_node", signal.SIGSTOP)

    def test_kill_state_estimator_node(self):
        self.check_command_lost("state_estimator_node", signal.SIGKILL)

    def test_stop_state_estimator_node(self):
        self.check_command_lost("state_estimator_node", signal.SIGSTOP)

    def test_kill_gait_scheduler_node(self):
        self.check_command_lost("gait_scheduler_node", signal.SIGKILL)

    def test_stop_gait_scheduler_node(self):
        self.check_command_lost("gait_scheduler_node", signal.SIGSTOP)

    def test_kill_adaptive_force_node(self):
        self.check_adaptive_lost(signal.SIGKILL)

    def test_stop_adaptive_force_node(self):
        self.check_adaptive_lost(signal.SIGSTOP)

    def test_kill_sim_link(self):
        self.check_robot_side_lost(signal.SIGKILL)

    def test_stop_sim_link(self):
        self.check_robot_side_lost(signal.SIGSTOP)


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "a1_faults", A1Faults, sys.argv)
