# push_5kg cut to 8 s for the real-time rostest (a1_sim): the robot reaches the box at about 2 s.
name: push_5kg_8s
duration: 8.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
terrain:
  friction: 0.6
object:
  mass: 5.0
  size: [0.3, 0.4, 0.4]
  friction: 0.6
  x: 0.6
metrics:
  window: [4.0, 8.0]
