# The state estimator's whole output for one tick, odom (world) frame: what the controller nodes read.
# nav_msgs/Odometry on the odom topic carries the standard part of it for everyone else.
Header header
geometry_msgs/Point position                 # trunk origin
geometry_msgs/Vector3 velocity               # m/s, world
geometry_msgs/Quaternion orientation         # trunk -> odom
float64[9] rotation                          # the same rotation, row-major (as the estimator computed it)
geometry_msgs/Vector3 rpy                    # rad, ZYX Euler angles
geometry_msgs/Vector3 angular_velocity_world # rad/s
geometry_msgs/Vector3 angular_velocity_body  # rad/s
geometry_msgs/Point[4] foot_position_world   # foot sphere centres, legs FR FL RR RL
geometry_msgs/Point[4] foot_position_body    # relative to the trunk origin, trunk frame
geometry_msgs/Vector3[4] foot_velocity_body  # relative to the trunk, trunk frame
geometry_msgs/Point[4] terrain_footholds     # last firm stance position per foot (the terrain plane's data)
geometry_msgs/Point[4] liftoff               # estimated foot position at its last lift-off
bool fallen                                  # latched: tilted beyond safety.max_tilt, safe damping mode
bool legs_stood                              # the legs stood on joint PD at the previous tick (ground_forces.safe_stand:
                                             # failed solves, a stale plan): the adaptive law holds (AdaptiveStage)
float64 weight                               # N, the robot's weight estimate (EstimationStage: the low-passed vertical
                                             # ground_forces applied up to the previous tick); the MPC's gravity is
                                             # g x weight / (m0 g), F_b's traction bound traction_mu x weight
# The traction estimate (control/TractionStage.h) from this tick's estimate and the ground forces applied at
# the previous tick. traction_enabled false (baseline, traction.enabled false): the controller nodes run on
# mpc.mu and the fields below stay the estimator's start values.
bool traction_enabled
float64 traction_mu                          # friction coefficient for the MPC's pyramid
float64 traction_force_limit                 # N per horizontal axis on F_b: traction_mu x weight (adaptive_force_node adds
                                             # K_D Phi of its live gains at >= mpc.mu)
float64 slip                                 # m/s, the last finished stance episode's slip
float64 slip_drift                           # m/s, the running episode's odometry-accelerometer disagreement
bool slipping                                # the last finished episode slipped
int64 slips                                  # episodes that slipped since the start
