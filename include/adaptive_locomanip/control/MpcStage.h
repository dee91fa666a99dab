#pragma once
// Stage 4 of the control tick: the unified 16-state MPC (13-state baseline when adaptation is off),
// solved every control.mpc_period and at every contact change, its forces held in between. Its reference
// starts from an anchor kept within control.max_position_error of the robot (Cheetah-Software). A failed
// solve is counted and the last good solution goes on, shifted to the current time (its horizon row at
// each tick, stance legs only); control.max_failed_solves failed solves in a row, a shift past its
// horizon, or no good solution yet: safe_stand (the leg stage's joint-PD stand) until a solve succeeds.
// Its gravity is the robot's estimated weight (EstimationOutput::weight, the estimation stage's
// WeightEstimator: the mean of the vertical forces the legs applied) over the nominal mass.
#include <memory>

#include "adaptive_locomanip/common/LogHistogram.h"
#include "adaptive_locomanip/control/ControllerSettings.h"
#include "adaptive_locomanip/control/DesiredTrajectory.h"
#include "adaptive_locomanip/control/StageTypes.h"
#include "adaptive_locomanip/estimation/TractionEstimator.h"
#include "adaptive_locomanip/model/RobotParams.h"
#include "adaptive_locomanip/mpc/UnifiedMpc.h"

namespace adaptive_locomanip {

// Fixed memory however long the robot runs: the tick never allocates for statistics.
struct MpcStats {
  long solves = 0;
  long failures = 0;
  long shifted_ticks = 0;  // ticks given the previous solution, shifted, after a failed solve
  long safe_stands = 0;    // times the stage went to the safe stand
  LogHistogram solve_ms{kSolveMsMin, kSolveMsMax, kSolveMsResolution};  // wall-clock per solve
  long iterations_total = 0;
  double itersMean() const { return solves ? static_cast<double>(iterations_total) / solves : 0.0; }

  static constexpr double kSolveMsMin = 1e-3;          // ms
  static constexpr double kSolveMsMax = 1e4;           // ms
  static constexpr double kSolveMsResolution = 0.01;   // percentiles to 0.5 %
};

class MpcStage {
 public:
  MpcStage(const RobotParams& params, const ControllerSettings& settings);
  // All four feet in stance carrying the weight evenly.
  void reset();
  // From the tick's estimate: the body state, the fall (the last forces are held once fallen) and the weight
  // (gravity g x weight / (m0 g); it must be positive and finite, else std::invalid_argument). `traction`
  // (optional; nullptr: mpc.mu) gives the friction coefficient of the pyramid.
  const MpcStageOutput& update(const EstimationOutput& estimation, const TerrainEstimator& terrain,
                               const DesiredSample& desired, const GaitOutput& gait, const Vec3& F_b_world,
                               const TractionEstimate* traction = nullptr);

  // New cost weights from the next solve on; throws ConfigError (MpcWeights::validate) and keeps the
  // previous ones when one is bad.
  void setWeights(const MpcWeights& weights);

  const MpcStageOutput& output() const { return out_; }
  const MpcStats& stats() const { return stats_; }
  // The MPC of the last solve (its lastInput(), lastProblem(): benchmark recording).
  const UnifiedMpc& mpc() const { return *mpc_; }

 private:
  void solve(const BodyState& body, const TerrainEstimator& terrain, const DesiredSample& desired,
             const GaitOutput& gait, const Vec3& F_b_world, double mu, double weight);
  // After a failed solve: the last good solution at gait.t (its row then), or the safe stand.
  void applyPrevious(const GaitOutput& gait);

  RobotParams params_;
  ControllerSettings settings_;
  std::unique_ptr<UnifiedMpc> mpc_;
  double nominal_weight_;  // N, m0 g
  DesiredTrajectory desired_;  // restored from the gait stage's sample for the horizon reference
  Eigen::Vector2d anchor_offset_ = Eigen::Vector2d::Zero();  // MPC reference anchor minus the desired position, m
  double last_mpc_time_ = 0.0;
  double last_good_mpc_time_ = 0.0;
  std::vector<PerLeg<Vec3>> good_forces_;  // the last good solve's forces over its horizon
  bool have_good_ = false;
  int failed_in_row_ = 0;
  MpcInput input_;
  MpcStats stats_;
  MpcStageOutput out_;
};

}  // namespace adaptive_locomanip
