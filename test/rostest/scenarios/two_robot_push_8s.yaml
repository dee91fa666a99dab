# config/scenarios/two_robot_push.yaml shortened to 8 s for the rostest two_robot_graph: the command steps to
# 0.25 m/s at 1 s, metrics over [4, 8] s (pushing by then).
name: two_robot_push_8s
duration: 8.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.25}
terrain:
  friction: 0.6
object:
  mass: 9.0
  size: [0.3, 1.1, 0.4]
  friction: 0.6
  x: 0.6
robots:
  - {name: a1_left, x: 0.0, y: 0.3, yaw_deg: 0.0}
  - {name: a1_right, x: 0.0, y: -0.3}
metrics:
  window: [4.0, 8.0]
