# The robot boundary: the safety layer between the controller and the A1 (BridgeCore), and the
# unitree_legged_sdk link. The joint ranges, the torque limit and the standing pose are the robot's and
# live in config/a1.yaml (a1.joints); everything here is the bridge's own.
hardware:
  watchdog:
    command_timeout: 0.010    # s; in Walk, a controller command older than this -> Damping (issue 11)
    state_timeout: 0.010      # s; robot state whose time has not advanced for this long -> Damping.
                              # The A1 answers every LOWLEVEL command (~1 kHz): 10 missed answers
    max_tilt: 1.047           # rad between the trunk's z axis and the vertical -> Damping; unitree_guide's
                              # FSM::checkSafty goes passive at R(2,2) < 0.5, i.e. 60 degrees

  limits:
    joint_margin: 0.087       # rad; position targets are kept this far inside a1.joints' ranges. The
                              # SDK's Safety::PositionProtect default limit (5 degrees, safety.h)
    joint_overrun: 0.2        # rad; in Walk, a measured joint this far beyond its range -> Damping: more
                              # than the stop gives (encoder or calibration fault). Not at the range itself:
                              # a fast trot straightens the knee onto its stop (calf -0.916 rad); with
                              # commands beyond the cmd_vel limits the sim's soft stop let it read up to
                              # 0.106 rad past (test_command_limits DISABLED_SweepBeyond), and damping at
                              # the range itself made a 1.1 m/s trot fall that survives without it
    power_limit: 1000.0       # W, sum over the 12 motors of |tau dq| (tau: the command's torque at the
                              # measured state). Peaks measured in the sim through the bridge
                              # (test_command_limits): 397 W pushing 5 kg, 382 W at the cmd_vel limits'
                              # corners, 840 W at commands beyond them (not followed). Above all of those
                              # with a margin: a trip means something is wrong, not a fast walk
    power_trip_time: 0.005    # s the power may stay above power_limit before Damping

  passive:                    # unitree_guide State_Passive on the real robot: Kp 0, Kd 3, tau 0
    kd: 3.0                   # N m s/rad
  damping:                    # every fault and the e-stop; latched until a reset to Passive
    kd: 3.0                   # N m s/rad, as Passive (unitree_guide's safety check calls setPassive)

  stand_up:                   # unitree_guide State_FixedStand: linear joint interpolation in 1000 steps
                              # of its 500 Hz loop, from the pose measured on entry to a1.joints.stand_pose
    duration: 2.0             # s
    kp: [60.0, 40.0, 80.0]    # N m/rad, hip, thigh, calf (unitree_guide setRealStanceGain)
    kd: [5.0, 4.0, 7.0]       # N m s/rad

  foot_force:                 # LowState.footForce (int16, raw) -> N: force = scale (raw - offset), >= 0.
                              # Per robot and sensor: calibrate (docs/HARDWARE.md) and replace these
                              # identity values. Legs FR FL RR RL
    offset: [0.0, 0.0, 0.0, 0.0]   # raw, the reading with the foot in the air
    scale: [1.0, 1.0, 1.0, 1.0]    # N per raw unit

  sdk:                        # unitree_legged_sdk 3.3.x LOWLEVEL UDP (UnitreeSdkLink). There is no robot
                              # address here on purpose: robot_ip is a required launch argument
    local_port: 8080          # the SDK's UDP_CLIENT_PORT (udp.h)
    robot_port: 8007          # the SDK's UDP_SERVER_PORT (udp.h)
