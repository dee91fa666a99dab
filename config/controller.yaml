# Controller gains and settings (the robot's physical values live in config/a1.yaml).
# A scenario's `controller:` section overrides any key here with the same nesting.
control:
  dt: 0.001                 # s, leg-control tick (1 kHz, lockstep with the sim)
  mpc_period: 0.01          # s of sim time between MPC solves. The forces are held in between, without feedback:
                            # at 0.015-0.03 s an A1 without joint damping (the vendor's description) falls
                            # while standing, in a growing roll oscillation; at 0.01 s it stands and trots
  body_height: 0.3          # m, desired trunk height (paper Sec. II)
  startup_time: 0.5         # s standing in place (four-leg stance) before the gait starts
  max_position_error: 0.1   # m; the MPC's reference anchor is re-set to at most this far from the robot and
                            # moves on with the desired velocity from there (Cheetah-Software,
                            # user/MIT_Controller/Controllers/convexMPC/ConvexMPCLocomotion.cpp: max_pos_error = .1)
  max_plan_age: 0.02        # s of robot time, real-time mode only: the leg loop applies the newest MPC plan at the
                            # current time within it while its observation is younger than this; from the tick it
                            # is this old (the MPC, or an input it waits for, stopped, was killed or stalled: a
                            # plan is never solved from an observation after the fault) safety's joint-PD stand.
                            # Issue 11: stand within 20 ms of robot time of the fault. Plans come every mpc_period
                            # and are then 2-5 ms old (the solve): measured plan age p99 12-13 ms, max 19 ms
                            # (push_5kg in real time, load 4-7 on 2 cores; README "Real-time mode")
  max_failed_solves: 3      # a failed MPC solve is counted and the previous solution, shifted to the current time,
                            # is applied; this many failed solves in a row (3 x mpc_period = 0.03 s, well inside
                            # the 0.4 s horizon) or a shift past the horizon: safety's joint-PD stand until a
                            # solve succeeds
  max_accel: 1.0            # m/s^2, the desired velocity approaches the command at most this fast
  max_yaw_accel: 2.0        # rad/s^2

gaits:
  trot:  {period: 0.4, duty: 0.5, offset: [0.0, 0.5, 0.5, 0.0]}
  stand: {period: 0.4, duty: 1.0, offset: [0.0, 0.0, 0.0, 0.0]}

swing:
  height: 0.08              # m, apex clearance (DRCL)
  raibert_gain: 0.5         # foothold = hip + v T_stance / 2 + k (v - v_des)   (Raibert + velocity feedback)
  velocity_feedback: 0.03   # s, k above
  max_step: 0.2             # m, clamp of the foothold offset from the hip
  kp: [40.0, 40.0, 40.0]    # N m/rad, joint PD for swing legs (hip, thigh, calf)
  kd: [1.5, 1.5, 1.5]       # N m s/rad
stance:
  kd: [0.5, 0.5, 0.5]       # N m s/rad, the stance legs' own damping towards a world-fixed foot, under the
                            # MPC's feed-forward torques. Nothing cancels the joints' own damping or
                            # friction (unknown on a real robot; a1.yaml's values are for the sim only).

mpc:
  horizon: 10
  dt: 0.04                  # s per horizon step (10 x 0.04 s, DRCL)
  # Q in the paper's state order: p (x y z), Theta (roll pitch yaw), p_dot, omega, |g|
  Q: [20.0, 20.0, 50.0,  30.0, 30.0, 50.0,  2.0, 2.0, 2.0,  1.0, 1.0, 2.0,  0.0]
  R: 1.0e-5
  mu: 0.5                   # friction coefficient assumed by the MPC (Cheetah 0.4, DRCL 0.2; 0.4 cannot push 7 kg)
  # square: |fx|, |fy| <= mu fz each, Cheetah-Software's convex MPC (convexMPC/SolverMPC.cpp), reaching
  # 1.41 mu fz on a diagonal; inscribed: |fx| + |fy| <= mu fz, inside the cone of mu in every direction
  # (wip/friction2); octagon: n_k . (fx, fy) <= mu cos(22.5 deg) fz for the eight normals at 22.5 + 45 k deg,
  # its vertices on the cone at 0, 45, ..., 315 deg (wip/pyramid4). Inscribed regresses the trot's roll balance
  # and heavy pushes; the octagon fixed the soft corner's push before the load-following traction ceiling and
  # F_b's mu_hat W_hat bound (0.147 / 0.149 -> 0.092 / 0.085), no longer (0.250 / 0.113 on main b7d4747,
  # test_robot_matrix); it runs the cmd_vel corner (0.5, -0.3, 0.8) over its bounds (0.619 / lateral 0.104:
  # the heading steer engaged by the step's lag, docs/ARCHITECTURE.md "Keeping the box") and costs ~45 % per
  # QP ("The friction pyramid"), so both controllers use Cheetah's; inscribed and octagon are ablations
  # (config/results.yaml).
  friction_pyramid: square
  fz_min: 5.0               # N
  fz_max: 250.0             # N

