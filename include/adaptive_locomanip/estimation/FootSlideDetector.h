#pragma once
// Which stance feet slide, from what a real A1 has: each stance foot's leg odometry (the trunk velocity its
// kinematics give if the foot is still) and the force commanded to it. A sliding foot moves against the
// friction the ground puts on it, which is its tangential ground force, so its odometry reads the trunk
// faster than it moves along that force, by the sliding speed; a foot that holds reads the trunk's own
// velocity. Hence a stance foot whose odometry exceeds another stance foot's along its own commanded
// tangential force is taken to slide by that excess (the largest over the other feet, low-passed over
// time_constant from its touchdown), and its trust for the odometry is 1 up to slide_speed, falling
// linearly to 0 at twice it (docs/ARCHITECTURE.md "Sliding feet"). Feet that slide alike (the whole robot
// sliding) are not told apart here: that is the traction estimate's (TractionEstimator).
#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

struct FootSlideSettings {
  double slide_speed = 0.06;   // m/s, excess up to which a foot keeps full trust (0 trust at twice it)
  double time_constant = 0.0;  // s, low-pass of the excess; 0 = off (every trust factor 1)
};

class FootSlideDetector {
 public:
  explicit FootSlideDetector(const FootSlideSettings& settings);
  void reset();
  // leg_velocity: per leg, the trunk velocity its kinematics give (world); stance: the scheduled stance
  // (the excess restarts from 0 at each touchdown); trust: the contact trust (a foot with none is neither
  // compared nor a comparison: a sliding foot chatters, its force dropping to zero for a few ms, and its
  // excess is held through that); force_world: the force commanded to each leg (on the robot); normal: the
  // ground's normal. Returns the odometry trust factor per leg (1 in swing).
  const PerLeg<double>& update(const PerLeg<Vec3>& leg_velocity, const PerLeg<bool>& stance,
                               const PerLeg<double>& trust, const PerLeg<Vec3>& force_world, const Vec3& normal,
                               double dt);
  const PerLeg<double>& trust() const { return trust_; }
  const PerLeg<double>& excess() const { return excess_; }  // m/s, low-passed, 0 in swing

 private:
  FootSlideSettings settings_;
  PerLeg<double> excess_{};
  PerLeg<double> trust_{1.0, 1.0, 1.0, 1.0};
};

}  // namespace adaptive_locomanip
