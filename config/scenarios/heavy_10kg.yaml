# A 10 kg box, 80 % of the A1's 12.45 kg, pushed at 0.3 m/s on mu 0.6 ground. What friction can a 12.45 kg
# robot push it on? Its stance feet can take at most 0.6 * 12.45 * 9.81 = 73 N from the ground, and the
# MPC commands at most mpc.mu (0.5) times the weight, 61 N, of which ~20 N go to the legs' own joint drag:
# about 41 N reach the box. The box's mu 0.3 costs 0.3 * 10 * 9.81 = 29.4 N, 72 % of that.
name: heavy_10kg
duration: 20.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
terrain:
  friction: 0.6
object:
  mass: 10.0
  size: [0.3, 0.4, 0.4]
  friction: 0.3
  x: 0.6
metrics:
  window: [6.0, 20.0]