qp:                         # Ipopt options of the production QP path (docs/PERFORMANCE.md: what each bought)
  tol: 1.0e-6
  max_iter: 100
  mehrotra: true            # Mehrotra predictor-corrector
  print_level: 0
  linear_solver: kkt_ldlt            # KktLdlt in Ipopt's MA27 slot (same iterates as MUMPS, ~3x less per iteration); or mumps
  constant_derivatives: true        # hessian_constant / jac_c_constant / jac_d_constant
  warm_start: true                  # shifted previous primal-dual solution (warm_start_init_point)
  warm_start_bound_push: 1.0e-5       # x off its bounds by this (1e-3: a poor start ends 1e-5 off the optimum)
  warm_start_bound_frac: 1.0e-5
  warm_start_slack_bound_push: 1.0e-5
  warm_start_slack_bound_frac: 1.0e-5
  warm_start_mult_bound_push: 1.0e-3  # multipliers at least this (1e-6: 8.4 instead of 7.2 iterations)
  mu_init: 1.0e-4
  solution_check_tol: 1.0e-4
  fallback_without_mehrotra: true   # a failed Mehrotra solve is retried cold without it
  mumps_pivot_order: 0              # AMD (Ipopt's automatic choice picks AMF here: 1.5x the factorization work)
  mumps_scaling: 0                  # none (the automatic scaling costs more than it saves on these KKT systems)
  mumps_permuting_scaling: 7        # automatic (without it the fz rows' zero pivots are delayed: slower)
  min_refinement_steps: 0           # refine only when the residual asks for it
  reoptimize: true                  # ReOptimizeTNLP: reuse Ipopt's algorithm objects between QPs

estimator:
  # Cheetah-Software's PositionVelocityEstimator noises: the leg odometry carries the velocity, the
  # accelerometer (biased and noisy, as a MEMS IMU is) only bridges between foot measurements.
  process_noise_pos: 0.02
  process_noise_vel: 0.02
  process_noise_foot: 0.002
  sensor_noise_foot_pos: 0.001
  sensor_noise_foot_vel: 0.1       # m/s
  sensor_noise_foot_height: 0.001
  swing_noise_scale: 100.0
  contact_force_threshold: 20.0  # N; a scheduled stance foot is trusted in proportion to its force up to this
  contact_trust_window: 0.35     # fraction of a stance at each end over which trust ramps from 0 to 1: a foot
                                 # that lands still moving, or starts to lift, slides (Cheetah's trust_window).
                                 # 0.2 (Cheetah's) trusted push_5kg's landing feet while they still bounced: their
                                 # odometry was +0.32 m/s off 20-40 ms after the scheduled touchdown, ~0 after
                                 # 60 ms (test_odometry_bias); 0.35 = 70 ms of a 0.2 s stance

