# Paper Sec. IV-A: push an unknown 3 kg box at 0.3 m/s, object friction 0.6.
name: push_3kg
duration: 20.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
terrain:
  friction: 0.6
object:
  mass: 3.0
  size: [0.3, 0.4, 0.4]
  friction: 0.6
  x: 0.6
metrics:
  window: [6.0, 20.0]
