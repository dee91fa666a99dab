#!/usr/bin/python3
"""`rosparam set` before start changes what the graph does: with controller/adaptive/Gamma_f and Gamma_m
set to 0, push_5kg (8 s) runs with m_hat = theta_hat = 0 throughout and F_b from the PD term alone, while s
leaves the boundary layer (the default gains would adapt: test_reconfigure_graph sees it before its change).
A bad value set the same way stops the graph at start with one line naming the param."""
import csv
import os
import shutil
import subprocess
import sys
import unittest

import graph_common as gc
import rostest

OUT = "/tmp/adaptive_locomanip_rostest/rosparam_graph"
BOUNDARY_LAYER = 0.07  # config/controller.yaml adaptive.boundary_layer (m/s)
CONTACT_FROM = 3.0     # s: the robot reaches the box at about 2 s
BAD_START_TIMEOUT_S = 120


def rosparam(*args):
    subprocess.run(["rosparam"] + list(args), check=True, timeout=60)


def load_controller_params():
    config = os.path.join(gc.package_dir(), "config")
    rosparam("load", os.path.join(config, "controller.yaml"), "controller")
    rosparam("load", os.path.join(config, "a1.yaml"))


def launch(out_dir):
    scenario = os.path.join(gc.package_dir(), "test", "rostest", "scenarios", "push_5kg_8s.yaml")
    shutil.rmtree(out_dir, ignore_errors=True)
    os.makedirs(os.path.dirname(out_dir), exist_ok=True)
    log_path = out_dir + ".launch.log"
    with open(log_path, "w") as log:
        subprocess.run(["roslaunch", "adaptive_locomanip", "scenario.launch", "scenario:=" + scenario,
                        "out:=" + out_dir, "load_params:=false"], stdout=log, stderr=subprocess.STDOUT,
                       timeout=gc.GRAPH_TIMEOUT_S, check=False)
    with open(log_path) as f:
        return f.read()


class RosparamGraph(unittest.TestCase):
    def test_rosparam_set_before_start_changes_the_gains(self):
        load_controller_params()
        rosparam("set", "controller/adaptive/Gamma_f", "0.0")
        rosparam("set", "controller/adaptive/Gamma_m", "0")  # an int on the server: read as 0.0
        out = os.path.join(OUT, "no_adaptation")
        launch(out)
        m = gc.read_metrics(out)
        self.assertTrue(m["completed"], m.get("error"))
        with open(os.path.join(out, "log.csv")) as f:
            rows = [r for r in csv.DictReader(f)]
        self.assertGreater(len(rows), 500)
        for r in rows:
            self.assertEqual(float(r["m_hat"]), 0.0, "m_hat moved at t=%s" % r["t"])
            self.assertEqual(float(r["theta_x"]), 0.0, "theta_hat moved at t=%s" % r["t"])
            self.assertEqual(float(r["theta_y"]), 0.0, "theta_hat moved at t=%s" % r["t"])
        pushing = [r for r in rows if float(r["t"]) > CONTACT_FROM]
        max_s = max(abs(float(r["s_x"])) for r in pushing)
        self.assertGreater(max_s, BOUNDARY_LAYER)
        # F_b = -K_D s alone (K_D 200): the push's force is there, from the PD term.
        mean_fb = sum(float(r["F_b_x"]) for r in pushing) / len(pushing)
        self.assertGreater(mean_fb, 5.0)
        print("Gamma = 0 from rosparam: max |s_x| %.3f m/s, mean F_b_x %.1f N, pos_err_rmse %.3f m"
              % (max_s, mean_fb, m["pos_err_rmse"]))

    def test_a_bad_param_stops_the_graph_naming_it(self):
        load_controller_params()
        rosparam("set", "controller/adaptive/K_D", "-1.0")
        out = os.path.join(OUT, "bad_param")
        log = launch(out)  # returns: the graph stopped instead of running the scenario
        lines = [l for l in log.splitlines() if "param /controller/adaptive/K_D" in l]
        self.assertTrue(lines, log[-3000:])
        self.assertIn("out of range", lines[0])
        print(lines[0])


if __name__ == "__main__":
    rostest.rosrun("adaptive_locomanip", "rosparam_graph", RosparamGraph, sys.argv)
