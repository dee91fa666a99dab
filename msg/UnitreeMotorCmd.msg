# Mirrors unitree_legged_msgs (unitreerobotics/unitree_ros_to_real, tag v3.2.1, the A1 release), whose
# low-level structs are those of unitree_legged_sdk 3.3.x's comm.h (unchanged from v3.2 to 3.3.4): the same
# field names, types and order. Named Unitree* because the core library already has the C++ types
# adaptive_locomanip::LowCmd, LowState and MotorCmd, and generated messages share that namespace.
uint8 mode           # motor target mode (0x0A: servo; what the SDK's InitCmdData sets)
float32 q            # motor target position, rad
float32 dq           # motor target velocity, rad/s
float32 tau          # motor feed-forward torque, N m
float32 Kp           # motor spring stiffness coefficient, N m/rad
float32 Kd           # motor damper coefficient, N m s/rad
uint32[3] reserve
