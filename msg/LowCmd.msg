# The A1 low-level joint command (unitree_legged_sdk LowCmd shape), motors in SDK order
# FR_hip FR_thigh FR_calf FL_... RR_... RL_...
Header header
MotorCmd[12] motor
