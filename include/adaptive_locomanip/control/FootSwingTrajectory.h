#pragma once
// A swing foot's path from lift-off to touchdown: horizontal cubic blend, vertical rise to
// `height` above the higher end point at mid-swing and back down, with zero velocity at both ends.
#include "adaptive_locomanip/common/Types.h"

namespace adaptive_locomanip {

struct SwingPoint {
  Vec3 pos = Vec3::Zero();
  Vec3 vel = Vec3::Zero();
};

// phase in [0, 1], duration in s; positions in any fixed frame (we use world).
SwingPoint footSwingPoint(const Vec3& start, const Vec3& end, double height, double phase, double duration);

}  // namespace adaptive_locomanip
