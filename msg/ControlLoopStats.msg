# The real-time leg loop's own account (leg_controller_node, real-time mode), since its start.
Header header
int64 ticks
float64 period_p99_ms     # wall-clock period between ticks, 99th percentile (0.01 ms bins)
float64 period_max_ms
float64 plan_age_p99_ms   # age of the applied MPC plan at the tick (robot time), 99th percentile
int64 stale_plan_ticks    # ticks with no plan younger than control.max_plan_age: joint damping
