#pragma once
// On-line estimate of the robot's weight (the controller is never told the true mass), for the MPC's
// gravity term (docs/ARCHITECTURE.md, "The robot's weight").
//
// The MPC plans with config/a1.yaml's nominal mass m0 and, without this, with m0 g of gravity. On a robot
// of another mass it then stands at the height where its height feedback makes up the difference (a 20 %
// lighter A1 stood 5 cm high). Over any stretch of time the robot's height stays bounded, so by Newton the
// mean vertical ground force equals the weight: W = mean(sum F_z) - m mean(z'') with mean(z'') -> 0. The
// estimate is that mean: a first-order low-pass (time constant T) of the vertical forces the MPC commanded
// to the stance feet, held within [min_ratio, max_ratio] m0 g. The MPC then plans with gravity
// g W_hat / (m0 g) (its model's m0 times that is W_hat).
//
// Why it does not wind up. It is a filter of a force the robot actually applied, not an integral of an
// error: whatever the trot's vertical ripple or a steady height offset the MPC keeps, W_hat can only move
// to the mean of what was commanded, and that mean is tied to the weight by the bounded height. (Adapting
// theta_z from s_z integrated the height error and reached 4.7 kg on the nominal robot in a trot.)
// The commanded forces also carry the joints' losses: W_hat is the weight in commanded-force units,
// which is what the MPC needs to command.
#include <string>

#include <yaml-cpp/yaml.h>

namespace adaptive_locomanip {

struct WeightSettings {
  bool enabled = true;        // false: the MPC keeps the nominal weight (the controller as before)
  double time_constant = 1.0; // s, T of the low-pass
  double min_ratio = 0.6;     // bounds of W_hat / (m0 g)
  double max_ratio = 1.5;
  static WeightSettings load(const YAML::Node& node, const std::string& prefix);
};

class WeightEstimator {
 public:
  // nominal_weight: m0 g of config/a1.yaml, N (> 0).
  WeightEstimator(const WeightSettings& settings, double nominal_weight);
  // W_hat = m0 g.
  void reset();
  // One step of dt (s, >= 0) with the sum of the vertical (world z) ground forces commanded to the
  // stance feet over it, N. Returns ratio(). Disabled: stays at 1.
  double update(double vertical_force, double dt);
  double weight() const { return weight_; }               // N
  double ratio() const { return weight_ / nominal_; }     // W_hat / (m0 g)
  const WeightSettings& settings() const { return settings_; }

 private:
  WeightSettings settings_;
  double nominal_;
  double weight_;
};

}  // namespace adaptive_locomanip
