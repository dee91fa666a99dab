# Parameters of the ROS node graph itself (not of the controller: config/controller.yaml, config/a1.yaml).
# Loaded in the robot's namespace by launch/sim.launch (the root unless ns:=): each top-level key is a node's
# private namespace.
sim_node:
  real_time_factor: 0.0    # 0 = as fast as lockstep allows; 1 = real time (for watching)
  command_timeout: 1.0     # s (wall) without the LowCmd answering a state: the controller is lost (the safe stand
                           # below, then the run ends with an error); time this process did not run is not counted
  fault_hold: 0.5          # s of sim time the robot is held by the safe stand (joint PD to stand_pose, damping once
                           # fallen) after a lost controller, before the run ends: metrics.json's fault_* keys
  startup_timeout: 60.0    # s (wall) for the graph to connect and answer the first state
  wait_for_metrics: true   # start only once metrics_node is connected (it must see every tick)
  resend_period: 0.5       # s (wall) between re-sends of the first state / a command while the graph connects
  spin_wait: 0.0002        # s (wall) of polling for the LowCmd before sleeping (0: sleep at once)
  robot_graphs: false      # true (robots.launch): the scenario's `robots:`, each robot's topics under /<name>/
graph_manager:
  spin_wait: 0.0002        # s (wall) of polling the callback queue before sleeping (single_thread executor)
mpc_node:
  realtime: false          # true (a1_hardware.launch): the MPC on its own thread, publishing plans (mpc_plan)
  mpc_thread_priority: 60  # real time: SCHED_FIFO of the MPC thread where allowed, below the 1 kHz loop's (70, 80): it
                           # cannot starve it, and no other program preempts it while it holds a lock the loop needs
  mpc_thread_nice: 5       # real time, when SCHED_FIFO is refused: the MPC thread's nice increment (no root needed)
leg_controller_node:
  realtime: false          # true: never waits for the MPC; applies the newest plan at the tick's time (stale: stand)
unitree_bridge_node:
  # The safety layer (BridgeCore: mode machine, watchdogs, limits, power guard) is config/hardware.yaml.
  hardware_config: ""      # path; a1_hardware.launch sets $(find adaptive_locomanip)/config/hardware.yaml
  sim_command_timeout: 0.0 # s; > 0 (link sim only): replaces hardware.yaml's command watchdog, for a host
                           # without a real-time kernel (0: hardware.yaml's 10 ms)
  start_mode: passive      # passive (the real robot: step passive -> stand_up -> walk by ~set_mode) or walk
                           # (link sim only: the simulated A1 is reset standing)
  startup_timeout: 60.0    # s (wall) for the controller to connect and answer the first state
  resend_period: 0.02      # s (wall) between re-sends of the first state while the controller starts (its first MPC solve)
  wait_for_metrics: false  # with a scenario (a1_hardware.launch sets it): start once metrics_node is connected
  realtime_priority: 80    # SCHED_FIFO of the 1 kHz loop where the system allows it (else a warning, normal scheduling)
                           # and mlockall of the process (else a warning, pageable)
  fault_hold: 0.5          # link sim with a scenario: s of robot time the damping after a lost controller (command
                           # watchdog in walk) is recorded before the run ends (metrics.json's fault_* keys, as sim_node's)
state_estimator_node:
  publish_tf: true         # odom -> trunk (REP-105)
  wait_for_forces: true    # lockstep: tick k+1's traction estimate waits for tick k's ground_forces (as the runner);
                           # false (a1_hardware.launch, replay.launch): the newest ones received
metrics_node:
  log_every: 10            # ticks between log.csv rows (as the runner)
  input_timeout: 4.0       # s (wall) without any input advancing: the run ends, "stalled: <where>" (every other node
                           # reports a stall after 3 s, GraphNodelet.h kInputTimeout: their lines come first)
  realtime: false          # true: the real-time graph's metrics (a1_hardware.launch)
  robot_graphs: false      # true (robots.launch): every robot of `robots:`, its inputs under /<name>/
