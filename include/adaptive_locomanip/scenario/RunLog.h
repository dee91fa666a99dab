#pragma once
// log.csv: one row per `log_every` ticks, written by the in-process runner and by the graph's metrics
// node alike (scripts/plot_run.py reads either). The graph's ground truth has no foot slip (-1).
#include <limits>
#include <ostream>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/StageTypes.h"

namespace adaptive_locomanip {

struct RunLogRow {
  double t = 0.0;  // s, after the step
  GroundTruth truth;
  double forward_velocity_mean = 0.0;
  BodyState estimate;
  DesiredSample desired;
  AdaptiveState adaptive;
  Vec3 F_b_world = Vec3::Zero();
  PerLeg<Vec3> ground_forces{};
  PerLeg<bool> contact{};
  PerLeg<double> foot_force{};
  bool fallen = false;
  double traction_mu = kNotKnown;  // the traction estimate's mu (NaN where the writer has none)
  double slip = kNotKnown;         // m/s, its last stance episode's slip
  double slip_drift = kNotKnown;   // m/s, its running episode's odometry-accelerometer disagreement
  double terrain_pitch = kNotKnown;  // rad, the terrain estimate's pitch along the heading (nose-down positive)
  double weight_ratio = kNotKnown;   // the weight estimate (EstimationOutput::weight) over the nominal weight
  static constexpr double kNotKnown = std::numeric_limits<double>::quiet_NaN();
};

void writeRunLogHeader(std::ostream& os);
void writeRunLogRow(std::ostream& os, const RunLogRow& row);

}  // namespace adaptive_locomanip