adaptive:                   # paper Sec. IV: lambda = 2, K_D = 200, Gamma_m = Gamma_f = 10, estimates from 0
  enabled: true             # false = the conventional MPC baseline (F_b = 0, 13 states)
  lambda: 2.0
  K_D: 200.0
  Gamma_m: 10.0
  Gamma_f: 10.0
  Y_f: 9.81                 # scalar regressor f_k = Y_f theta: g, so theta = mu_k m_b (+ m_b sin alpha), in kg
  active_axes: [1.0, 1.0, 0.0]   # heading-frame axes that adapt: x along the push (the paper), y lateral
  # Dead zone of the update laws (Slotine & Li Sec. 8.5): only s beyond |s| <= boundary_layer adapts.
  # The gait's ripple and estimator noise in s, measured in a 60 s trot with turns and no object
  # (trot_turns_60s, log.csv s_x/s_y after 3 s): |s_x| rms 0.024, 99th percentile 0.069, max 0.094 m/s;
  # |s_y| max 0.034. 0.07 is the 99th percentile of the push axis: K_D Phi = 14 N of force error (0.035 m of
  # lag, Phi / lambda) is what the law leaves to the PD term.
  boundary_layer: 0.07      # m/s
  mass_hat_max: 50.0        # kg, projection bound on m_hat
  theta_hat_max: 15.0       # theta's units, kg with Y_f = g; at most force_max / Y_f = 15.3 (load checks)
  force_max: 150.0          # N, bound on each component of F_b handed to the MPC
  # Keeping the box on the head (AdaptiveStage, docs/ARCHITECTURE.md "Keeping the box"): while pushing, the
  # desired position moves sideways at heading_steer_gain x (yaw - yaw_d): the box's moment on the head turns
  # the robot towards the side it slides to. Runner, seed 1, contact: push_arc gain 0: 0.22, 2: 1.0, 4: 1.0;
  # push_arc with 3 kg at 0.1 rad/s gain 2: 0.91, 3 and 4: 1.0 (a lighter box turns the robot less per cm of
  # offset); push_5kg pos_err_rmse 0.010 at 0, 0.017 at 2 and 4.
  heading_steer_gain: 4.0   # m/s per rad
  # Only while pushing: the push force is the law's F_b (learnt Y_f theta_hat plus the PD share -K_D s, which
  # inside the dead zone carries up to K_D boundary_layer = 14 N of a light box that theta_hat never learns)
  # along the commanded direction of travel (a force against the motion is no push), low-passed over
  # steer_force_time_constant. Measured (runner, noise on, /tmp/probe4 sweep at 3b4f4a1, the largest value of
  # that 5 s low-pass after 2 s): without an object 2.3 N on the nominal A1 (trot 0.3 and 0.5 m/s, turn,
  # trot_turn, trot_turns_60s, sidestep), 7.8 N on three random perturbed A1s (scripts/perturb_models.py),
  # 7.7 / 0.8 / 10.5 N at the cmd_vel limits' corners (0.5, 0.3, 0.8) / (-0.5, -0.3, -0.8) / (0.5, -0.3, 0.8);
  # with a box 12.0 N and more (2-4 kg, flat at box mu 0.3-0.6 or up 5-15 deg at box friction 0.2). The learnt
  # force alone read 4-17 N for those boxes and never steered them: 3.7 kg up 5 deg on a perturbed A1 rotated
  # off the head (contact 0.80), 3.2 kg up 11.3 deg 0.86 (test_scenarios LightBoxOnPerturbedA1: 1.0 now).
  # The robot-matrix corners heavy_frictionless (17.3 N) and soft (14.5 N) read their own drag as a push and
  # are steered without a box; steered on every tick their 0.5 m/s trots measured the same (vx_rmse 0.002 ->
  # 0.003 and 0.004 -> 0.004, lateral_vel_rmse 0.014 -> 0.012 and 0.015 -> 0.012).
  steer_min_push_force: 12.0  # N: above the 10.5 N without an object, at the lightest box's 12.0 N
  # Once engaged the steer holds until the push force falls below steer_release_push_force: a 3.2 kg box
  # (18.8 N of friction) turned at -0.18 rad/s had its learnt push force hover about 20 N (15-37 N), the steer
  # switched off mid-turn and the box rotated off the head (contact 0.70, runner, seed 5; 1.0 with the
  # release). 10 N: above what the nominal A1 (2.3 N) and the random perturbed A1s (7.8 N) read without an
  # object, so a trot after the box is taken away stops steering.
  steer_release_push_force: 10.0  # N
  # 5 s: a force that turns with the heading at the yaw-rate limit (safety.max_abs_yaw_rate 0.8 rad/s) is
  # attenuated 4x (omega tau = 4): at the cmd_vel limits' corner (0.5, -0.3, 0.8) F_b along the command swings
  # -6..25 N with the turn's 7.9 s period without any object; steered by a 1 s low-pass it ran 5.7 % fast
  # (runner; 0.592 of 0.583, not steered, at 5 s).
  # A box's steady push is reached in seconds (12 N of an 18 N push 5.5 s after contact).
  steer_force_time_constant: 5.0  # s
  # The learnt force alone (Y_f theta_hat_x, the push axis, along the command; an integral, no gait ripple, so no low-pass) also
  # engages the steer, at steer_min_learnt_force, and holds it down to steer_release_learnt_force: a heavy
  # box is steered from its first contact (push_5kg: theta_hat past 2 kg at 2.0 s), not one low-pass delay
  # later (2.9-3.5 s). Through the low-pass alone that later steer changed the box contact's transient on the
  # robot matrix's lossy corners (test_robot_matrix, seed 1, push_5kg pos_err_rmse, bound 0.12): light_damped
  # 1 ms 0.1355, heavy_frictionless 3 ms 0.330; with both gates 0.1025 and 0.0896, main's. The levels are the
  # gate's before the low-passed one: about four times what |Y_f theta_hat| reaches without an object (at most
  # 5.2 N, test_adaptive_long); at 10 N the fast corner of the cmd_vel limits (0.5, -0.3, 0.8) was steered and
  # ran 5.7 % fast; 20 N kept every test_push_arc case (3-7 kg) at contact 1.0; the release at 15 N, three
  # times those 5.2 N, so a trot after the box is taken away stops steering.
  steer_min_learnt_force: 20.0  # N
  steer_release_learnt_force: 15.0  # N

