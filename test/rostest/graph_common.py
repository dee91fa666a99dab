"""Helpers of the graph rostests: run a scenario through the graph or the in-process runner, read metrics."""
import json
import os
import subprocess
import sys

# catkin's run_tests runs with the environment cached at the first configure, before the devel space
# existed (PYTHONPATH empty): put the devel space's generated Python messages on the path ourselves.
for _prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
    _site = os.path.join(_prefix, "lib", "python3", "dist-packages")
    if os.path.isdir(os.path.join(_site, "adaptive_locomanip")) and _site not in sys.path:
        sys.path.insert(0, _site)

# Figures that depend on the wall clock (and so differ between two identical runs).
WALL_CLOCK_KEYS = {"wall_time_s", "realtime_factor", "mpc_solve_ms_p50", "mpc_solve_ms_p99", "mpc_solve_ms_max"}
GRAPH_TIMEOUT_S = 600


def package_dir():
    return subprocess.check_output(["rospack", "find", "adaptive_locomanip"], text=True).strip()


def scenario_path(name):
    return os.path.join(package_dir(), "config", "scenarios", name + ".yaml")


def run_graph(scenario, controller, out_dir, nodelets=True, executor="single_thread"):
    """roslaunch scenario.launch (on the test's ROS master); returns metrics.json as a dict."""
    cmd = ["roslaunch", "adaptive_locomanip", "scenario.launch", "scenario:=" + scenario,
           "controller:=" + controller, "out:=" + out_dir, "nodelets:=" + ("true" if nodelets else "false"),
           "executor:=" + executor]
    os.makedirs(os.path.dirname(out_dir.rstrip("/")), exist_ok=True)
    with open(out_dir.rstrip("/") + ".launch.log", "w") as log:
        subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, timeout=GRAPH_TIMEOUT_S, check=False)
    return read_metrics(out_dir)


def runner_binary():
    """The built run_scenario (rosrun would also find scripts/run_scenario and ask which one)."""
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        exe = os.path.join(prefix, "lib", "adaptive_locomanip", "run_scenario")
        if os.access(exe, os.X_OK):
            return exe
    return os.path.join(package_dir(), "scripts", "run_scenario")


def run_runner(scenario, controller, out_dir):
    subprocess.run([runner_binary(), scenario, "--controller", controller, "--out", out_dir, "--quiet"],
                   timeout=GRAPH_TIMEOUT_S, check=True)
    return read_metrics(out_dir)


def read_metrics(out_dir):
    with open(os.path.join(out_dir, "metrics.json")) as f:
        return json.load(f)


def differing_keys(a, b):
    return sorted(k for k in set(a) | set(b) if k not in WALL_CLOCK_KEYS and a.get(k) != b.get(k))
