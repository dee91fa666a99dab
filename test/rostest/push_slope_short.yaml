# push_slope made short for the graph rostest: the slope starts under the box, so that robot and box are
# both on it after 5 s.
name: push_slope_short
duration: 8.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
terrain:
  friction: 0.8
  slope: {start_x: 0.9, angle_deg: 10.0}
object:
  mass: 5.0
  size: [0.3, 0.4, 0.4]
  friction: 0.2
  x: 0.6
metrics:
  window: [5.5, 8.0]