traction:                   # the adaptive controller's on-line traction estimate (estimation/TractionEstimator.h)
  enabled: true             # false: the MPC keeps mpc.mu and F_b only adaptive.force_max (as before)
  mu_min: 0.2               # floor of the estimate (assumed: a pyramid that still lets the trot walk); the
                            # slippery runs settle above it (ground 0.25: mu_hat mean 0.226, min 0.203)
  mu_max: 0.7               # the highest ceiling of mu_hat, in the commanded forces' units, which carry the
                            # joints' losses too (docs/ARCHITECTURE.md "Slopes"): assumed, good ground's
                            # contact friction plus the losses' share (29 N of 118 up 15 deg with 5 kg)
  load_fill: 0.95           # the ceiling is mpc.mu, or the load's ratio (of the summed commanded stance
                            # forces, last episode) / load_fill where that is more: a pyramid that leaves
                            # 5 % room above the load (assumed). Flat pushes stay near mpc.mu (push_5kg at
                            # 0.2 m/s: load 0.39; 0.9 widened it for the payload_side_heavy model's push and
                            # the box was lost sooner: 4.22 m pushed, 4.79 on main, 4.43 with 0.95)
  load_rise_rate: 0.25      # 1/s, mu_hat's rise above mpc.mu towards that ceiling (0.5 -> 0.7 in 0.8 s; at
                            # rise_rate a robot held back at the slope's foot wound F_b up to force_max)
  cap_slip_speed: 0.06      # m/s, a slip beyond this caps the widening above mpc.mu at the mu it left: the
                            # real slides measured 0.09-0.30 (push_5kg_v0.3_mu0.7_deep, whose first reads
                            # 0.089-0.092); it was 0.09 to pass the slope's false slips (0.060-0.064 up 15 deg
                            # with the feet holding), gone since bias_time (at most 0.033), so any slip caps it
  cap_relax_rate: 0.0       # 1/s, that cap's recovery towards mu_max (0.01: the deep push slid again,
                            # vx_rmse 0.026, and false slips on 15 deg stalled it, 0.119; assumed none)
  slip_speed: 0.06          # m/s, mean odometry-vs-accelerometer disagreement over a stance that counts as a slip:
                            # push_5kg (mu 0.6, no slide: true foot speed 0.001 m/s mid-stance) measures up to
                            # 0.037, push_fast one episode in 151 at 0.060 (a false positive); slides 0.1-0.7
  decrease: 0.9             # after a slip: mu_hat = 0.9 x the largest ratio the MPC had commanded (assumed margin)
  rise_rate: 0.05           # 1/s while no slip is seen (0.25 -> 0.5 in 5 s; assumed: slow against the 0.2 s stance)
  trust_min: 0.9            # stance feet trusted at least this much (estimator trust) may count for the odometry
  settle_time: 0.03         # s a foot must have been trusted before it counts: counted 10 ms after a late
                            # touchdown its odometry was 0.11 m/s off for the whole stance (push_5kg)
  reference_time: 1.0       # s, the accelerometer reference follows the odometry this slowly: a slide
                            # shows in full at its start and fades over this time
  bias_time: 4.0            # s, the reference learns the accelerometer's bias (4 x reference_time: critically
                            # damped): a body-fixed accelerometer error tilts into the horizontal on a slope and
                            # read as a false slip of 0.053 m/s up 15 deg with the feet holding (noise off)
  foot_slide_time: 0.03     # s; a stance foot whose odometry reads the trunk faster than another stance foot's
                            # along its own commanded tangential force slides against its friction: that excess,
                            # low-passed over this time (settle_time's 30 ms), beyond slip_speed lowers its trust
                            # for the estimator's leg odometry, to 0 at twice it (estimation/FootSlideDetector.h,
                            # docs/ARCHITECTURE.md "Sliding feet"; 0 = off)

