// The Barnes–Hut tree code (backends/tree_biot_savart.hpp) against the
// reference direct sum: exact at opening angle 0, bounded and convergent
// errors at theta > 0, and the cell expansion against analytic far fields.
#include "rotornoise/backends/tree_biot_savart.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "backend/backend_tolerance.hpp"
#include "backend/random_vortex_inputs.hpp"
#include "backend/tree_code_test_inputs.hpp"
#include "backends/reference/backend.hpp"
#include "backends/segment_multipole.hpp"
#include "rotornoise/core/constants.hpp"

namespace rotornoise::backends {
namespace {

using consistency::kCoreModels;
using consistency::kOffset;
using consistency::random_direction;
using consistency::random_point;
using tree_test::awkward_targets;
using tree_test::helical_sheet;
using tree_test::random_segments;
using tree_test::reference_sum;
using tree_test::relative_errors;
using tree_test::RelativeErrors;

std::vector<Vec3> tree_sum(std::span<const Vec3> targets, std::span<const VortexSegment> segments,
                           VortexCoreModel core, const TreeCodeOptions& options,
                           TreeCodeCounts* counts = nullptr) {
  // NaN first: the tree code must overwrite every entry.
  std::vector<Vec3> velocities(targets.size(), Vec3{std::nan(""), std::nan(""), std::nan("")});
  const TreeCodeCounts c = tree_induced_velocities(targets, segments, core, velocities, options);
  if (counts != nullptr) {
    *counts = c;
  }
  return velocities;
}

TEST(TreeBiotSavart, OpeningAngleZeroIsTheDirectSum) {
  // theta = 0 opens every cell, so every segment is summed with the cpu
  // back-end's kernel, only in tree order: the cpu back-end's error model
  // (tests/backend/backend_consistency_test.cpp: 1e-12 of the sum of the
  // contributions' magnitudes, plus the reference's own cancellation term).
  constexpr consistency::Tolerance kTolerance{1e-12, 0.0};
  constexpr std::size_t kSizes[] = {1, 31, 33, 1000, 5000};
  std::mt19937 rng(20240611);
  for (VortexCoreModel core : kCoreModels) {
    for (std::size_t segment_count : kSizes) {
      for (std::size_t leaf_size : {std::size_t{1}, std::size_t{16}}) {
        SCOPED_TRACE(std::to_string(segment_count) + " segments, leaf size " +
                     std::to_string(leaf_size) + ", core " + std::string(to_string(core)));
        const std::vector<VortexSegment> segments = random_segments(rng, segment_count);
        const std::vector<Vec3> targets = awkward_targets(rng, segments, 97, 12);
        TreeCodeCounts counts;
        const std::vector<Vec3> actual =
            tree_sum(targets, segments, core, {0.0, leaf_size, 2}, &counts);
        const std::vector<Vec3> expected = reference_sum(targets, segments, core);
        EXPECT_EQ(counts.expansion_interactions, 0U);
        // Every segment that induces anything, once per target.
        const auto kept = static_cast<std::size_t>(std::count_if(
            segments.begin(), segments.end(),
            [](const VortexSegment& s) { return s.circulation != 0.0 && s.end != s.start; }));
        EXPECT_EQ(counts.direct_interactions, kept * targets.size());
        tree_test::expect_within_tolerance(targets, segments, core, kTolerance, actual, expected);
      }
    }
  }
}

/// tree_test::expect_errors_below for the cpu tree code (leaf size 16, order 2).
void expect_errors_below(const std::vector<VortexSegment>& segments,
                         const std::vector<Vec3>& targets,
                         std::span<const tree_test::ErrorBound> bounds, const std::string& name) {
  tree_test::expect_errors_below(
      segments, targets, bounds, name,
      [&](VortexCoreModel core, double theta, TreeCodeCounts& counts) {
        return tree_sum(targets, segments, core, {theta, 16, 2}, &counts);
      });
}

TEST(TreeBiotSavart, RelativeErrorIsBoundedOnARandomCloud) {
  std::mt19937 rng(7);
  const std::vector<VortexSegment> segments = random_segments(rng, 5000);
  const std::vector<Vec3> targets = awkward_targets(rng, segments, 2000, 20);
  expect_errors_below(segments, targets, tree_test::kRandomCloudBounds, "random cloud");
}

TEST(TreeBiotSavart, RelativeErrorIsBoundedOnAHelicalSheet) {
  const std::vector<VortexSegment> segments = helical_sheet(72, 18);
  std::mt19937 rng(8);
  std::vector<Vec3> targets;
  for (std::size_t j = 0; j < segments.size(); j += 2) {
    targets.push_back(segments[j].start);  // the wake nodes, as the solver's targets
  }
  std::cout << "[ measured ] helical sheet: " << segments.size() << " segments, " << targets.size()
            << " targets\n";
  expect_errors_below(segments, targets, tree_test::kHelicalSheetBounds, "helical sheet");
}

TEST(TreeBiotSavart, ErrorFallsWithTheOpeningAngle) {
  // The RMS relative error for theta from 0.8 to 0.2, for each expansion
  // order p. Each accepted cell errs by O(theta^(p+1)) of its own velocity
  // (CellExpansionConvergesAtItsOrderInTheFarField), and a smaller theta also
  // leaves fewer, farther cells to the expansions, so the whole sum converges
  // faster: measured fitted orders 2.97, 3.87, 4.69 (about p + 3). Required:
  // a monotone fall and at least p + 1.5.
  std::mt19937 rng(11);
  const std::vector<VortexSegment> segments = random_segments(rng, 5000);
  const std::vector<Vec3> targets = awkward_targets(rng, segments, 1000, 0);
  const VortexCoreModel core = VortexCoreModel::vatistas;
  const std::vector<Vec3> expected = reference_sum(targets, segments, core);
  constexpr double kThetas[] = {0.8, 0.6, 0.4, 0.3, 0.2};
  for (int order = 0; order <= 2; ++order) {
    std::vector<double> rms;
    for (double theta : kThetas) {
      rms.push_back(
          relative_errors(tree_sum(targets, segments, core, {theta, 16, order}), expected).rms);
    }
    std::cout << "[ measured ] order " << order << ", rms relative error at theta";
    for (std::size_t k = 0; k < rms.size(); ++k) {
      std::cout << ' ' << kThetas[k] << ": " << rms[k];
    }
    const double slope =
        std::log(rms.front() / rms.back()) / std::log(kThetas[0] / kThetas[std::size(kThetas) - 1]);
    std::cout << "; fitted order " << slope << '\n';
    for (std::size_t k = 1; k < rms.size(); ++k) {
      EXPECT_LT(rms[k], rms[k - 1]) << "order " << order << ", theta " << kThetas[k];
    }
    EXPECT_GT(slope, order + 1.5) << "order " << order;
  }
}

TEST(TreeBiotSavart, OneSegmentFarAwayIsAVortexElement) {
  // The sign of the order-0 term: u = -(1/4 pi) (r x alpha) / |r|^3 with
  // alpha = Gamma l at the midpoint, against the exact segment. The relative
  // difference is O((|l| / |r|)^2): the first moment about the midpoint is 0.
  const VortexSegment segment{kOffset, kOffset + Vec3{0.1, 0.05, -0.02}, 1.7, 0.01};
  const Vec3 midpoint = (segment.start + segment.end) * 0.5;
  const Vec3 alpha = (segment.end - segment.start) * segment.circulation;
  std::mt19937 rng(3);
  for (int k = 0; k < 20; ++k) {
    const Vec3 r = random_direction(rng) * 10.0;
    const Vec3 element = cross(r, alpha) * (-1.0 / (4.0 * pi * std::pow(norm(r), 3)));
    for (VortexCoreModel core : kCoreModels) {
      const Vec3 exact = reference::segment_induced_velocity(midpoint + r, segment, core);
      // (|l| / |r|)^2 = 1.3e-4, times 2 for the angular factors.
      EXPECT_LT(norm(exact - element), 3e-4 * norm(exact) + 1e-18);
    }
    cpu::SegmentMultipole expansion(midpoint);
    expansion.add(segment);
    expansion.make_second_moment_traceless();
    EXPECT_LT(norm(expansion.velocity<0>(midpoint + r) - element), 1e-14 * norm(element));
  }
}

TEST(TreeBiotSavart, SquareRingExpandsToTheDipoleField) {
  // A closed loop has no total vorticity, and its first moment is the dipole
  // u = (3 (m . e) e - m) / (4 pi r^3), m = Gamma S n (e = R / r): the vortex
  // analogue of a magnetic dipole (Saffman, Vortex Dynamics, 1992, sec. 3.3).
  // Its second moment vanishes for a square centred at c (point symmetry),
  // so the order-1 and order-2 expansions are the dipole to round-off.
  const double a = 0.2;
  const double gamma = 1.3;
  const Vec3 c = kOffset;
  const Vec3 corners[] = {c + Vec3{-a / 2, -a / 2, 0}, c + Vec3{a / 2, -a / 2, 0},
                          c + Vec3{a / 2, a / 2, 0}, c + Vec3{-a / 2, a / 2, 0}};
  cpu::SegmentMultipole expansion(c);
  for (int side = 0; side < 4; ++side) {
    expansion.add({corners[side], corners[(side + 1) % 4], gamma, 0.0});
  }
  expansion.make_second_moment_traceless();
  const Vec3 m{0.0, 0.0, gamma * a * a};
  std::mt19937 rng(4);
  for (int k = 0; k < 20; ++k) {
    const Vec3 e = random_direction(rng);
    const double r = 3.0;
    const Vec3 dipole = (e * (3.0 * dot(m, e)) - m) / (4.0 * pi * r * r * r);
    EXPECT_LT(norm(expansion.velocity<0>(c + e * r)), 1e-15 * norm(dipole));
    EXPECT_LT(norm(expansion.velocity<1>(c + e * r) - dipole), 1e-13 * norm(dipole));
    EXPECT_LT(norm(expansion.velocity<2>(c + e * r) - dipole), 1e-13 * norm(dipole));
  }
}

TEST(TreeBiotSavart, ExpansionInFloatIsTheDoubleOneToFloatRoundOff) {
  // The cuda tree code evaluates the same expansion_velocity in float, from
  // moments rounded to float, with R = x - c in float. Each of its some 60
  // operations rounds by 2^-24 = 6e-8 relative to the terms it combines, so
  // the difference is a few 1e-7 of the sum of the terms' sizes (measured: at
  // most 3.2e-7 over these 50 points, rounding of R and the moments included);
  // 2e-6 leaves a factor of 6.
  std::mt19937 rng(6);
  const Vec3 c{1.5, -0.7, 0.4};  // a local-frame centre, as on the GPU
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  cpu::SegmentMultipole expansion(c);
  for (int j = 0; j < 40; ++j) {
    const Vec3 start = c + random_direction(rng) * (0.3 * unit(rng));
    expansion.add({start, start + random_direction(rng) * 0.2, unit(rng) - 0.5, 0.02});
  }
  expansion.make_second_moment_traceless();
  std::array<float, kMultipoleMoments> rounded{};
  for (int k = 0; k < kMultipoleMoments; ++k) {
    rounded[k] = static_cast<float>(expansion.moments[k]);
  }
  for (int k = 0; k < 50; ++k) {
    const Vec3 r = random_direction(rng) * (2.0 + 10.0 * unit(rng));
    const Vec3 exact = expansion.velocity<2>(c + r);
    float u[3];
    expansion_velocity<2>(rounded.data(), static_cast<float>(r.x), static_cast<float>(r.y),
                          static_cast<float>(r.z), u);
    const Vec3 in_float{u[0], u[1], u[2]};
    // The size of the terms: |A| / r^2, 3 |M| / r^3 and 7.5 |Q| / r^4 (the
    // largest moment of each order; a random cell's A does not vanish).
    const auto largest = [&](int from, int to) {
      double value = 0.0;
      for (int m = from; m < to; ++m) {
        value = std::max(value, std::abs(expansion.moments[m]));
      }
      return value;
    };
    const double distance = norm(r);
    const double scale = largest(0, 3) / std::pow(distance, 2) +
                         3.0 * largest(3, 12) / std::pow(distance, 3) +
                         7.5 * largest(12, 30) / std::pow(distance, 4);
    EXPECT_LT(norm(in_float - exact), 2e-6 * scale) << "at |R| = " << norm(r);
  }
}

TEST(TreeBiotSavart, TranslatedMomentsAreTheMomentsAboutTheNewCentre) {
  // The cuda tree code sums a cell's moments from its children's, moved to
  // its centre (add_translated_moments). Moving is exact algebra, so the sums
  // must agree with the moments taken about the new centre directly to double
  // round-off: terms of size |alpha| |d|^2 <= 1 summed over 60 segments in
  // two orders differ by some 1e-15; 1e-13 of the largest moment allows for
  // the largest moment being smaller than some terms.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Vec3 parent = kOffset;
  const std::array<Vec3, 3> child_centres = {
      parent + Vec3{0.4, -0.1, 0.2}, parent + Vec3{-0.3, 0.5, 0.0}, parent + Vec3{0.1, 0.2, -0.6}};
  cpu::SegmentMultipole direct(parent);
  std::array<double, kMultipoleMoments> moved{};
  for (const Vec3& c : child_centres) {
    cpu::SegmentMultipole child(c);
    for (int j = 0; j < 20; ++j) {
      const Vec3 start = c + random_direction(rng) * (0.3 * unit(rng));
      const VortexSegment segment{start, start + random_direction(rng) * 0.2, unit(rng) - 0.5,
                                  0.02};
      child.add(segment);
      direct.add(segment);
    }
    const Vec3 t = c - parent;
    const double tv[3] = {t.x, t.y, t.z};
    add_translated_moments(moved.data(), child.moments.data(), tv);
  }
  double largest = 0.0;
  for (double value : direct.moments) {
    largest = std::max(largest, std::abs(value));
  }
  for (int k = 0; k < kMultipoleMoments; ++k) {
    EXPECT_NEAR(moved[k], direct.moments[k], 1e-13 * largest) << "moment " << k;
  }
}

TEST(TreeBiotSavart, CellExpansionConvergesAtItsOrderInTheFarField) {
  // One cell of 40 random segments within about 0.5 of c, seen from distance
  // D: the truncation error after order p is O(rho^(p+1) / D^(p+3)), so the
  // relative error falls as D^-(p+1). Doubling D must divide it by about
  // 2^(p+1); allowed: 2^(p+0.7) (the next order's term is not negligible at
  // D / rho = 4).
  std::mt19937 rng(5);
  const Vec3 c = kOffset;
  std::vector<VortexSegment> segments;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int j = 0; j < 40; ++j) {
    const Vec3 start = c + random_direction(rng) * (0.3 * unit(rng));
    segments.push_back({start, start + random_direction(rng) * 0.2, unit(rng) - 0.5, 0.02});
  }
  cpu::SegmentMultipole expansion(c);
  for (const VortexSegment& s : segments) {
    expansion.add(s);
  }
  expansion.make_second_moment_traceless();
  std::vector<Vec3> directions;
  for (int k = 0; k < 50; ++k) {
    directions.push_back(random_direction(rng));
  }
  for (VortexCoreModel core : kCoreModels) {
    for (int order = 0; order <= 2; ++order) {
      std::vector<double> errors;
      for (double distance : {2.0, 4.0, 8.0, 16.0}) {
        std::vector<Vec3> targets;
        for (const Vec3& e : directions) {
          targets.push_back(c + e * distance);
        }
        const std::vector<Vec3> exact = reference_sum(targets, segments, core);
        std::vector<Vec3> approximate;
        for (const Vec3& t : targets) {
          approximate.push_back(expansion.velocity(t, order));
        }
        errors.push_back(relative_errors(approximate, exact).max);
      }
      for (std::size_t k = 1; k < errors.size(); ++k) {
        SCOPED_TRACE("order " + std::to_string(order) + ", core " + std::string(to_string(core)));
        EXPECT_GT(errors[k - 1] / errors[k], std::pow(2.0, order + 0.7))
            << errors[k - 1] << " -> " << errors[k];
      }
    }
  }
}

TEST(TreeBiotSavart, CoincidentSegmentsBeyondTheLeafSize) {
  // 100 copies of one segment: no split separates them, the depth limit stops
  // the tree. Plus a cloud, so that the far cells are expanded.
  std::mt19937 rng(9);
  std::vector<VortexSegment> segments = random_segments(rng, 300);
  const VortexSegment copy{kOffset, kOffset + Vec3{0.1, 0.0, 0.0}, 0.5, 0.02};
  segments.insert(segments.end(), 100, copy);
  const std::vector<Vec3> targets = awkward_targets(rng, segments, 200, 0);
  for (VortexCoreModel core : kCoreModels) {
    const std::vector<Vec3> expected = reference_sum(targets, segments, core);
    EXPECT_LT(relative_errors(tree_sum(targets, segments, core, {0.0, 4, 2}), expected).max, 1e-12);
    EXPECT_LT(relative_errors(tree_sum(targets, segments, core, {0.5, 4, 2}), expected).max, 1e-2);
  }
}

TEST(TreeBiotSavart, OneTreeServesManyTargetSets) {
  // The solver evaluates wake nodes and collocation points against the same
  // segments: one tree, two target sets, each the one-shot result to the bit
  // (each target's sum does not depend on the other targets or the threads).
  std::mt19937 rng(10);
  const std::vector<VortexSegment> segments = random_segments(rng, 2000);
  const TreeBiotSavart tree(segments, VortexCoreModel::lamb_oseen, {0.5, 8, 2});
  EXPECT_LT(tree.segment_count(), segments.size());  // zero-length and zero-circulation left out
  EXPECT_GT(tree.cell_count(), 2000U / 8U);
  for (std::size_t count : {1, 500}) {
    const std::vector<Vec3> targets = awkward_targets(rng, segments, count, 3);
    std::vector<Vec3> from_tree(targets.size());
    tree.induced_velocities(targets, from_tree);
    EXPECT_EQ(from_tree, tree_sum(targets, segments, VortexCoreModel::lamb_oseen, {0.5, 8, 2}));
  }
}

TEST(TreeBiotSavart, EmptyAndDegenerateInputs) {
  std::mt19937 rng(12);
  const std::vector<Vec3> targets = awkward_targets(rng, {}, 5, 0);
  const std::vector<VortexSegment> none;
  EXPECT_EQ(tree_sum(targets, none, VortexCoreModel::vatistas, {}), std::vector<Vec3>(5));
  // Only zero-circulation and zero-length segments: nothing in the tree.
  const std::vector<VortexSegment> inert{{kOffset, kOffset + Vec3{1, 0, 0}, 0.0, 0.1},
                                         {kOffset, kOffset, 2.0, 0.1}};
  EXPECT_EQ(TreeBiotSavart(inert, VortexCoreModel::rankine).segment_count(), 0U);
  EXPECT_EQ(tree_sum(targets, inert, VortexCoreModel::rankine, {}), std::vector<Vec3>(5));
  EXPECT_TRUE(tree_sum({}, random_segments(rng, 10), VortexCoreModel::vatistas, {}).empty());
}

TEST(TreeBiotSavart, RejectsBadOptionsAndSizes) {
  std::mt19937 rng(13);
  const std::vector<VortexSegment> segments = random_segments(rng, 10);
  const auto build = [&](const TreeCodeOptions& options) {
    return TreeBiotSavart(segments, VortexCoreModel::vatistas, options);
  };
  EXPECT_THROW(build({-0.1, 16, 2}), std::invalid_argument);
  EXPECT_THROW(build({1.0, 16, 2}), std::invalid_argument);
  EXPECT_THROW(build({std::nan(""), 16, 2}), std::invalid_argument);
  EXPECT_THROW(build({0.5, 0, 2}), std::invalid_argument);
  EXPECT_THROW(build({0.5, 16, 3}), std::invalid_argument);
  EXPECT_THROW(build({0.5, 16, -1}), std::invalid_argument);
  const std::vector<Vec3> targets = awkward_targets(rng, segments, 3, 0);
  std::vector<Vec3> too_few(2);
  EXPECT_THROW(build({}).induced_velocities(targets, too_few), std::invalid_argument);
  EXPECT_THROW(tree_induced_velocities(targets, segments, VortexCoreModel::vatistas, too_few, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace rotornoise::backends
