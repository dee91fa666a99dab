# Mirrors unitree_legged_msgs (unitreerobotics/unitree_ros_to_real, tag v3.2.1, the A1 release), whose
# low-level structs are those of unitree_legged_sdk 3.3.x's comm.h (unchanged from v3.2 to 3.3.4): the same
# field names, types and order. Named Unitree* because the core library already has the C++ types
# adaptive_locomanip::LowCmd, LowState and MotorCmd, and generated messages share that namespace.
float32 x
float32 y
float32 z