weight:                     # the robot's weight for the MPC's gravity term (estimation/WeightEstimator.h), both controllers
  enabled: true             # false: the MPC plans with a1.yaml's nominal mass and g (a 20 % lighter A1 stood 5 cm high)
  time_constant: 1.0        # s, low-pass of the commanded vertical forces (2.5 gait periods of the 0.4 s trot)
  min_ratio: 0.6            # bounds of the estimate over a1.yaml's m g (12.45 kg): the perturbation space
  max_ratio: 1.5            # (scripts/perturb_models.py) spans 0.8 (all masses -20 %) to 1.36 (+20 % and 2 kg)

safety:
  # cmd_vel limits (commands outside are refused), measured in closed loop: a step from standing, trot,
  # adaptive controller, sim noise and latency on, the bridge's safety layer in the loop
  # (test/closed_loop/test_command_limits.cpp, DISABLED_Sweep and DISABLED_SweepBeyond). One axis at a
  # time the controller follows vx 1.0 (mean 1.023, knee 0.016 rad from its stop; from 1.1 on the knee
  # goes 0.07-0.08 rad past it and the torque saturates; 1.4, inside the old 1.5, reached only 1.21 and
  # fell in issue 11), vx -1.0 (torque-limited 343 ticks), vy 0.9, yaw 3.0. Combined,
  # the corner (0.6, 0.4, 1.0) is the last followed (lateral rmse 0.044 m/s, knee 0.20 rad clear);
  # (0.7, 0.4, 1.0), (0.6, 0.5, 1.0) and (0.6, 0.4, 1.5) are not (lateral rmse 0.09-0.31, knee past its
  # stop). The limits are that corner less a margin, so that every command inside the box is followed:
  # at (0.5, 0.3, 0.8) vx_mean 0.592 of 0.583, lateral 0.027, no torque clamp, knee 0.34 rad clear.
  # The command's rate of change is limited by control.max_accel and control.max_yaw_accel.
  max_abs_vx: 0.5           # m/s
  max_abs_vy: 0.3           # m/s
  max_abs_yaw_rate: 0.8     # rad/s
  max_tilt: 0.8             # rad; beyond it the robot is considered fallen and goes to damping mode
  damping_kd: 3.0           # N m s/rad, joint damping in the safe mode
  # Real time, no MPC plan younger than control.max_plan_age: every joint PD to a1.yaml's stand_pose, no
  # feed-forward (the robot comes down on four legs and holds itself up without the MPC).
  stand_kp: 60.0            # N m/rad
  stand_kd: 3.0             # N m s/rad
