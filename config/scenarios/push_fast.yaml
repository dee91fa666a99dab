# push_5kg at 0.5 m/s: an unknown 5 kg box, object friction 0.6 (29.4 N).
name: push_fast
duration: 16.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.5}
terrain:
  friction: 0.6
object:
  mass: 5.0
  size: [0.3, 0.4, 0.4]
  friction: 0.6
  x: 0.6
metrics:
  window: [6.0, 16.0]
