# (Named *Stamped / MotorCommand: the core library already has the C++ types adaptive_locomanip::LowCmd,
# MotorCmd and AdaptiveState, and generated messages share that namespace.)
# The A1 low-level joint command (unitree_legged_sdk LowCmd shape), motors in SDK order
# FR_hip FR_thigh FR_calf FL_... RR_... RL_...
Header header
MotorCommand[12] motor
