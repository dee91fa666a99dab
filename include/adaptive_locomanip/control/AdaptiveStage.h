#pragma once
// Stage 3 of the control tick: the adaptive manipulation force F_b (paper Sec. III-A), computed in the
// desired heading frame and handed on in the world frame; zero for the baseline controller.
#include "adaptive_locomanip/adaptive/AdaptiveForceEstimator.h"
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/StageTypes.h"
#include "adaptive_locomanip/estimation/TractionEstimator.h"

namespace adaptive_locomanip {

class AdaptiveStage {
 public:
  explicit AdaptiveStage(const ControllerSettings& settings);
  void reset();
  // Holds the last output once the robot has fallen. `traction` (optional; nullptr: none) bounds the
  // horizontal components of F_b by forceBound(): its force_limit (mu_hat W_hat), plus at or above mpc.mu the
  // margin K_D x boundary_layer of the gains in force now (setGains()); while that bound holds F_b back on slippery ground
  // (mu_hat below mpc.mu), the desired position the law tracks is kept within control.max_position_error of
  // the robot (as the MPC's anchor): a robot that cannot push harder is not also asked to catch up afterwards.
  //
  // legs_stood: the legs stood on joint PD at the previous tick and applied no force of the MPC
  // (MpcStageOutput::safe_stand: failed solves in lockstep, a stale plan in real time; the graph carries it
  // in BodyEstimate.legs_stood). The desired trajectory moves on while the robot stands still, and the error
  // that builds is not the load's: integrated, it wound F_b up to its clamp. So nothing integrates, F_b is
  // held, and the law's desired trajectory moves with the robot: its position at the error the robot had
  // when the stand began, its velocity the robot's. Walking resumes from that error, not from the distance
  // the command ran on meanwhile (the MPC's own anchor, control.max_position_error, limits the MPC's), and
  // the law's desired velocity returns to the command's at control.max_accel, so F_b resumes from its held
  // value instead of jumping by K_D times the command's speed.
  const AdaptiveOutput& update(const BodyState& body, const DesiredSample& desired, bool fallen,
                               const TractionEstimate* traction, bool legs_stood);
  const AdaptiveOutput& update(const BodyState& body, const DesiredSample& desired, bool fallen) {
    return update(body, desired, fallen, nullptr, false);
  }

  // New gains from the next update() on, the estimates kept (F_b's margin on good ground follows K_D and
  // boundary_layer); throws ConfigError (AdaptiveGains::validate) and keeps the previous gains when one is bad.
  void setGains(const AdaptiveGains& gains) { adaptive_.setGains(gains); }
  // The bound per horizontal axis on F_b that `traction` gives with the gains in force: force_limit, plus
  // on good ground (mu_hat at or above mpc.mu) K_D x boundary_layer, what the law leaves to its PD term inside
  // its dead zone, so that the MPC's forces can fill the pyramid and a robot held back catches up. At most
  // adaptive.force_max.
  double forceBound(const TractionEstimate& traction) const;
  const AdaptiveSettings& settings() const { return adaptive_.settings(); }

  const AdaptiveOutput& output() const { return out_; }
  const Vec3& steerOffset() const { return steer_offset_; }
  bool steering() const { return steering_; }
  double steerPushForce() const { return push_force_; }  // N, the push force the steer's gate reads
  double steerLearntForce() const { return learnt_force_; }  // N, Y_f theta_hat_x along the command (the gate's)
  bool enabled() const { return enabled_; }

 private:
  bool enabled_;
  double dt_;
  double max_position_error_;
  double max_accel_;                      // control.max_accel, the law's desired velocity's return after a stand
  double nominal_mu_;                     // mpc.mu: below it the traction estimate calls the ground slippery
  Vec3 reference_offset_ = Vec3::Zero();  // heading frame: the law's desired position minus the command's
  Vec3 velocity_offset_ = Vec3::Zero();   // heading frame: the law's desired velocity minus the command's
  Vec3 steer_offset_ = Vec3::Zero();      // world: the steering's sideways shift of that position (steer())
  bool steering_ = false;                 // the push force has reached steer_min_push_force, not yet released
  double push_force_ = 0.0;               // N, low-passed F_b along the commanded direction (the gate's input)
  double learnt_force_ = 0.0;             // N, Y_f theta_hat_x along the commanded direction (the gate's input)
  AdaptiveForceEstimator adaptive_;
  AdaptiveOutput out_;
};

}  // namespace adaptive_locomanip
