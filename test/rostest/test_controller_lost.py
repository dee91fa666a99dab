#!/usr/bin/python3
"""A stalled controller: the leg controller process is stopped (SIGSTOP) 1 s of sim time into a trot run
with one process per node. The sim must give the robot a damping-only command within command_timeout, end
the run, and say why in one line: metrics.json has completed = false and the error names the missing LowCmd."""
import os
import signal
import subprocess
import sys
import time
import unittest

import graph_common as gc
import rospy
import rostest
from rosgraph_msgs.msg import Clock

OUT = "/tmp/adaptive_locomanip_rostest/controller_lost"
STALL_AT_SIM_S = 1.0
STARTUP_WALL_S = 300.0   # the process graph comes up and runs 1 s of sim time well within this
END_WALL_S = 60.0        # after the stall: command_timeout (1 s) and the graph's shutdown


def leg_controller_pids():
    out = subprocess.run(["pgrep", "-f", "lib/adaptive_locomanip/leg_controller_node"], capture_output=True,
                         text=True).stdout
    return [int(p) for p in out.split()]


class ControllerLost(unittest.TestCase):
    def test_stalled_leg_controller_ends_the_run(self):
        rospy.init_node("controller_lost_test", anonymous=True)
        out_dir = os.path.join(OUT, "trot")
        metrics_path = os.path.join(out_dir, "metrics.json")
        if os.path.exists(metrics_path):
            os.remove(metrics_path)
        os.makedirs(OUT, exist_ok=True)
        sim_time = [0.0]
        rospy.Subscriber("/clock", Clock, lambda m: sim_time.__setitem__(0, m.clock.to_sec()), queue_size=1)
        cmd = ["roslaunch", "adaptive_locomanip", "scenario.launch", "scenario:=" + gc.scenario_path("trot"),
               "out:=" + out_dir, "nodelets:=false"]
        stalled = []
        with open(out_dir.rstrip("/") + ".launch.log", "w") as log:
            graph = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
            try:
                deadline = time.time() + STARTUP_WALL_S
                while sim_time[0] < STALL_AT_SIM_S and time.time() < deadline and graph.poll() is None:
                    time.sleep(0.05)
                self.assertGreaterEqual(sim_time[0], STALL_AT_SIM_S, "the graph did not reach 1 s of sim time")
                stalled = leg_controller_pids()
                self.assertTrue(stalled, "no leg_controller_node process")
                for pid in stalled:
                    os.kill(pid, signal.SIGSTOP)
                gc.wait_for_file(metrics_path, END_WALL_S)
            finally:
                gc.resume_and_wait(graph, stalled, END_WALL_S)
        self.assertTrue(os.path.exists(metrics_path), "the run did not end after the controller stalled")
        m = gc.read_metrics(out_dir)
        self.assertFalse(m["completed"])
        self.assertIn("no LowCmd", m.get("error", ""))
        self.assertIn("controller lost", m.get("error", ""))
        self.assertFalse(m["fell"])
        self.assertLess(m["sim_time_s"], 5.0)  # stopped soon after the stall, not run on


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "controller_lost", ControllerLost, sys.argv)
