#pragma once
// On-line traction estimate from the robot's own sensors (the controller is never told the friction).
//
// Slip. A stance foot that stays put gives the trunk's velocity through its leg kinematics (leg odometry);
// the accelerometer gives how that velocity changes. A reference velocity follows the accelerometer and is
// pulled towards the odometry with a long time constant T (a complementary filter):
//   v_ref' = a_imu + (v_odo - v_ref) / T,      d = v_odo - v_ref.
// While the feet hold, d is the odometry's own small error; feet that start to slide add their sliding
// velocity to v_odo, which the accelerometer does not see, so d jumps by it and fades over T. A foot
// counts for v_odo from settle_time after it was first trusted in its scheduled stance until lift-off,
// weighted by its trust (a late foot still settles from its landing: counted 10 ms after touchdown its
// odometry was 0.11 m/s off for the rest of the stance, push_5kg; a sliding foot chatters, its force
// dropping to zero for a few ms at a time, so its clock does not restart then). An episode is a stretch
// with one set of counted feet; its slip is |mean of d over it| (horizontal).
// What it cannot see: a slide that goes on at one constant velocity for much longer than T (odometry
// and accelerometer then agree on a wrong velocity).
// Accelerometer bias. A constant error b in accel_world puts d at about b T / f in steady state (f: the
// share of time some foot counts; v_ref is pulled only then). A body-fixed error tilts into the horizontal
// on a slope: the sim's accelerometer read 0.080 m/s^2 off along the trunk's z axis while walking (noise off;
// vertical on flat ground, 0.028 m/s^2 along x up 15 deg), d read 0.053 m/s with the feet holding, and the
// sensor noise's random-walking bias took it past slip_speed: false slips that lowered mu_hat below what the
// slope needs (docs/ARCHITECTURE.md "Slopes"). So the reference also learns the bias (integral action),
// in the trunk's frame R (an accelerometer's bias is the sensor's: learnt on flat ground it holds on a slope):
//   b_hat' = -R^T clamp(d, +-slip_speed) / (T T_b),  v_ref' = a_imu - R b_hat + d / T,
// T_b = bias_time; T_b = 4 T damps the reference critically. An episode's change of b_hat is kept only if
// the episode did not slip and mu_hat is not below the nominal (no slip is being recovered from): feet that
// slide for seconds (mixed_friction, ground mu 0.3) would otherwise be learnt as a bias (est_vx_rmse 0.079
// there, learning from every episode; 0.062 from those that did not slip; 0.046 with no bias learnt).
//
// Traction. The friction coefficient mu_hat handed to the MPC's pyramid is in the units of the commanded
// forces (the MPC's forces, which also carry the joints' losses, not the contact's own friction). After an
// episode that slipped, mu_hat is lowered to `decrease` times the largest tangential/normal ratio the MPC
// had commanded to the stance feet in it or since its counted feet's touchdown (that ratio was more than
// the ground held; a foot that slides from its touchdown counts only once it settles, and the MPC may have
// eased off by then: finishEpisode()); after one that did
// not, it moves at `rise_rate` towards its ceiling, never below mu_min. It starts at the MPC's nominal mu
// (a contact-friction assumption), and the ceiling is the nominal unless the load needs more: the
// commanded forces also carry the joints' losses, so feet that hold at a commanded ratio above the
// contact's friction are no contradiction (up 15 deg with a 5 kg box the feet hold a contact ratio of
// 0.46 on friction 0.8 while the MPC's forces sum to a ratio of 0.61: 29 N of joint losses on top;
// docs/ARCHITECTURE.md "Slopes"). The ratios are in the MPC's pyramid's measure (TractionStage, pyramidRatio:
// with the octagon max + (sqrt2 - 1) min of |t1.f|, |t2.f| over n.f, 1 to 1.082 times the cone's |f_t| / n.f; with
// the inscribed pyramid |t1.f| + |t2.f| over n.f, so a foot's lateral force counts); the load ratio is that
// of the commanded stance forces together (TractionStage::loadRatio); the
// ceiling is clamp(load / load_fill, nominal, mu_max), the load the mean of the last episode's. So on
// ground where the pushes leave room under the nominal pyramid nothing changes (on mu 0.6 ground, a
// ceiling of 0.7 let the feet creep unseen at 0.01 m/s: push_5kg at 0.2 m/s), and up a slope the
// pyramid widens as far as the load asks and no slip is seen. A clear slip (beyond cap_slip_speed) also
// caps the widening at the mu it left, recovering at cap_relax_rate: on mu 0.6 ground a 5 kg box of
// friction 0.7 asked for 0.55, the feet slid at it (slips 0.12-0.30 m/s), and a ceiling that came back
// slid again every few seconds (push_5kg_v0.3_mu0.7_deep: vx_rmse 0.052; capped 0.015). cap_slip_speed was
// above slip_speed while up a slope the slip measure read 0.05-0.064 with the feet holding (a cap from those
// stalled 15 deg with 3 kg); with the accelerometer's bias learnt (below) it reads at most 0.033 there, and
// the shipped config caps at any slip (the deep push's first slide reads 0.089-0.092).
// With cap_relax_rate 0 a robot that slipped clearly does not widen the pyramid again (a known limit).
// The manipulation force that traction allows is mu_hat W_hat (W_hat the weight estimate, setWeight()): in
// steady pushing the MPC's horizontal ground forces sum to F_b, and they can sum to at most mu_hat times the
// normal forces, which carry the weight. The adaptive stage adds its margin on good ground
// (control/AdaptiveStage.h).
#include <string>

