# The MPC's ground reaction forces on the robot, world (odom) frame, legs FR FL RR RL (zero in swing).
Header header
geometry_msgs/Vector3[4] force
bool[4] contact
uint8 status              # 0 success, else the QP status (QpStatus + 0) of the last solve
bool fresh                # true when solved at this stamp, false when the last solution is held
bool safe_stand           # control.max_failed_solves failed solves in a row: the leg controller stands (joint PD)
float64 solve_ms          # wall-clock time of the last solve
int32 iterations
