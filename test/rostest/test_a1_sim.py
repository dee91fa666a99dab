#!/usr/bin/python3
"""a1_hardware.launch: link:=sim pushes a 5 kg box for 8 s in real time (no fall, tracking, completed, the
real-time keys in metrics.json, graph_manager's exit status 0 after it; timing itself is reported, never
asserted: the machine may be loaded); with the MPC's process stopped for 0.25 s mid-push, or killed and
respawned, the leg loop stands within 20 ms of robot time of the MPC's last observation (issue 11), F_b holds
while it stands, and it walks on once plans come again; ns:=r1 runs the same under /r1/; link:=sdk refuses to start without robot_ip:= and, in a build without the SDK, with it."""
import contextlib
import os
import signal
import subprocess
import sys
import time
import unittest

import graph_common as gc  # first: puts the devel space's messages on the path
import rospy
import rostest
from adaptive_locomanip.msg import ControlLoopStats, GroundReactionForces, MpcPlanStamped
from nav_msgs.msg import Odometry
from adaptive_locomanip.srv import SetMode
from std_msgs.msg import Empty, String

OUT = os.path.join(os.environ.get("TMPDIR", "/tmp"), "adaptive_locomanip_rostest", "a1_sim")
LAUNCH_TIMEOUT_S = 300
REFUSE_TIMEOUT_S = 120
# Thresholds of the lockstep push (test_pushing, push_graph: vx_rmse <= 0.05-0.06, pos_err_rmse <= 0.10) over
# this run's window [4, 8] s. Measured in real time on the 2-core development machine, shared with other
# jobs (load 5-6): vx_rmse 0.013-0.022, pos_err_rmse 0.013-0.016, object moved 1.92-1.93 m in 5 runs.
VX_RMSE_MAX = 0.06
POS_ERR_RMSE_MAX = 0.10
OBJECT_MOVED_MIN_M = 1.5   # 0.3 m/s from t = 1 s, the box met at about 1.5 s: about 1.9 m


STALL_AFTER_PERIODS = 3000  # bridge periods (3 s of robot time): walking, against the box
STALL_S = 0.25              # >> control.max_plan_age (0.02 s): the leg loop must stand for about 0.23 s
# While the legs stand the adaptive law holds (AdaptiveStage, BodyEstimate.legs_stood): over the stand, from
# FB_HOLD_DELAY_S after its first tick (the adaptive node learns of it a tick or two after the leg loop, from the
# estimator's copy of the applied forces), F_b moves by at most FB_HOLD_SPREAD_N; and it stays within its largest
# value over the FB_BEFORE_S of robot time before the MPC stopped + FB_MARGIN_N (the law moves on while the legs
# still apply the ageing plan, up to 20 ms: F_b rose 14.2 N above that maximum so in one run of 2026-12-22).
# Without the hold the velocity error alone (K_D 200 x 0.3 m/s) added 60 N at once and the integral wound F_b
# up to its 150 N clamp.
FB_BEFORE_S = 0.5
FB_MARGIN_N = 25.0
FB_HOLD_DELAY_S = 0.003
FB_HOLD_SPREAD_N = 1.0
STAND_TICK_GAP_S = 0.0015  # between two stand ticks of one stand (1 kHz)
STALL_WAIT_S = 300.0
# The respawned MPC: its plans (those that came RESPAWN_GAP_MIN_S of wall time after the kill, longer than a
# process takes to die and be replaced) must bring walking back: the trunk's mean forward velocity over
# RESUME_WINDOW_S of robot time, RESUME_SETTLE_S after its first plan, against the 0.3 m/s command.
RESPAWN_GAP_MIN_S = 0.05
RESUME_SETTLE_S = 0.5
RESUME_WINDOW_S = 1.0
RESUMED_VX_MIN = 0.15


def mpc_node_pids():
    """The mpc_node processes of this test's ROS master (another graph on the machine has its own master)."""
    out = subprocess.run(["pgrep", "-f", "lib/adaptive_locomanip/mpc_node"], capture_output=True, text=True).stdout
    mine = ("ROS_MASTER_URI=" + os.environ.get("ROS_MASTER_URI", "")).encode()
    pids = []
    for p in out.split():
        try:
            with open("/proc/%s/environ" % p, "rb") as f:
                if mine in f.read().split(b"\0"):
                    pids.append(int(p))
        except OSError:
            pass  # gone meanwhile
    return pids


