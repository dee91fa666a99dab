#pragma once
// The paper's adaptive manipulation controller (Sec. III-A), per axis of the heading frame:
//   e = x - x_d,  s = e_dot + lambda e,  Y_m = x_dd_d - lambda e_dot,
//   F_b = Y_m m_hat + Y_f theta_hat - K_D s,
// with the robot's own state standing in for the object's (they move together while pushing), and the
// update laws made robust (Slotine & Li, Applied Nonlinear Control, Sec. 8.5; docs/ARCHITECTURE.md):
//   s_delta = s - Phi sat(s / Phi)                      per axis: zero inside the boundary layer |s| <= Phi
//   m_hat_dot = -Gamma_m Y_m,x s_delta,x                the push axis only (heading-frame x)
//   theta_hat_dot = -Gamma_f Y_f s_delta                per active axis
// then projection onto m_hat in [0, mass_hat_max], |theta_hat| <= theta_hat_max, and anti-windup: while
// a component of the unclamped F_b is beyond force_max (or the lower bound traction allows, if given), no estimate moves in the direction that pushes
// that component further out (m_hat by the push axis's saturation).
// Y_f = y_f I on the active axes: f_k = y_f theta, a constant force per axis that absorbs friction and
// m g sin(alpha). With y_f = g (the default in config/controller.yaml), theta = mu_k m_b + m_b sin(alpha)
// is the load's "friction-equivalent mass" in kg (Coulomb friction and the slope term both scale with g).
#include <string>

#include <yaml-cpp/yaml.h>

#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

// The gains a user may change while the robot runs (dynamic_reconfigure): the sliding variable's lambda,
// the PD term's K_D, the adaptation rates and the boundary layer Phi.
struct AdaptiveGains {
  double lambda = 2.0;
  double K_D = 200.0;
  double Gamma_m = 10.0;
  double Gamma_f = 10.0;
  double boundary_layer = 0.0;
  // Throws ConfigError naming the first bad gain (`prefix`.lambda, ...): NaN, infinite, negative, or a
  // lambda that is not positive. The one rule for the loader and for a change at run time.
  void validate(const std::string& prefix) const;
};

struct AdaptiveSettings {
  double lambda = 2.0;
  double K_D = 200.0;
  double Gamma_m = 10.0;
  double Gamma_f = 10.0;
  double Y_f = 1.0;                 // scalar regressor, Y_f = y_f I (optional key, default 1)
  Eigen::Vector3d active_axes = Vec3(1.0, 0.0, 0.0);  // 1 = adapt along that heading-frame axis
  double boundary_layer = 0.0;      // Phi, m/s: |s| within it does not adapt (0 = the paper's laws)
  double mass_hat_max = 50.0;       // kg, safety bound on m_hat (projection)
  double theta_hat_max = 150.0;     // bound on each theta_hat, in theta's units (N for this default Y_f = 1,
                                    // kg with Y_f = g); load() requires Y_f theta_hat_max <= force_max
  double force_max = 150.0;         // N, bound on |F_b| per axis handed to the MPC
  // Steering by the heading error while pushing (AdaptiveStage; docs/ARCHITECTURE.md "Keeping the box"):
  // the law's desired position moves sideways, in the desired heading frame, at
  // heading_steer_gain x (yaw - yaw_d) once the push force has reached steer_min_push_force, until it falls
  // below steer_release_push_force (hysteresis: a light box's push force hovers about the engage level).
  // The push force is the force the law applies, F_b (learnt Y_f theta_hat and the PD share -K_D s: inside
  // the dead zone the PD share carries up to K_D boundary_layer of a light box's push, which theta_hat never
  // learns), along the commanded direction of travel (a force against the motion is no push), low-passed
  // over steer_force_time_constant against the gait's ripple in -K_D s. The learnt force alone (Y_f
  // theta_hat_x, the push axis, along the command; an integral: no ripple, no low-pass) also engages it from
  // steer_min_learnt_force and holds it down to steer_release_learnt_force: a heavy box's push is steered
  // from its first contact, not one low-pass delay later. Optional keys; 0 = off (the paper's law; a
  // learnt level 0: only the push force gates); a release level defaults to its engage level and may not
  // exceed it.
  double heading_steer_gain = 0.0;  // m/s per rad
  double steer_min_push_force = 0.0;  // N
  double steer_release_push_force = 0.0;  // N
  double steer_force_time_constant = 0.0;  // s, 0 = unfiltered
  double steer_min_learnt_force = 0.0;  // N, 0 = the learnt force does not gate
  double steer_release_learnt_force = 0.0;  // N
  static AdaptiveSettings load(const YAML::Node& node, const std::string& prefix);
  AdaptiveGains gains() const;
  void setGains(const AdaptiveGains& gains);  // no validation: AdaptiveGains::validate
};

struct AdaptiveState {
  double m_hat = 0.0;
  Vec3 theta_hat = Vec3::Zero();
  Vec3 s = Vec3::Zero();
  Vec3 s_delta = Vec3::Zero();  // s outside the boundary layer, what the update laws integrate
  Vec3 e = Vec3::Zero();
  Vec3 e_dot = Vec3::Zero();
  Vec3 Y_m = Vec3::Zero();
  Vec3 F_b = Vec3::Zero();              // heading frame, clamped to +-force_max
  Vec3 F_b_unclamped = Vec3::Zero();    // the law's value before the clamp
};

class AdaptiveForceEstimator {
 public:
  explicit AdaptiveForceEstimator(const AdaptiveSettings& settings);
  void reset();
  // Position/velocity/acceleration of the robot (actual) and the desired trajectory, all in the same
  // frame (the heading frame). Returns F_b, the force to apply on the object, in that frame.
  Vec3 update(const Vec3& x, const Vec3& x_dot, const Vec3& x_d, const Vec3& x_dot_d, const Vec3& x_ddot_d,
              double dt);
  // The same with a bound per axis on F_b below force_max (what traction allows): F_b is clamped to it and
  // the anti-windup acts against it (components outside [0, force_max] are taken as their nearest bound).
  Vec3 update(const Vec3& x, const Vec3& x_dot, const Vec3& x_d, const Vec3& x_dot_d, const Vec3& x_ddot_d,
              double dt, const Vec3& force_limit);
  const AdaptiveState& state() const { return state_; }
  // V = 1/2 (m s_delta's_delta + Gamma_m^-1 m_tilde^2 + Gamma_f^-1 theta_tilde' theta_tilde) on the active
  // axes, for known true values: the robust laws' Lyapunov function (the paper's V when Phi = 0).
  double lyapunov(double m_true, const Vec3& theta_true) const;
  const AdaptiveSettings& settings() const { return settings_; }
  // New gains from the next update() on; the estimates and the state are kept. Throws ConfigError
  // (AdaptiveGains::validate, names "adaptive.<gain>") and keeps the previous gains when one is bad.
  void setGains(const AdaptiveGains& gains);

 private:
  AdaptiveSettings settings_;
  AdaptiveState state_;
};

}  // namespace adaptive_locomanip
