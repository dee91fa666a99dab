#include "adaptive_locomanip/control/MpcStage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "adaptive_locomanip/common/Rotation.h"
#include "adaptive_locomanip/control/FootholdPlanner.h"
#include "adaptive_locomanip/qp/IpoptQpSolver.h"
#include "adaptive_locomanip/qp/IpoptRuntime.h"

namespace adaptive_locomanip {

namespace {
// "Never solved": far enough in the past that the first tick solves and no hold applies.
constexpr double kLongAgo = -1e9;
// Slack on the solve period so that a tick landing on it by rounding still solves.
constexpr double kPeriodSlack = 1e-9;
// Slack on the row index of the shifted solution (a tick landing on a row boundary by rounding).
constexpr double kRowSlack = 1e-9;
}  // namespace

MpcStage::MpcStage(const RobotParams& params, const ControllerSettings& settings)
    : params_(params),
      settings_(settings),
      nominal_weight_(params.srb_mass * params.gravity),
      desired_(settings.trajectory) {
  SrbModelParams model;
  model.mass = params.srb_mass;
  model.inertia_body = params.srb_inertia.asDiagonal();
  MpcSettings mpc = settings.mpc;
  mpc.manipulation_states = settings.adaptive_enabled;
  requireIpoptRuntime(settings.qp);  // refuses to build a controller on a wrong factorisation or clock
  mpc_ = std::make_unique<UnifiedMpc>(mpc, model, std::make_unique<IpoptQpSolver>(settings.qp));
  input_.x_des.resize(mpc.horizon);
  input_.contact.resize(mpc.horizon);
  good_forces_.resize(mpc.horizon);
  reset();
}

void MpcStage::setWeights(const MpcWeights& weights) {
  mpc_->setWeights(weights);
  settings_.mpc.Q = weights.Q;
  settings_.mpc.R = weights.R;
}

void MpcStage::reset() {
  anchor_offset_.setZero();
  last_mpc_time_ = last_good_mpc_time_ = kLongAgo;
  have_good_ = false;
  failed_in_row_ = 0;
  out_.safe_stand = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    out_.contact[leg] = true;
    out_.force_world[leg] = Vec3(0.0, 0.0, params_.srb_mass * params_.gravity / kNumLegs);
  }
  out_.fresh = false;
  out_.status = QpStatus::Success;
  out_.solve_ms = 0.0;
  out_.iterations = 0;
}

const MpcStageOutput& MpcStage::update(const EstimationOutput& estimation, const TerrainEstimator& terrain,
                                       const DesiredSample& desired, const GaitOutput& gait, const Vec3& F_b_world,
                                       const TractionEstimate* traction) {
  out_.fresh = false;
  if (estimation.fallen) return out_;
  if (!(estimation.weight > 0.0) || !std::isfinite(estimation.weight)) {
    throw std::invalid_argument("MpcStage: estimation.weight must be positive and finite (N), got " +
                                std::to_string(estimation.weight));
  }
  if (gait.t - last_mpc_time_ >= settings_.mpc_period - kPeriodSlack || gait.contact != out_.contact) {
    solve(estimation.body, terrain, desired, gait, F_b_world, traction ? traction->mu : 0.0, estimation.weight);
  } else if (failed_in_row_ > 0 && !out_.safe_stand) {
    applyPrevious(gait);  // between solves, the shifted solution moves on with time
  }
  return out_;
}

void MpcStage::solve(const BodyState& body, const TerrainEstimator& terrain, const DesiredSample& desired,
                     const GaitOutput& gait, const Vec3& F_b_world, double mu, double weight) {
  const MpcSettings& ms = mpc_->settings();
  desired_.restore(desired);
  SrbState& x0 = input_.x0;
  const double yaw = desired.yaw + wrapAngle(body.rpy.z() - desired.yaw);
  // The model's nominal mass times this gravity is the estimated weight.
  const double gravity = params_.gravity * (weight / nominal_weight_);
  x0 << body.pos, body.rpy.x(), body.rpy.y(), yaw, body.vel, body.omega_world, gravity;
  const double pitch_ground = terrain.bodyPitch(desired.yaw);
  // The MPC's own desired position, as Cheetah-Software's ConvexMPCLocomotion keeps it
  // (world_position_desired): an anchor that moves with the desired velocity and is re-set to at most
  // max_position_error from the robot (per horizontal axis) whenever it falls further behind or ahead,
  // so the locomotion MPC tracks velocity and recovers position gently instead of winding up a position
  // error. The anchor is kept as an offset from the integrated command, which the adaptive layer (F_b)
  // tracks unclamped.
  for (int i = 0; i < 2; ++i) {
    const double anchor = desired.position[i] + anchor_offset_[i];
    const double clamped =
        body.pos[i] + std::clamp(anchor - body.pos[i], -settings_.max_position_error, settings_.max_position_error);
    anchor_offset_[i] = clamped - desired.position[i];
  }
  const Vec3 shift(anchor_offset_[0], anchor_offset_[1], 0.0);
  for (int k = 0; k < ms.horizon; ++k) {
    SrbState xd = desired_.reference(k + 1, ms.dt, 0.0, pitch_ground, gravity);
    xd.head<3>() += shift;
    xd[2] = terrain.heightAt(xd[0], xd[1]) + settings_.trajectory.body_height;
    input_.x_des[k] = xd;
    input_.contact[k] = gait.contact_table[k];
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 foot = gait.contact[leg] ? body.foot_pos_world[leg]
                                        : plannedFoothold(leg, params_, settings_.swing, body, gait, desired, terrain);
    input_.foot_rel_world[leg] = foot - body.pos;
  }
  input_.F_b = F_b_world;
  input_.ground_normal = terrain.normal();
  input_.mu = mu;

  const auto start = std::chrono::steady_clock::now();
  const MpcOutput out = mpc_->solve(input_);
  const double ms_elapsed =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ++stats_.solves;
  stats_.solve_ms.add(ms_elapsed);
  stats_.iterations_total += out.iterations;
  last_mpc_time_ = gait.t;
  out_.contact = gait.contact;
  out_.fresh = true;
  out_.status = out.status;
  out_.solve_ms = ms_elapsed;
  out_.iterations = out.iterations;

  if (out.status == QpStatus::Success) {
    out_.force_world = out.force_world;
    mpc_->lastSolutionForces(&good_forces_);
    have_good_ = true;
    last_good_mpc_time_ = gait.t;
    failed_in_row_ = 0;
    out_.safe_stand = false;
    return;
  }
  ++stats_.failures;
  ++failed_in_row_;
  applyPrevious(gait);
}

void MpcStage::applyPrevious(const GaitOutput& gait) {
  const int row = static_cast<int>(std::floor((gait.t - last_good_mpc_time_) / mpc_->settings().dt + kRowSlack));
  if (!have_good_ || failed_in_row_ >= settings_.max_failed_solves || row >= static_cast<int>(good_forces_.size())) {
    if (!out_.safe_stand) ++stats_.safe_stands;
    out_.safe_stand = true;
    for (Vec3& f : out_.force_world) f.setZero();
    return;
  }
  ++stats_.shifted_ticks;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    out_.force_world[leg] = gait.contact[leg] ? good_forces_[row][leg] : Vec3::Zero();
  }
}

}  // namespace adaptive_locomanip
