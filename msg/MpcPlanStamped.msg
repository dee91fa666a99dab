# (Named *Stamped: the core library has the C++ struct adaptive_locomanip::MpcPlan.)
# The MPC's plan over its horizon (real-time mode, mpc_node -> leg_controller_node): header.stamp is the robot
# time t0 of the observation it was solved from; row k holds over [t0 + k dt, t0 + (k + 1) dt): its forces
# force[4k .. 4k+3] (ground reaction forces on the robot, world frame, legs FR FL RR RL, 0 in swing) and the
# contact table contact[4k .. 4k+3] they were solved for.
Header header
float64 dt
geometry_msgs/Vector3[] force
bool[] contact
uint8 status              # 0 success, else the QP status; a failed plan is counted but never applied
float64 solve_ms          # wall-clock time of the solve
int32 iterations
int64 solves              # the MPC's solves so far, this one included
int64 failures            # failed ones among them
