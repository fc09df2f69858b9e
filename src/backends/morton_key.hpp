#pragma once
// The Morton (Z-order) key of a point, shared by the cpu and cuda tree codes
// (cpu/tree_biot_savart.cpp orders its targets by it; cuda/tree_biot_savart.cu
// sorts segments and targets by it): 21 bits per axis interleaved, so that
// points close in the key are close in space.
#include <cstdint>

#include "rotornoise/core/host_device.hpp"

namespace rotornoise::backends {

/// The key of the point (x, y, z), given relative to the centre of a cube of
/// half side `half_side`; points outside are clamped onto the cube, and a
/// cube of zero size gives every point the key of its centre cell.
RN_HOST_DEVICE inline std::uint64_t morton_key(double x, double y, double z, double half_side) {
  constexpr double kCells = 2097152.0;  // 2^21
  const double scale = half_side > 0.0 ? kCells / (2.0 * half_side) : 0.0;
  const auto spread = [scale](double value) {
    const double q = value * scale + 0.5 * kCells;
    const double clamped = q < 0.0 ? 0.0 : (q > kCells - 1.0 ? kCells - 1.0 : q);
    // Insert two zero bits between the 21 bits of the cell index.
    auto v = static_cast<std::uint64_t>(clamped) & 0x1fffffULL;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  return spread(x) | spread(y) << 1 | spread(z) << 2;
}

}  // namespace rotornoise::backends