PUSH_SCENARIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "push_5kg_8s.yaml")


def launch(args, timeout):
    cmd = ["roslaunch", "adaptive_locomanip", "a1_hardware.launch"] + args
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=timeout)


def run_dir(name):
    """OUT/<name>, the out:= of one run of the push, without a previous run's metrics.json."""
    out_dir = os.path.join(OUT, name)
    metrics = os.path.join(out_dir, "metrics.json")
    if os.path.exists(metrics):
        os.remove(metrics)
    os.makedirs(OUT, exist_ok=True)
    return out_dir


def bridge_periods():
    """This test's node (started once per process), and a one-element list that follows the bridge's period count
    (/bridge/stats)."""
    rospy.init_node("a1_sim_test", anonymous=True)
    periods = [0]
    rospy.Subscriber("/bridge/stats", ControlLoopStats, lambda m: periods.__setitem__(0, m.ticks), queue_size=1)
    return periods


@contextlib.contextmanager
def push_launch(name, args):
    """a1_hardware.launch link:=sim on the push (out:=OUT/<name>) running meanwhile, its output in
    OUT/<name>.launch.log; interrupted (SIGINT) on the way out if it is still up."""
    cmd = ["roslaunch", "adaptive_locomanip", "a1_hardware.launch", "link:=sim"] + args + [
        "scenario:=" + PUSH_SCENARIO, "out:=" + os.path.join(OUT, name)]
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, name + ".launch.log"), "w") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        try:
            yield proc
        finally:
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
                proc.wait(timeout=60)


class StandRecord:
    """The robot times of the MPC's plans (their observations) and of the leg loop's stand ticks
    (/mpc/ground_forces, safe_stand), and the newest robot time the leg loop answered."""
    def __init__(self):
        self.plans, self.stands, self.newest = [], [], [0.0]
        self.subs = [
            rospy.Subscriber("/mpc/plan", MpcPlanStamped, lambda m: self.plans.append(m.header.stamp.to_sec()),
                             queue_size=100),
            rospy.Subscriber("/mpc/ground_forces", GroundReactionForces, self.on_forces, queue_size=5000,
                             tcp_nodelay=True)]

    def on_forces(self, m):
        t = m.header.stamp.to_sec()
        self.newest[0] = max(self.newest[0], t)
        if m.safe_stand:
            self.stands.append(t)

    def close(self):
        for sub in self.subs:
            sub.unregister()

    def reaction(self):
        """(robot time of the MPC's last observation before its plans stopped, s from it to the first stand)"""
        return gc.stand_reaction(self.plans, self.stands, self.newest[0])


