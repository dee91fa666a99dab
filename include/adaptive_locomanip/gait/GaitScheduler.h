#pragma once
// Periodic gait from per-leg phase offsets and a duty factor: independent contact booleans per leg
// (s_phi in {1 contact, 0 swing}), each leg's stance/swing phase, and the contact table over a horizon.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

struct GaitSettings {
  std::string name = "trot";
  double period = 0.4;                        // s
  double duty = 0.5;                          // fraction of the period in stance; 1 = always stance
  PerLeg<double> offset{{0.0, 0.5, 0.5, 0.0}};  // phase offsets FR, FL, RR, RL in [0, 1)
  // Loads gait `name` from the mapping `node` (whose dotted name is `prefix`) holding one entry per gait.
  static GaitSettings load(const YAML::Node& node, const std::string& prefix, const std::string& name);
};

class GaitScheduler {
 public:
  explicit GaitScheduler(const GaitSettings& settings);
  void setGait(const GaitSettings& settings);  // takes effect from the next update
  void update(double t);                       // s, absolute time

  bool inContact(int leg) const { return contact_[leg]; }
  PerLeg<bool> contact() const { return contact_; }
  // Progress through the current stance or swing phase of `leg`, in [0, 1).
  double stancePhase(int leg) const { return stance_phase_[leg]; }
  double swingPhase(int leg) const { return swing_phase_[leg]; }
  double stanceDuration() const { return settings_.duty * settings_.period; }
  double swingDuration() const { return (1.0 - settings_.duty) * settings_.period; }
  // Contact booleans at t + k dt, k = 0..horizon-1.
  std::vector<PerLeg<bool>> contactTable(double t, int horizon, double dt) const;
  // Contact of `leg` at absolute time t under the current gait.
  bool contactAt(int leg, double t) const;
  const GaitSettings& settings() const { return settings_; }

 private:
  GaitSettings settings_;
  PerLeg<bool> contact_{};
  PerLeg<double> stance_phase_{};
  PerLeg<double> swing_phase_{};
};

}  // namespace adaptive_locomanip
