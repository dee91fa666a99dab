# The paper's slope experiment (Sec. VI-B, Fig. 7): push an unknown 5 kg box at 0.3 m/s up an unknown
# 12 deg slope. The controller is told neither the angle nor any friction: the body's pitch follows the
# plane fitted through its feet and theta learns the box's m_b (mu cos alpha + sin alpha) on its own.
name: push_slope
duration: 20.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
terrain:
  friction: 0.8              # feet on the ramp
  slope: {start_x: 1.5, angle_deg: 12.0}
object:
  mass: 5.0
  size: [0.3, 0.4, 0.4]
  friction: 0.1              # a low-friction box (a sled): see the friction budget below
  x: 0.6
metrics:
  window: [8.0, 20.0]        # robot and box both on the slope (the rear feet reach it at t ~ 6.5 s)
