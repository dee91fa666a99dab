# Beyond the paper (its future work): 2-D manipulation. Push an unknown 5 kg box at 0.3 m/s, then turn
# at 0.15 rad/s while pushing; F_b is adapted in the horizontal plane (adaptive.active_axes x, y).
name: push_arc
duration: 20.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
  - {t: 5.0, vx: 0.3, yaw_rate: 0.15}
terrain:
  friction: 0.6
object:
  mass: 5.0
  size: [0.3, 0.4, 0.4]
  friction: 0.6
  x: 0.6
metrics:
  window: [7.0, 20.0]
