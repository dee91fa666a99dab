# A real-time loop's own account since its start: leg_controller_node (control_stats) or unitree_bridge_node
# (bridge_stats: no plan there, plan_age_p99_ms is 0 and stale_plan_ticks counts periods damped for want of a
# command).
Header header
int64 ticks
float64 period_p99_ms     # wall-clock period between ticks, 99th percentile (0.01 ms bins)
float64 period_max_ms
float64 plan_age_p99_ms   # age of the applied MPC plan at the tick (robot time), 99th percentile
float64 plan_age_max_ms
int64 stale_plan_ticks    # ticks with no plan younger than control.max_plan_age: joint-PD stand
int64 stale_plan_episodes # runs of such ticks (stands begun)
int64 late_ticks          # periods longer than kLatePeriodFactor (1.5) control periods (GraphConfig.h)
