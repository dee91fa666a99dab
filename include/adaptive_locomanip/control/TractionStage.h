#pragma once
// Between estimation and the adaptive layer: the traction estimate (estimation/TractionEstimator.h) from
// the estimator's leg odometry and accelerometer and the forces the MPC commanded to the stance feet for
// this tick. Part of the adaptive controller; the baseline keeps the MPC's configured mu.
//
// The bound on F_b (TractionEstimate::force_limit) is mu_hat times the robot's weight estimate, the one the
// estimation stage made at this tick (EstimationOutput::weight) and the MPC plans with. The adaptive stage
// adds its margin (K_D x boundary_layer at or above mpc.mu) from its live gains.
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/EstimationStage.h"
#include "adaptive_locomanip/control/StageTypes.h"
#include "adaptive_locomanip/estimation/FootSlideDetector.h"
#include "adaptive_locomanip/estimation/TractionEstimator.h"
#include "adaptive_locomanip/model/RobotParams.h"

namespace adaptive_locomanip {

class TractionStage {
 public:
  TractionStage(const RobotParams& params, const ControllerSettings& settings);
  void reset();
  // `applied`: the MPC stage's output the legs apply at this tick (from the previous tick's solve or hold);
  // with safe_stand (the legs stood on joint PD, no force applied) the tick judges no slip (TractionEstimator).
  // Holds the last estimate once the robot has fallen.
  const TractionEstimate& update(const EstimationStage& estimation, const MpcStageOutput& applied);

  const TractionEstimate& output() const { return estimator_.estimate(); }
  bool enabled() const { return enabled_; }
  // Per leg, the leg odometry's trust in the stance foot (FootSlideDetector) from this tick's update: the
  // estimation stage uses it at the next tick.
  const PerLeg<double>& footTrust() const { return slide_.trust(); }
  const FootSlideDetector& footSlide() const { return slide_; }
  // The largest tangential/normal ratio in the MPC's pyramid's measure (pyramidRatio(), terrain frame)
  // among the forces on the stance legs; 0 when none pushes on the ground.
  static double commandedRatio(const PerLeg<Vec3>& force_world, const PerLeg<bool>& contact, const Vec3& normal,
                               FrictionPyramid pyramid);
  // The whole robot's load: Square and Octagon, the pyramid's ratio of the sum of those forces (opposite
  // tangential forces cancel; the feet's pyramids of one mu sum to that pyramid of their summed normal
  // force, so this is the smallest mu under which the stance feet can make the sum); Inscribed, the stance
  // feet's tangential measures |t1.f| + |t2.f| summed over their normal forces summed (what a foot pushes
  // sideways uses up its friction even where another foot pushes the other way). 0 when they do not push
  // on the ground.
  static double loadRatio(const PerLeg<Vec3>& force_world, const PerLeg<bool>& contact, const Vec3& normal,
                          FrictionPyramid pyramid);

 private:
  bool enabled_;
  double dt_;
  FrictionPyramid pyramid_;
  TractionEstimator estimator_;
  FootSlideDetector slide_;
};

}  // namespace adaptive_locomanip
