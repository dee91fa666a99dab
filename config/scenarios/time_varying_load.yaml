# Paper Fig. 6: the load grows while it is pushed at 0.3 m/s, 4 -> 5 -> 6 -> 7 kg in 1 kg steps every 3 s
# (mass added to the box, as when objects are stacked on it). Box friction 0.5: at 7 kg its 34 N plus the
# ~20 N the stance legs' joint drag costs stay inside what the MPC's friction pyramid (mpc.mu 0.5) lets
# two stance feet command (0.5 * 12.45 kg * 9.81 = 61 N); at friction 0.6 the 7 kg box (41 N) is the
# known limit of test_pushing.
name: time_varying_load
duration: 18.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
terrain:
  friction: 0.6
object:
  mass: 4.0
  size: [0.3, 0.4, 0.4]
  friction: 0.5
  x: 0.6
  events:
    - {t: 6.0, add_mass: 1.0}
    - {t: 9.0, add_mass: 1.0}
    - {t: 12.0, add_mass: 1.0}
metrics:
  window: [5.0, 18.0]
