# load_unload (config/scenarios/load_unload.yaml) shortened for the graph rostest: the box is taken away
# at 4 s and put back 5 cm ahead of the head at 6 s.
name: load_unload_short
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
  events:
    - {t: 4.0, remove: true}
    - {t: 6.0, place_ahead: 0.05}
metrics:
  window: [3.0, 8.0]
