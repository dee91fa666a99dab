# Internal state of the adaptive manipulation controller (paper Sec. III-A), heading frame.
Header header
bool enabled                        # false for the baseline (F_b = 0, estimates stay 0)
float64 m_hat                       # kg
geometry_msgs/Vector3 theta_hat     # N (Y_f = I: a constant force per axis)
geometry_msgs/Vector3 s             # composite error s = e_dot + lambda e
geometry_msgs/Vector3 e             # m
geometry_msgs/Vector3 F_b           # N, force on the object, heading frame
float64 lyapunov                    # V without the unknown true parameters: 1/2 m_hat s's (for plots)
