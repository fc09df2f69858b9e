#pragma once
// Inputs, error measures and error bounds of the tree-code tests, shared by the cpu tree
// code's (tests/backend/tree_biot_savart_test.cpp) and the cuda tree code's
// (tests/gpu/cuda_tree_code_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iostream>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "backend/backend_tolerance.hpp"
#include "backend/random_vortex_inputs.hpp"
#include "rotornoise/backends/backend.hpp"
#include "rotornoise/backends/tree_biot_savart.hpp"
#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/vec3.hpp"

namespace rotornoise::backends::tree_test {

using consistency::kOffset;
using consistency::random_direction;
using consistency::random_point;

/// A cloud in the cube kOffset +- 1: lengths 0.05 to 0.5, circulation -2 to 2,
/// a quarter of the cores zero and the rest 0.02 to 0.1, with zero-length
/// (j % 11 == 5) and zero-circulation (j % 13 == 7) segments among them.
inline std::vector<VortexSegment> random_segments(std::mt19937& rng, std::size_t count) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<VortexSegment> segments(count);
  for (std::size_t j = 0; j < count; ++j) {
    VortexSegment& s = segments[j];
    s.start = random_point(rng);
    s.end = s.start + random_direction(rng) * (0.05 + 0.45 * unit(rng));
    s.circulation = -2.0 + 4.0 * unit(rng);
    s.core_radius = unit(rng) < 0.25 ? 0.0 : 0.02 + 0.08 * unit(rng);
    if (j % 11 == 5) {
      s.end = s.start;
    }
    if (j % 13 == 7) {
      s.circulation = 0.0;
    }
  }
  return segments;
}

inline std::vector<Vec3> reference_sum(std::span<const Vec3> targets,
                                       std::span<const VortexSegment> segments,
                                       VortexCoreModel core) {
  std::vector<Vec3> velocities(targets.size());
  make_backend(BackendKind::reference)->induced_velocities(targets, segments, core, velocities);
  return velocities;
}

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

// Error bounds for theta > 0 (expansion order 2). A priori, the expansion of
// one cell seen under the ratio rho / |x - c| <= theta errs by about
// theta^3 / (1 - theta) of that cell's velocity (the tail of the Taylor series
// in |delta| / |R|): 0.04, 0.25 and 1.1 for theta = 0.3, 0.5, 0.7. The measured
// errors of the whole sum are 20 to 300 times lower, since most of the velocity
// comes from the near field, which is summed exactly, and the errors of many
// cells add with random signs. The bounds are twice the worst value measured
// over the three core models (printed as "[ measured ]"; the cpu sums do
// not depend on the thread count), so they catch a regression of one order: the
// first-order expansion already errs 5 to 6 times more at theta = 0.3.
struct ErrorBound {
  double theta;
  double max;
  double rms;
};

/// Random cloud (random_segments(7, 5000), 2000 + 20 x 5 awkward targets).
/// Measured on the cpu (max, rms): theta 0.3: 5.5e-5, 1.8e-4; 0.5: 6.6e-4,
/// 1.9e-3; 0.7: 2.96e-3, 8.4e-3 (the largest |u| is at targets inside cores,
/// so the max-norm ratio is the smaller one here).
inline constexpr ErrorBound kRandomCloudBounds[] = {
    {0.3, 1.2e-4, 4e-4}, {0.5, 1.5e-3, 4e-3}, {0.7, 6e-3, 1.7e-2}};
/// Helical sheet (helical_sheet(72, 18), every other segment's start).
/// Measured on the cpu (max, rms): theta 0.3: 6.7e-4, 3.9e-4; 0.5: 5.1e-3,
/// 2.7e-3; 0.7: 1.26e-2, 1.0e-2. Larger than in the cloud: the loops'
/// vorticity cancels, so the velocity is smaller against the cells' moments.
inline constexpr ErrorBound kHelicalSheetBounds[] = {
    {0.3, 1.5e-3, 8e-4}, {0.5, 1.1e-2, 6e-3}, {0.7, 2.6e-2, 2e-2}};

/// Every target's velocity within `tolerance` of the reference's
/// (consistency::allowed_error); the first 5 failures are reported.
inline void expect_within_tolerance(std::span<const Vec3> targets,
                                    std::span<const VortexSegment> segments, VortexCoreModel core,
                                    const consistency::Tolerance& tolerance,
                                    std::span<const Vec3> actual, std::span<const Vec3> expected) {
  const double radius = consistency::half_diagonal(targets, segments);
  int failures = 0;
  for (std::size_t i = 0; i < targets.size() && failures < 5; ++i) {
    const double error = norm(actual[i] - expected[i]);
    const double allowed =
        consistency::allowed_error(targets[i], segments, core, tolerance, radius);
    if (!(error <= allowed)) {
      ++failures;
      ADD_FAILURE() << "target " << i << ": |error| " << error << " > allowed " << allowed;
    }
  }
}

/// A tree code's velocities at opening angle theta, its work in `counts`.
using TreeSum =
    std::function<std::vector<Vec3>(VortexCoreModel core, double theta, TreeCodeCounts& counts)>;

/// For every core model and bound: `tree_sum`'s errors against the reference
/// below the bound, and some cells expanded from opening angle
/// `expansions_from` on. Prints the measured errors and work ("[ measured ]").
inline void expect_errors_below(const std::vector<VortexSegment>& segments,
                                const std::vector<Vec3>& targets,
                                std::span<const ErrorBound> bounds, const std::string& name,
                                const TreeSum& tree_sum, double expansions_from = 0.0) {
  const auto per_target = [&](std::size_t work) {
    return static_cast<double>(work) / static_cast<double>(targets.size());
  };
  for (VortexCoreModel core : consistency::kCoreModels) {
    const std::vector<Vec3> expected = reference_sum(targets, segments, core);
    for (const ErrorBound& bound : bounds) {
      SCOPED_TRACE(name + ", theta " + std::to_string(bound.theta) + ", core " +
                   std::string(to_string(core)));
      TreeCodeCounts counts;
      const RelativeErrors errors = relative_errors(tree_sum(core, bound.theta, counts), expected);
      std::cout << "[ measured ] " << name << ", " << to_string(core) << ", theta " << bound.theta
                << ": max " << errors.max << ", rms " << errors.rms << ", direct/target "
                << per_target(counts.direct_interactions) << ", cells/target "
                << per_target(counts.expansion_interactions) << '\n';
      EXPECT_LT(errors.max, bound.max);
      EXPECT_LT(errors.rms, bound.rms);
      if (bound.theta >= expansions_from) {
        EXPECT_GT(counts.expansion_interactions, 0U);
      }
    }
  }
}

}  // namespace rotornoise::backends::tree_test
