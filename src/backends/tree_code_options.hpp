#pragma once
// The range checks of TreeCodeOptions that the cpu and cuda tree codes share
// (the cpu tree code also checks its leaf size; the cuda one has fixed leaves).
#include <stdexcept>

#include "rotornoise/backends/tree_biot_savart.hpp"

namespace rotornoise::backends {

/// Throws std::invalid_argument unless the opening angle lies in [0, 1) and
/// the expansion order is 0, 1 or 2.
inline void check_opening_angle_and_order(const TreeCodeOptions& options) {
  if (!(options.opening_angle >= 0.0 && options.opening_angle < 1.0)) {
    // The expansion converges only for cells seen under an angle below 1.
    throw std::invalid_argument("TreeBiotSavart: opening_angle must lie in [0, 1)");
  }
  if (options.expansion_order < 0 || options.expansion_order > 2) {
    throw std::invalid_argument("TreeBiotSavart: expansion_order must be 0, 1 or 2");
  }
}

}  // namespace rotornoise::backends
