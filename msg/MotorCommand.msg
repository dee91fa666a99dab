# One motor command in unitree_legged_sdk LowCmd semantics:
# tau = kp (q - q_meas) + kd (dq - dq_meas) + tau_ff, clamped to the torque limit.
float64 q
float64 dq
float64 kp
float64 kd
float64 tau
