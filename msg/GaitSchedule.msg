# The gait scheduler's contact plan at header.stamp, legs FR FL RR RL.
Header header
int64 tick                 # controller tick index k (t = k dt)
float64 t                  # s, k dt as the controller computes it
bool[4] contact            # 1 = stance, 0 = swing (paper's s_phi)
float64[4] stance_phase    # progress through stance, [0, 1)
float64[4] swing_phase     # progress through swing, [0, 1)
float64 stance_duration    # s
float64 swing_duration     # s
bool[4] firm               # stance away from touchdown / lift-off (trusted by the terrain fit)
bool walking               # false during the start-up stand
int32 horizon              # contact table over the MPC horizon: horizon x 4, row-major
float64 horizon_dt         # s between table rows
bool[] contact_table
