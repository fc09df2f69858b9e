#pragma once
// The bounding box of a call's points (staged_copy.hpp finds it).
#include <algorithm>

#include "rotornoise/core/vec3.hpp"

namespace rotornoise::backends {

struct PointBounds {
  Vec3 low;
  Vec3 high;

  void include(const Vec3& p) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  }
  void include(const PointBounds& other) {
    include(other.low);
    include(other.high);
  }
};

}  // namespace rotornoise::backends
