#pragma once
// Inputs and error measures of the tree-code tests, shared by the cpu tree
// code's (tests/backend/tree_biot_savart_test.cpp) and the cuda tree code's
// (tests/gpu/cuda_tree_code_test.cpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <vector>

#include "backend/random_vortex_inputs.hpp"
#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/vec3.hpp"

namespace rotornoise::backends::tree_test {

using consistency::kOffset;
using consistency::random_point;

/// `random_count` random points, then for each of the first `awkward_count`
/// segments: its endpoints, its midpoint (on the segment), a point a tenth
/// of the core radius off its midpoint (inside the core) and one 1e-9 off.
inline std::vector<Vec3> awkward_targets(std::mt19937& rng, std::span<const VortexSegment> segments,
                                         std::size_t random_count, std::size_t awkward_count) {
  std::vector<Vec3> targets;
  for (std::size_t i = 0; i < random_count; ++i) {
    targets.push_back(random_point(rng));
  }
  for (const VortexSegment& s : segments.first(std::min(awkward_count, segments.size()))) {
    const Vec3 midpoint = (s.start + s.end) * 0.5;
    const Vec3 across = normalized(cross(s.end - s.start + Vec3{1e-3, 0.0, 0.0}, Vec3{0, 0, 1}));
    targets.push_back(s.start);
    targets.push_back(s.end);
    targets.push_back(midpoint);
    targets.push_back(midpoint + across * (0.1 * s.core_radius));
    targets.push_back(midpoint + across * 1e-9);
  }
  return targets;
}

/// A wake-like sheet: the edges of a ring lattice on a contracting helix
/// (2 blades, `rows` rows of 10 degrees, `stations` spanwise nodes), each edge
/// with its net circulation, as aero/lattice_segments.hpp reduces a wake.
/// Closed loops: a cell's total vorticity nearly cancels, so the first moment
/// carries its far field.
inline std::vector<VortexSegment> helical_sheet(int rows, int stations) {
  std::vector<VortexSegment> segments;
  const double step = degrees_to_radians(10.0);
  const auto node = [&](int blade, int row, int station) {
    const double age = row * step;
    const double span = 0.2 + 0.8 * station / (stations - 1.0);
    const double radius = span * (0.78 + 0.22 * std::exp(-age / pi));
    const double azimuth = pi * blade - age;
    return kOffset + Vec3{radius * std::cos(azimuth), radius * std::sin(azimuth), -0.03 * age};
  };
  const auto ring = [&](int row, int station) {
    // Blade-like loading with a slow unsteadiness, zero at the root and tip.
    const double span = 0.2 + 0.8 * (station + 0.5) / (stations - 1.0);
    return span * span * std::sqrt(std::max(0.0, 1.0 - span * span)) * (1.0 + 0.2 * std::sin(row));
  };
  for (int blade = 0; blade < 2; ++blade) {
    for (int row = 0; row <= rows; ++row) {
      const double core = 0.01 + 0.002 * row;
      for (int station = 0; station < stations; ++station) {
        const double inboard = station > 0 && row < rows ? ring(row, station - 1) : 0.0;
        const double outboard = station < stations - 1 && row < rows ? ring(row, station) : 0.0;
        if (row < rows) {
          segments.push_back(
              {node(blade, row, station), node(blade, row + 1, station), outboard - inboard, core});
        }
        if (station < stations - 1) {
          const double before = row > 0 ? ring(row - 1, station) : 0.0;
          const double after = row < rows ? ring(row, station) : 0.0;
          segments.push_back(
              {node(blade, row, station + 1), node(blade, row, station), after - before, core});
        }
      }
    }
  }
  return segments;
}

struct RelativeErrors {
  double max = 0.0;  ///< max_i |u_i - v_i| / max_i |v_i|
  double rms = 0.0;  ///< sqrt(sum |u_i - v_i|^2 / sum |v_i|^2)
};

inline RelativeErrors relative_errors(std::span<const Vec3> actual,
                                      std::span<const Vec3> expected) {
  double largest_error = 0.0;
  double largest = 0.0;
  double error_squares = 0.0;
  double squares = 0.0;
  for (std::size_t i = 0; i < actual.size(); ++i) {
    const double e = norm(actual[i] - expected[i]);
    largest_error = std::max(largest_error, e);
    largest = std::max(largest, norm(expected[i]));
    error_squares += e * e;
    squares += norm_squared(expected[i]);
  }
  return {largest_error / largest, std::sqrt(error_squares / squares)};
}

}  // namespace rotornoise::backends::tree_test