#include <yaml-cpp/yaml.h>

#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

struct TractionSettings {
  bool enabled = true;         // false: mu_hat stays the nominal mu (the controller as before)
  double mu_min = 0.2;         // floor of mu_hat
  double mu_max = 0.5;         // the highest ceiling of mu_hat (commanded-force units), >= the nominal mu
  double load_fill = 0.9;      // the ceiling is the load ratio / load_fill where that is above the nominal
  double load_rise_rate = 0.05;  // 1/s, mu_hat's rise above the nominal towards that ceiling
  double cap_slip_speed = 0.06;  // m/s, a slip beyond which also caps the ceiling above the nominal
  double cap_relax_rate = 0.0;   // 1/s, that cap's rise back towards mu_max while no slip is seen
  double slip_speed = 0.06;    // m/s, an episode's slip beyond which it counts as slipping
  double decrease = 0.9;       // mu_hat <- decrease * (largest commanded ratio of a slipping episode)
  double rise_rate = 0.05;     // 1/s, mu_hat's rise while no slip is seen
  double trust_min = 0.9;      // a stance foot trusted at least this much may count for the odometry
  double settle_time = 0.03;   // s a foot must have been trusted before it counts
  double reference_time = 1.0; // s, T: how fast the reference velocity follows the odometry
  double bias_time = 0.0;      // s, T_b: how fast the reference learns the accelerometer's bias (0: not learnt)
  // Sliding feet (estimation/FootSlideDetector.h, with slip_speed as its slide speed): its low-pass time;
  // 0 = off (every stance foot keeps its contact trust in the leg odometry, the estimator as before).
  double foot_slide_time = 0.0;  // s
  static TractionSettings load(const YAML::Node& node, const std::string& prefix);
};

struct TractionEstimate {
  double mu = 0.0;           // friction coefficient for the MPC's pyramid (commanded-force units)
  double force_limit = 0.0;  // N, the largest manipulation force per horizontal axis traction allows:
                             // mu times the robot's weight (setWeight())
  double slip = 0.0;         // m/s, the slip of the last finished episode
  double drift = 0.0;        // m/s, |d| now (horizontal; 0 while no foot counts)
  Vec3 accel_bias = Vec3::Zero();  // m/s^2, the accelerometer bias the reference has learnt (trunk frame)
  bool slipping = false;     // the last finished episode slipped
  long slips = 0;            // episodes that slipped since reset
};

