# What `make results` runs to regenerate docs/RESULTS.md and its plots (scripts/results). Every run goes
# through scripts/run_scenario (in-process, lockstep, the sim's default noise, latency and motor limits
# unless the scenario sets its own `sim:`), so every number in RESULTS.md can be reproduced with one command.

# Each scenario of config/scenarios/ run with the adaptive controller and the baseline.
scenarios:
  - stand
  - trot
  - trot_turn
  - push_3kg
  - push_5kg
  - friction_transition
  - mixed_friction
  - load_unload
  - time_varying_load
  - heavy_10kg
  - push_fast
  - push_arc
  - push_slope

# Which part of the method buys what, on one scenario: every run differs from the first only in the
# controller keys it overrides (the same keys as config/controller.yaml).
ablations:
  scenario: push_5kg
  runs:
    - {label: "adaptive (as configured)", controller: adaptive}
    - {label: "no adaptation: Gamma_m = Gamma_f = 0 (F_b = -K_D s only)", controller: adaptive,
       overrides: {adaptive: {Gamma_m: 0.0, Gamma_f: 0.0}}}
    - {label: "no mass estimate: Gamma_m = 0", controller: adaptive, overrides: {adaptive: {Gamma_m: 0.0}}}
    - {label: "push axis only: active_axes [1, 0, 0]", controller: adaptive,
       overrides: {adaptive: {active_axes: [1.0, 0.0, 0.0]}}}
    # theta in N instead of kg: its bound scales by the same g (force_max / Y_f).
    - {label: "paper's Y_f = 1 (theta in N)", controller: adaptive,
       overrides: {adaptive: {Y_f: 1.0, theta_hat_max: 150.0}}}
    - {label: "baseline, reference clamp 0.05 m", controller: baseline, overrides: {control: {max_position_error: 0.05}}}
    - {label: "baseline, reference clamp 0.1 m (Cheetah-Software as published, square friction pyramid)", controller: baseline,
       overrides: {control: {max_position_error: 0.1}}}
    - {label: "baseline, reference clamp 0.2 m", controller: baseline, overrides: {control: {max_position_error: 0.2}}}
    # Both controllers use Cheetah-Software's square friction pyramid (|fx|, |fy| <= mu fz each); the one
    # inscribed in the cone and the octagon, for both (docs/ARCHITECTURE.md "The friction pyramid"):
    - {label: "adaptive, inscribed friction pyramid (abs fx + abs fy <= mu fz)", controller: adaptive,
       overrides: {mpc: {friction_pyramid: inscribed}}}
    - {label: "baseline, inscribed friction pyramid", controller: baseline, overrides: {mpc: {friction_pyramid: inscribed}}}
    # The octagon (vertices on the cone of mu at 0, 45, ... deg), for both:
    - {label: "adaptive, octagonal friction pyramid (vertices on the cone)", controller: adaptive,
       overrides: {mpc: {friction_pyramid: octagon}}}
    - {label: "baseline, octagonal friction pyramid", controller: baseline, overrides: {mpc: {friction_pyramid: octagon}}}
