"""Helpers of the graph rostests: run a scenario through the graph or the in-process runner, read metrics."""
import json
import os
import re
import signal
import subprocess
import sys
import time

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


# roslaunch's report of a required node that ended (roslaunch/pmon.py): "REQUIRED process [NAME-N] has died!"
# then "process has finished cleanly" (exit status 0) or "process has died [pid P, exit code C, ...".
_REQUIRED_EXIT = re.compile(r"REQUIRED process \[([^\]]+)-\d+\] has died!\s*"
                            r"(?:\x1b\[[0-9;]*m)?(process has finished cleanly|process has died \[pid \d+, exit code (-?\d+))")


def required_exit_status(launch_output, node="graph_manager"):
    """The exit status of required node `node` (its name without roslaunch's -N) as roslaunch reported it in
    launch_output (a launch's stdout and stderr); None when roslaunch reported no end of it (e.g. it was
    killed at shutdown because another node ended the launch)."""
    for m in _REQUIRED_EXIT.finditer(launch_output):
        if m.group(1) == node:
            return 0 if m.group(3) is None else int(m.group(3))
    return None


def launch_output(out_dir):
    """What run_graph's roslaunch printed (its log next to out_dir)."""
    with open(out_dir.rstrip("/") + ".launch.log") as f:
        return f.read()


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


def tf_transforms(raw, cache):
    """The transforms of a /tf or /tf_static message taken as rospy.AnyMsg. tf2_msgs has no Python package
    among the build's Debian dependencies: its class is made once from the definition the publisher sends (as
    rosbag does) and kept in cache["tf_class"]."""
    if cache.get("tf_class") is None:
        import genpy.dynamic
        header = raw._connection_header
        cache["tf_class"] = genpy.dynamic.generate_dynamic(header["type"], header["message_definition"])[header["type"]]
    return cache["tf_class"]().deserialize(raw._buff).transforms


def wait_for_file(path, timeout_s):
    """Waits up to timeout_s for path to appear, then 0.5 s more (metrics.json is written in one go)."""
    deadline = time.time() + timeout_s
    while not os.path.exists(path) and time.time() < deadline:
        time.sleep(0.1)
    time.sleep(0.5)


def resume_and_wait(graph, stopped_pids, timeout_s):
    """SIGCONT for the processes a test stopped (those still there), then the graph's end (killed after timeout_s)."""
    for pid in stopped_pids:
        try:
            os.kill(pid, signal.SIGCONT)
        except ProcessLookupError:
            pass
    try:
        graph.wait(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        graph.kill()
        graph.wait()


def pids_of(node):
    """The pids of the processes running the package's executable `node` (pgrep on its path)."""
    out = subprocess.run(["pgrep", "-f", "lib/adaptive_locomanip/" + node], capture_output=True, text=True).stdout
    return [int(p) for p in out.split()]


# Issue 11: a killed or stalled controller node -> the robot stands (or damps) within 20 ms of robot time.
STAND_REACTION_MAX_S = 0.020
STAMP_TOLERANCE_S = 1e-6


def stand_reaction(input_stamps, stand_stamps, end):
    """How soon, in robot time, the leg loop stood after an input stopped: (t_stop, reaction s or None).
    input_stamps: the robot times of the stopped input's messages (an MPC plan's observation, F_b's tick);
    t_stop is the newest of them before their longest silence, the silence running to `end` (the newest robot
    time seen) if they never came back. Nothing after a fault is stamped with a later time, so t_stop is at or
    before the fault and the reaction returned is at least the reaction to the fault itself. stand_stamps: the
    robot times of the leg loop's stand ticks (ground_forces.safe_stand); the reaction is the first after
    t_stop minus t_stop."""
    stamps = sorted(input_stamps)
    if not stamps:
        return None, None
    silences = [(b - a, a) for a, b in zip(stamps, stamps[1:])] + [(end - stamps[-1], stamps[-1])]
    t_stop = max(silences)[1]
    after = [t for t in stand_stamps if t > t_stop]
    return t_stop, (min(after) - t_stop if after else None)


def log_column(out_dir, name, log="log.csv"):
    """(t, value) of one column of a run's log.csv."""
    with open(os.path.join(out_dir, log)) as f:
        header = f.readline().strip().split(",")
        i, ti = header.index(name), header.index("t")
        rows = []
        for line in f:
            v = line.strip().split(",")
            rows.append((float(v[ti]), float(v[i])))
    return rows
