# Paper Fig. 5: push an unknown 5 kg box at 0.3 m/s; at 8 s the box is taken away (the robot walks on
# unloaded), at 12 s it is put back 5 cm ahead of the robot's head and pushed on.
name: load_unload
duration: 18.0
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
  events:
    - {t: 8.0, remove: true}
    - {t: 12.0, place_ahead: 0.05}
metrics:
  window: [6.0, 18.0]
