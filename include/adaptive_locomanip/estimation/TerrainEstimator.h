#pragma once
// Ground plane z = a + b x + c y fitted through the latest stance positions of the four feet (paper
// Sec. V-C: the slope is estimated from the foot placements so the body can be kept parallel to it).
// The controller never knows the terrain: only the feet it has stood on.
#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

class TerrainEstimator {
 public:
  explicit TerrainEstimator(double foot_radius) : foot_radius_(foot_radius) {}
  // All feet on the ground at their current estimated positions.
  void reset(const PerLeg<Vec3>& foot_pos_world);
  // Records the positions of the feet that are firmly in stance, then refits the plane.
  void update(const PerLeg<Vec3>& foot_pos_world, const PerLeg<bool>& firm_stance);

  double heightAt(double x, double y) const { return a_ + b_ * x + c_ * y; }
  // Pitch (ZYX, nose-down positive) that keeps a body with heading `yaw` parallel to the plane.
  double bodyPitch(double yaw) const;
  Vec3 normal() const { return Vec3(-b_, -c_, 1.0).normalized(); }

 private:
  void fit();
  double foot_radius_;
  PerLeg<Vec3> contact_{};
  double a_ = 0.0, b_ = 0.0, c_ = 0.0;
};

}  // namespace adaptive_locomanip
