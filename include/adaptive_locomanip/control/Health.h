#pragma once
// What the nodes' diagnostics report about the core's stages (ROS-free: the nodes only copy the verdict
// into diagnostic_msgs). Each check gives a level and one line saying why.
#include <string>

#include <Eigen/Dense>

#include "adaptive_locomanip/adaptive/AdaptiveForceEstimator.h"
#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

enum class HealthLevel { Ok, Warn, Error };

struct Health {
  HealthLevel level = HealthLevel::Ok;
  std::string message = "ok";
};

struct EstimatorHealthLimits {
  // An A1 does not run faster: Unitree's specification gives 3.3 m/s as its top speed.
  static constexpr double kMaxPlausibleSpeed = 3.3;  // m/s
  // The filter's velocity standard deviation (per world axis) beyond which the estimate is not trusted.
  // Measured: at most 0.028 m/s in the 1 s reports of an 8 s push_5kg through the graph, noise on
  // (test_diagnostics_graph prints it); 0.2 leaves a margin of 7 and is still below the commanded
  // speeds the estimate must resolve.
  static constexpr double kMaxVelocityStd = 0.2;  // m/s
};

// Error: the state or the covariance is not finite, or the robot has fallen. Warn: the speed beyond
// kMaxPlausibleSpeed or a velocity standard deviation beyond kMaxVelocityStd. `P`: the filter's 18 x 18
// covariance [p, v, p_foot] (StateEstimator::covariance()).
Health estimatorHealth(const BodyState& body, bool fallen, const Eigen::Matrix<double, 18, 18>& P);

// Warn while the adaptive law saturates: a component of F_b clamped to force_max, m_hat at 0 < bound =
// mass_hat_max or a theta_hat component at theta_hat_max (projection active). Error: a non-finite estimate.
Health adaptiveHealth(const AdaptiveState& state, const AdaptiveSettings& settings);

// The MPC over one reporting window: `solves` run, `failures` of them failed. Ok without failure; Warn
// when some failed or none ran (stalled, or the robot fell: the MPC stops solving); Error when all failed.
Health mpcHealth(long solves, long failures);

}  // namespace adaptive_locomanip
