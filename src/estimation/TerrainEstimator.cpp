#include "adaptive_locomanip/estimation/TerrainEstimator.h"

#include <cmath>

namespace adaptive_locomanip {

void TerrainEstimator::reset(const PerLeg<Vec3>& foot_pos_world) {
  contact_ = foot_pos_world;
  fit();
}

void TerrainEstimator::update(const PerLeg<Vec3>& foot_pos_world, const PerLeg<bool>& firm_stance) {
  bool changed = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (firm_stance[leg]) {
      contact_[leg] = foot_pos_world[leg];
      changed = true;
    }
  }
  if (changed) fit();
}

void TerrainEstimator::fit() {
  Eigen::Matrix<double, kNumLegs, 3> A;
  Eigen::Matrix<double, kNumLegs, 1> z;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    A.row(leg) << 1.0, contact_[leg].x(), contact_[leg].y();
    z[leg] = contact_[leg].z() - foot_radius_;
  }
  const Eigen::Vector3d abc = (A.transpose() * A).ldlt().solve(A.transpose() * z);
  if (abc.allFinite()) {
    a_ = abc[0];
    b_ = abc[1];
    c_ = abc[2];
  }
}

double TerrainEstimator::bodyPitch(double yaw) const {
  const double rise = b_ * std::cos(yaw) + c_ * std::sin(yaw);  // dz per metre along the heading
  return -std::atan(rise);
}

}  // namespace adaptive_locomanip
