# Foot contact forces of the A1 (unitree_legged_sdk LowState.footForce), legs FR FL RR RL.
Header header
float64[4] force    # N, normal contact force per foot
