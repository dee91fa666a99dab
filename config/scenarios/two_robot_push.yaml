# Beyond the paper (issue 13): two A1s side by side push one 1.1 m wide 9 kg box at 0.25 m/s, decentralised:
# each runs its own adaptive controller, MPC and estimator, knows nothing of the other and estimates its own
# share of the load. The box's rear face is 0.18 m ahead of both heads at the start.
name: two_robot_push
duration: 20.0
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
robots:                      # y to the left (REP-103): 0.6 m between the trunks, each head 0.3 m off the box's centre
  - {name: a1_left, x: 0.0, y: 0.3, yaw_deg: 0.0}
  - {name: a1_right, x: 0.0, y: -0.3}
metrics:
  window: [6.0, 20.0]
