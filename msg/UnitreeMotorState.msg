# Mirrors unitree_legged_msgs (unitreerobotics/unitree_ros_to_real, tag v3.2.1, the A1 release), whose
# low-level structs are those of unitree_legged_sdk 3.3.x's comm.h (unchanged from v3.2 to 3.3.4): the same
# field names, types and order. Named Unitree* because the core library already has the C++ types
# adaptive_locomanip::LowCmd, LowState and MotorCmd, and generated messages share that namespace.
uint8 mode           # motor current mode
float32 q            # motor current position, rad
float32 dq           # motor current speed, rad/s
float32 ddq          # motor current acceleration, rad/s^2
float32 tauEst       # current estimated output torque, N m
float32 q_raw        # motor current position, rad (raw)
float32 dq_raw       # motor current speed, rad/s (raw)
float32 ddq_raw
int8 temperature     # motor temperature (slow conduction of temperature leads to lag)
uint32[2] reserve