class TractionEstimator {
 public:
  // mu_nominal: the MPC's configured mu (start value; settings.mu_max is the ceiling); weight: the robot's
  // nominal m g, N, the weight force_limit uses until setWeight().
  TractionEstimator(const TractionSettings& settings, double mu_nominal, double weight);
  void reset();
  // One tick of dt. accel_world: the trunk's acceleration from the IMU, gravity removed, world frame;
  // leg_velocity: per leg, the trunk velocity its kinematics give if its foot is still (world frame);
  // trust: per leg in [0, 1], the estimator's (0 in swing); stance: the scheduled contact; ratio: the
  // largest tangential/normal ratio among the forces commanded to the stance feet at this tick; load_ratio:
  // that of their sum (0: none, the ceiling stays the nominal mu). forces_applied false: the legs did not
  // apply the MPC's forces at this tick (the joint-PD stand of a stale plan or of failed solves): what the
  // feet do then says nothing about the ground at a commanded ratio, so the episode under way is dropped
  // unjudged (its slip, ratio and load), as is every episode with such a tick; the reference filter and
  // mu's move towards its ceiling go on. Without this, a 0.25 s MPC stall mid-push read the stand's own
  // foot motion as a slip at a commanded ratio of 0 and cut mu to mu_min (rostest a1_sim, mpc_stall).
  // body_to_world: the trunk's rotation (the frame the accelerometer bias is learnt in).
  const TractionEstimate& update(const Vec3& accel_world, const PerLeg<Vec3>& leg_velocity,
                                 const PerLeg<double>& trust, const PerLeg<bool>& stance, double ratio, double dt,
                                 double load_ratio = 0.0, bool forces_applied = true,
                                 const Mat3& body_to_world = Mat3::Identity());
  // The robot's weight (N, > 0; the weight estimate, in commanded-force units) that force_limit is mu times,
  // from the next update() on; throws std::invalid_argument otherwise.
  void setWeight(double weight);
  // The ceiling mu_hat moves to while no slip is seen.
  double ceiling() const;
  const TractionEstimate& estimate() const { return out_; }
  const TractionSettings& settings() const { return settings_; }

 private:
  void finishEpisode();
  // mu times the weight: in steady pushing the MPC's horizontal forces sum to F_b, and per axis its square
  // pyramid lets them sum to at most mu times the normal forces, whose mean is the weight.
  double forceLimit(double mu) const;

  TractionSettings settings_;
  double mu_nominal_;
  double nominal_weight_;         // N, m g of config/a1.yaml
  double weight_;                 // N, setWeight()'s (the nominal until then and after reset())
  TractionEstimate out_;
  PerLeg<double> trusted_for_{};  // s since each foot was first trusted in its current stance
  PerLeg<bool> feet_{};           // the feet counted in the current episode
  bool have_ref_ = false;         // v_ref_ has been set from the odometry
  Vec3 v_ref_ = Vec3::Zero();
  Vec3 bias_step_ = Vec3::Zero();   // the current episode's change of b_hat, applied if it did not slip
  Vec3 d_sum_ = Vec3::Zero();     // sum of d over the current episode
  int d_count_ = 0;
  double ratio_max_ = 0.0;        // the largest commanded ratio of the current episode
  double load_sum_ = 0.0;         // sum of the load ratio over the current episode's ticks with a load
  int load_count_ = 0;
  double load_ = 0.0;             // the mean load ratio of the last episode that had one
  double held_max_ = 0.0;         // the ceiling's cap above the nominal: mu_max, lowered by every slip
  bool episode_void_ = false;     // the current episode had a tick without the MPC's forces: not judged
};

}  // namespace adaptive_locomanip