class A1Sim(unittest.TestCase):
    def check_stand_reaction(self, record, what):
        t_stop, reaction = record.reaction()
        print("%s: the MPC's last observation before the gap at t=%.3f, the leg loop stood %s ms after it"
              % (what, t_stop if t_stop is not None else float("nan"),
                 "%.1f" % (reaction * 1e3) if reaction is not None else "never"))
        self.assertIsNotNone(reaction, "the leg loop never stood after the MPC's plans stopped")
        # Issue 11: within 20 ms of robot time of the fault, which came at or after t_stop.
        self.assertLessEqual(reaction, gc.STAND_REACTION_MAX_S + gc.STAMP_TOLERANCE_S)
        return t_stop, reaction

    def run_push_to_end(self, name, args):
        """The push through a1_hardware.launch link:=sim (out:=OUT/<name>) run to its end; asserts metrics.json
        was written; returns roslaunch's result (its output also in OUT/<name>.launch.log)."""
        out_dir = run_dir(name)
        result = launch(["link:=sim"] + args + ["scenario:=" + PUSH_SCENARIO, "out:=" + out_dir], LAUNCH_TIMEOUT_S)
        with open(os.path.join(OUT, name + ".launch.log"), "w") as f:
            f.write(result.stdout)
        self.assertTrue(os.path.exists(os.path.join(out_dir, "metrics.json")),
                        "no metrics.json; launch output in %s/%s.launch.log" % (OUT, name))
        return result

    def signal_mpc_nodes(self, sig):
        """Sends sig to this master's mpc_node processes (at least one must run); returns their pids."""
        pids = mpc_node_pids()
        self.assertTrue(pids, "no mpc_node process")
        for pid in pids:
            os.kill(pid, sig)
        return pids

    def wait_for_periods(self, proc, periods, before):
        """Waits until the bridge has run STALL_AFTER_PERIODS periods (periods[0], from /bridge/stats) while
        the launch `proc` is still up; returns the deadline, for the waits that follow."""
        deadline = time.monotonic() + STALL_WAIT_S
        while periods[0] < STALL_AFTER_PERIODS:
            self.assertIsNone(proc.poll(), "the launch ended before " + before)
            self.assertLess(time.monotonic(), deadline, "the bridge did not reach %d periods" % STALL_AFTER_PERIODS)
            time.sleep(0.01)
        return deadline

    def test_sim_link_pushes_in_real_time(self):
        result = self.run_push_to_end("push", [])
        # After the completed run graph_manager unloads its nodelets and exits 0: it aborted here (exit -6,
        # boost::lock_error) while metrics_node's input watch timer outlived that node's own callback queue.
        self.assertEqual(gc.required_exit_status(result.stdout), 0,
                         "graph_manager's exit status; launch output in %s/push.launch.log" % OUT)
        m = gc.read_metrics(os.path.join(OUT, "push"))
        # Stands without a fault (a plan 20 ms old: a solve of about 10 ms) are reported, not asserted: they
        # depend on the machine's load.
        print("real time: vx_rmse %.4f pos_err_rmse %.4f control_period_p99_ms %.3f (max %.3f) plan_age_ms_p99 %.2f "
              "(max %.2f) stale_plan_ticks %d in %d stands, mpc_solves %d mpc_solve_ms_p99 %.3f (max %.3f)"
              % (m["vx_rmse"], m["pos_err_rmse"], m["control_period_p99_ms"], m["control_period_max_ms"],
                 m["plan_age_ms_p99"], m["plan_age_ms_max"], m["stale_plan_ticks"], m["stale_plan_episodes"],
                 m["mpc_solves"], m["mpc_solve_ms_p99"], m["mpc_solve_ms_max"]))
        self.assertTrue(m["completed"], m.get("error"))
        self.assertFalse(m["fell"])
        self.assertLessEqual(m["vx_rmse"], VX_RMSE_MAX)
        self.assertLessEqual(m["pos_err_rmse"], POS_ERR_RMSE_MAX)
        self.assertGreaterEqual(m["object_displacement_m"], OBJECT_MOVED_MIN_M)
        self.assertGreater(m["mpc_solves"], 0)
        self.assertGreater(m["control_ticks"], 0)
        for key in ("control_period_p99_ms", "plan_age_ms_p99", "stale_plan_ticks", "stale_plan_episodes"):
            self.assertIn(key, m)

    def test_mpc_stall_stands_then_walks_on(self):
        out_dir = run_dir("mpc_stall")
        periods = bridge_periods()
        record = StandRecord()
        self.addCleanup(record.close)
        with push_launch("mpc_stall", ["mpc_process:=true"]) as proc:
            self.wait_for_periods(proc, periods, "the stall")
            pids = self.signal_mpc_nodes(signal.SIGSTOP)
            time.sleep(STALL_S)
            for pid in pids:
                os.kill(pid, signal.SIGCONT)
            proc.wait(timeout=LAUNCH_TIMEOUT_S)
        m = gc.read_metrics(out_dir)
        print("MPC stalled %.2f s: stale_plan_ticks %d, fell %s, vx_rmse %.4f, object moved %.2f m"
              % (STALL_S, m["stale_plan_ticks"], m["fell"], m["vx_rmse"], m["object_displacement_m"]))
        self.assertTrue(m["completed"], m.get("error"))
        self.assertGreater(m["stale_plan_ticks"], 0, "the leg loop never saw a stale plan")
        self.assertFalse(m["fell"])
        # At 20 ms with the adaptive hold (3 runs, 2026-12-22, load 5-10): 398 / 444 / 251 stand ticks (under load
        # the MPC's process needed up to 0.2 s of robot time after SIGCONT for a fresh plan), box 1.71-1.72 m, the
        # stand 20.0 ms after the MPC's last observation, F_b held at 46.9 / 54.5 / 49.4 N (pre-stall max 46.9 /
        # 71.5 / 55.8 N).
        # 67 runs of this case alone (wip/rt4, 2026-12-22, load 3.8-18.7, with the steer's rate returning gradually):
        # 64 passed, box 1.52-1.73 m, never lost; 2 failed at load 10.8 / 15.0 with the MPC's plans late for
        # 1.0-1.5 s after SIGCONT (box 1.41 / 1.30 m), 1 at start-up (the bridge damped at t = 0.07 s, before the stall).
        # Measured in 10 runs (2026-12-22, wip/rtstall2, max_plan_age 0.1 s): 181-254 stand ticks, vx_rmse
        # 0.033-0.066 over [4, 8] s (the recovery included), box moved 1.83-1.91 m. What this caught: the traction
        # estimate read the stand's foot motion as a slip and held F_b at 24 N for seconds after the stall (box
        # 1.0-1.15 m).
        self.assertGreaterEqual(m["object_displacement_m"], OBJECT_MOVED_MIN_M)
        t_stop, reaction = self.check_stand_reaction(record, "MPC stopped")
        # The stand: its ticks from the first on, while they follow each other (a plan from the observations queued
        # during the stop comes stale: the legs stand on past its observation's time).
        onset = t_stop + reaction
        resumed = onset
        for t in sorted(t for t in record.stands if t >= onset):
            if t - resumed > STAND_TICK_GAP_S:
                break
            resumed = t
        f_b = gc.log_column(out_dir, "F_b_x")
        before = [f for t, f in f_b if t_stop - FB_BEFORE_S <= t <= t_stop]
        during = [f for t, f in f_b if onset <= t <= resumed]
        held = [f for t, f in f_b if onset + FB_HOLD_DELAY_S <= t <= resumed]
        self.assertTrue(before and held, "no log.csv rows around the stall")
        print("F_b_x: max %.1f N over the %.1f s before the stall, %.1f-%.1f N while the legs stood (t %.3f-%.3f)"
              % (max(before), FB_BEFORE_S, min(during), max(during), onset, resumed))
        self.assertLessEqual(max(held) - min(held), FB_HOLD_SPREAD_N)
        self.assertLessEqual(max(during), max(before) + FB_MARGIN_N)

    def test_mpc_killed_respawns_and_walks_on(self):
        # kill -9 of the MPC's own process mid-push: roslaunch respawns it (a1_hardware.launch, respawn), the
        # leg loop stands on the stale plan meanwhile (within 20 ms of the killed MPC's last observation), and
        # the new process' plans make it walk on.
        out_dir = run_dir("mpc_killed")
        periods = bridge_periods()
        plans = []   # (robot time of the plan, wall time it came)
        truth = []   # (robot time, vx)
        record = StandRecord()
        self.addCleanup(record.close)
        rospy.Subscriber("/mpc/plan", MpcPlanStamped, lambda m: plans.append((m.header.stamp.to_sec(), time.monotonic())),
                         queue_size=100)
        rospy.Subscriber("/ground_truth/odom", Odometry,
                         lambda m: truth.append((m.header.stamp.to_sec(), m.twist.twist.linear.x)), queue_size=2000)
        with push_launch("mpc_killed", ["mpc_process:=true"]) as proc:
            self.wait_for_periods(proc, periods, "the kill")
            self.signal_mpc_nodes(signal.SIGKILL)
            killed_at = time.monotonic()
            proc.wait(timeout=LAUNCH_TIMEOUT_S)
        m = gc.read_metrics(out_dir)
        before = [p for p in plans if p[1] < killed_at]
        after = [p for p in plans if p[1] > killed_at + RESPAWN_GAP_MIN_S]
        self.assertTrue(before and after, "no plans before the kill or none from the respawned MPC")
        resumed_t = after[0][0]
        gap = resumed_t - before[-1][0]
        walk = [vx for t, vx in truth if resumed_t + RESUME_SETTLE_S <= t <= resumed_t + RESUME_SETTLE_S + RESUME_WINDOW_S]
        vx_mean = sum(walk) / len(walk) if walk else float("nan")
        print("MPC killed: plans stopped for %.2f s of robot time, stale_plan_ticks %d, fell %s, vx mean %.3f m/s over "
              "%.1f s from %.1f s after the first new plan, object moved %.2f m"
              % (gap, m["stale_plan_ticks"], m["fell"], vx_mean, RESUME_WINDOW_S, RESUME_SETTLE_S,
                 m["object_displacement_m"]))
        self.assertTrue(m["completed"], m.get("error"))
        self.assertFalse(m["fell"])
        # Measured in 2 runs (max_plan_age 0.1 s): no plan for 0.95-1.08 s of robot time (the new process'
        # start-up), 855-1086 stand ticks. At 20 ms with the adaptive hold (3 runs, 2026-12-22, load 5-10): no
        # plan for 1.07 / 0.63 / 0.69 s, 1234 / 1240 / 650 stand ticks, the stand 20.0 ms after the last observation.
        self.assertGreater(m["stale_plan_ticks"], 0, "the leg loop never stood on a stale plan")
        self.check_stand_reaction(record, "MPC killed")
        self.assertTrue(walk, "no ground truth after the new MPC's first plan")
        # Measured: 0.41-0.47 m/s (catching up with the desired trajectory after the stand), box moved 1.79-1.94 m;
        # with the adaptive law holding over the stand (F_b no longer wound up): 0.28-0.32 m/s, box 1.46-1.62 m.
        self.assertGreaterEqual(vx_mean, RESUMED_VX_MIN)

    def test_estop_damps_at_once_and_latches(self):
        # The e-stop topic mid-push: the bridge damps that period, says so on /bridge/mode, and refuses walk
        # until a reset to passive (hardware/BridgeCore.h; the protections' own numbers: test_bridge_safety).
        periods = bridge_periods()
        modes = []
        rospy.Subscriber("/bridge/mode", String, lambda m: modes.append(m.data), queue_size=10)
        # Not latched: a latched e-stop would reach every later bridge of this process as it connects.
        estop = rospy.Publisher("/a1/estop", Empty, queue_size=1)
        self.addCleanup(estop.unregister)
        with push_launch("estop", []) as proc:
            deadline = self.wait_for_periods(proc, periods, "the e-stop")
            self.assertTrue(modes and modes[-1].startswith("mode: walk"), modes)
            while estop.get_num_connections() == 0:
                self.assertLess(time.monotonic(), deadline, "the bridge never subscribed to the e-stop")
                time.sleep(0.01)
            estop.publish(Empty())
            deadline = time.monotonic() + 10.0
            while not (modes and modes[-1].startswith("mode: damping (e-stop latched)")):
                self.assertLess(time.monotonic(), deadline, "no damping on /bridge/mode after the e-stop: %s" % modes)
                time.sleep(0.01)
            rospy.wait_for_service("/unitree_bridge_node/set_mode", timeout=10.0)
            set_mode = rospy.ServiceProxy("/unitree_bridge_node/set_mode", SetMode)
            walk = set_mode("walk")
            self.assertFalse(walk.accepted)
            self.assertIn("latched", walk.reason)
            self.assertEqual(walk.mode, "damping")
            self.assertTrue(set_mode("passive").accepted)
            proc.wait(timeout=LAUNCH_TIMEOUT_S)

    def test_sim_link_in_a_namespace(self):
        # ns:=r1 (as scenario.launch's): the graph, its topics and params under /r1/, the run as without it.
        rospy.init_node("a1_sim_test", anonymous=True)
        plans = {"/r1/mpc/plan": 0, "/mpc/plan": 0}
        subs = [rospy.Subscriber(t, MpcPlanStamped, lambda m, t=t: plans.__setitem__(t, plans[t] + 1), queue_size=100)
                for t in plans]
        self.addCleanup(lambda: [sub.unregister() for sub in subs])
        result = self.run_push_to_end("namespace", ["ns:=r1"])
        m = gc.read_metrics(os.path.join(OUT, "namespace"))
        print("ns:=r1: completed %s, fell %s, box %.2f m, plans on /r1/mpc/plan %d, on /mpc/plan %d"
              % (m["completed"], m["fell"], m["object_displacement_m"], plans["/r1/mpc/plan"], plans["/mpc/plan"]))
        self.assertTrue(m["completed"], m.get("error"))
        self.assertFalse(m["fell"])
        self.assertGreaterEqual(m["object_displacement_m"], OBJECT_MOVED_MIN_M)
        self.assertGreater(plans["/r1/mpc/plan"], 0)
        self.assertEqual(plans["/mpc/plan"], 0)
        self.assertIn("process[r1/graph_manager-", result.stdout)  # roslaunch: "process[r1/graph_manager-2]: started"

    def test_sdk_link_needs_robot_ip(self):
        result = launch(["link:=sdk"], REFUSE_TIMEOUT_S)
        self.assertNotEqual(result.returncode, 0, result.stdout)
        self.assertIn("robot_ip", result.stdout)

    @unittest.skipIf(os.environ.get("UNITREE_SDK_DIR"), "a build with the SDK has the sdk link")
    def test_sdk_link_refused_without_sdk_build(self):
        result = launch(["link:=sdk", "robot_ip:=127.0.0.1"], REFUSE_TIMEOUT_S)
        self.assertIn("this build has no unitree_legged_sdk", result.stdout)
        self.assertNotIn("controller up", result.stdout)

    def test_sim_link_stamps_are_ros_time(self):
        # Issue 11: link:=sim is a simulator: /use_sim_time true, the bridge publishes /clock with the sim's time
        # every period, and the estimator's joint_states (robot_state_publisher's input) are stamped in that ROS
        # time: within STAMP_VS_CLOCK_MAX_S of the newest /clock when they arrive (the hand-off's thread publishes
        # /clock within a period or two; the old robot-clock stamps had no /clock at all, ~1.8e9 s from ROS time).
        from rosgraph_msgs.msg import Clock  # here, not at the top: this method is the file's only user
        from sensor_msgs.msg import JointState
        scenario = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "push_5kg_8s.yaml")
        out_dir = os.path.join(OUT, "stamps")
        os.makedirs(OUT, exist_ok=True)
        rospy.init_node("a1_sim_test", anonymous=True)
        clock, worst, counted = [], [0.0], [0]

        def on_joints(m):
            if clock:
                worst[0] = max(worst[0], abs(m.header.stamp.to_sec() - clock[-1]))
                counted[0] += 1
        subs = [rospy.Subscriber("/clock", Clock, lambda m: clock.append(m.clock.to_sec()), queue_size=100000),
                rospy.Subscriber("/joint_states", JointState, on_joints, queue_size=1000)]
        self.addCleanup(lambda: [sub.unregister() for sub in subs])
        result = launch(["link:=sim", "scenario:=" + scenario, "out:=" + out_dir], LAUNCH_TIMEOUT_S)
        with open(os.path.join(OUT, "stamps.launch.log"), "w") as f:
            f.write(result.stdout)
        print("stamps: /clock %d messages, %.3f..%.3f s; joint_states %d, worst |stamp - /clock| %.4f s"
              % (len(clock), clock[0] if clock else float("nan"), clock[-1] if clock else float("nan"), counted[0],
                 worst[0]))
        self.assertTrue(rospy.get_param("/use_sim_time"))
        self.assertTrue(clock, "no /clock")
        self.assertTrue(all(b >= a for a, b in zip(clock, clock[1:])), "/clock went back")
        self.assertGreaterEqual(clock[-1] - clock[0], CLOCK_ADVANCE_MIN_S)
        self.assertGreater(counted[0], 0, "no joint_states after the first /clock")
        self.assertLessEqual(worst[0], STAMP_VS_CLOCK_MAX_S)


# test_sim_link_stamps_are_ros_time: the brief's bound; /clock must cover most of the 8 s run (the test's
# subscriptions may miss its first second while the launch starts).
STAMP_VS_CLOCK_MAX_S = 0.5
CLOCK_ADVANCE_MIN_S = 5.0


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "a1_sim", A1Sim, sys.argv)
