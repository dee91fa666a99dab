# The paper's slope experiment (Sec. VI-B, Fig. 7): push an unknown 5 kg box at 0.3 m/s up an unknown
# slope (10 deg here). The controller is told neither the angle nor any friction: the body's pitch follows
# the plane fitted through its feet, the MPC's friction pyramid is about that plane's normal, and theta
# learns the box's m_b (mu cos alpha + sin alpha) on its own.
# Friction budget (measured, docs/ARCHITECTURE.md "Slopes"): the MPC's pyramid (about the estimated normal)
# bounds the commanded forces, which carry the joints' losses as well; on 10 deg this 5 kg box at friction
# 0.2 needs a summed t1.f / n.f of 0.47 of the commanded forces (0.33 at the contacts). The traction
# estimate widens the pyramid above mpc.mu (0.5) as far as that load asks while the feet hold.
# Frictions: the paper's grass-like 0.8 for the feet, 0.2 for the box (a plastic crate on a smooth ramp).
name: push_slope
duration: 20.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
terrain:
  friction: 0.8              # feet on the ramp
  slope: {start_x: 1.5, angle_deg: 10.0}
object:
  mass: 5.0
  size: [0.3, 0.4, 0.4]
  friction: 0.2              # box on the ramp
  x: 0.6
metrics:
  window: [8.0, 20.0]        # robot and box both on the slope (the rear feet reach it at t ~ 6.5 s)
