# Paper Fig. 4: push an unknown 5 kg box at 0.3 m/s from hardwood (mu 0.3) onto grass (mu 0.8). The
# patch changes the friction under the feet and, as the box has no friction of its own, under the box:
# its friction force grows from 0.3 * 5 * 9.81 = 14.7 N to 0.8 * 5 * 9.81 = 39.2 N as it crosses x = 2.5.
# That is more than the robot on the hardwood can push (0.3 * 12.45 kg * 9.81 = 36.6 N at most until its
# feet reach the grass): a known limit, measured in test/closed_loop/test_scenarios.cpp, whose
# BeyondTraction suite asserts what holds (no fall, the box kept, the dip reported, the creep past the edge).
# The box is 0.6 m deep: pushed at head height h ~ 0.3 m it would tip before sliding once
# mu h > d / 2 (0.8 * 0.3 = 0.24 m), so d / 2 = 0.3 m keeps it sliding.
name: friction_transition
duration: 20.0
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.3}
terrain:
  friction: 0.3                # hardwood
  patches:
    - {x_min: 2.5, x_max: 40.0, y_min: -5.0, y_max: 5.0, friction: 0.8}   # grass
object:
  mass: 5.0
  size: [0.6, 0.4, 0.4]
  x: 0.75                      # rear face 0.45 m ahead of the trunk origin, as in push_5kg
metrics:
  window: [6.0, 20.0]
