# Slippery floor, grippy box: the feet stand on mu 0.3, the 5 kg box slides on its own mu 0.6. Pushing
# it takes 0.6 * 5 * 9.81 = 29.4 N from the ground, plus what the stance legs' joint drag costs, while
# two stance feet on mu 0.3 hold at most about 0.3 * 12.45 kg * 9.81 = 37 N before they slip. Degraded
# tracking is expected; falling is not (the controller does not know either friction).
name: mixed_friction
duration: 15.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
terrain:
  friction: 0.3
object:
  mass: 5.0
  size: [0.3, 0.4, 0.4]
  friction: 0.6
  x: 0.6
metrics:
  window: [5.0, 15.0]
