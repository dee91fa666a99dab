# mixed_friction (config/scenarios/mixed_friction.yaml) cut to 6 s for the traction graph rostest: feet on
# mu 0.3, the 5 kg box on mu 0.6; the robot reaches the box at about 2 s and its feet slip while it pushes,
# so the traction estimate lowers mu_hat (and with it the MPC's pyramid and F_b's bound) within the run.
name: mixed_friction_6s
duration: 6.0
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
  window: [3.0, 6.0]
