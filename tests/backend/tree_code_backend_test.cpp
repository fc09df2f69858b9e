// The back-end that sends large Biot–Savart sums to the cpu tree code
// (backends/tree_code_backend.hpp): small sums, influence matrices and F1A
// stay the wrapped back-end's, bit for bit; large sums carry only the tree
// code's own error.
#include "rotornoise/backends/tree_code_backend.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

namespace rotornoise::backends {
namespace {

/// Short cored segments and targets in a unit cube 100 m from the origin.
struct Cloud {
  std::vector<VortexSegment> segments;
  std::vector<Vec3> targets;
};

Cloud random_cloud(std::size_t segments, std::size_t targets, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto point = [&] { return Vec3{100.0 + unit(rng), unit(rng), unit(rng)}; };
  Cloud cloud;
  for (std::size_t j = 0; j < segments; ++j) {
    const Vec3 start = point();
    const Vec3 step{0.1 * (unit(rng) - 0.5), 0.1 * (unit(rng) - 0.5), 0.1 * (unit(rng) - 0.5)};
    cloud.segments.push_back({start, start + step, 2.0 * unit(rng) - 1.0, 0.01});
  }
  for (std::size_t i = 0; i < targets; ++i) {
    cloud.targets.push_back(point());
  }
  return cloud;
}

std::vector<Vec3> velocities_of(const Backend& backend, const Cloud& cloud) {
  std::vector<Vec3> velocities(cloud.targets.size());
  backend.induced_velocities(cloud.targets, cloud.segments, VortexCoreModel::vatistas, velocities);
  return velocities;
}

BiotSavartSettings tree_settings(std::size_t min_segments) {
  BiotSavartSettings settings;
  settings.summation = BiotSavartSummation::tree;
  settings.min_segments = min_segments;
  return settings;
}

TEST(TreeCodeBackend, DirectSummationIsTheWrappedBackEndItself) {
  std::unique_ptr<Backend> cpu = make_backend(BackendKind::cpu);
  const Backend* address = cpu.get();
  EXPECT_EQ(with_biot_savart_summation(std::move(cpu), {}).get(), address);
}

TEST(TreeCodeBackend, CallsBelowTheCrossoverAreTheWrappedBackEndsBitForBit) {
  const Cloud cloud = random_cloud(299, 101, 7);
  const auto tree = with_biot_savart_summation(make_backend(BackendKind::cpu), tree_settings(300));
  const std::vector<Vec3> direct = velocities_of(*make_backend(BackendKind::cpu), cloud);
  const std::vector<Vec3> mine = velocities_of(*tree, cloud);
  for (std::size_t i = 0; i < direct.size(); ++i) {
    EXPECT_EQ(mine[i], direct[i]) << "target " << i;
  }
  EXPECT_EQ(tree->kind(), BackendKind::cpu);
  EXPECT_NE(tree->description().find("tree code"), std::string::npos) << tree->description();
}

TEST(TreeCodeBackend, CallsAboveTheCrossoverCarryOnlyTheTreeCodesError) {
  const Cloud cloud = random_cloud(2000, 333, 11);
  const auto tree = with_biot_savart_summation(make_backend(BackendKind::cpu), tree_settings(300));
  const std::vector<Vec3> direct = velocities_of(*make_backend(BackendKind::reference), cloud);
  const std::vector<Vec3> mine = velocities_of(*tree, cloud);
  double worst = 0.0;
  double peak = 0.0;
  for (std::size_t i = 0; i < direct.size(); ++i) {
    worst = std::max(worst, norm(mine[i] - direct[i]));
    peak = std::max(peak, norm(direct[i]));
  }
  // At theta = 0.5 the tree code's own test measured at most 6.6e-4 (random
  // cloud) and 5.1e-3 (helical sheet) of the peak (tree_biot_savart_test.cpp);
  // this cloud of short, thin-cored segments gave 5.3e-3, so 1e-2. A wrong
  // threshold or a direct sum would show as 0 error: the tree must actually
  // have been used.
  EXPECT_LE(worst, 1e-2 * peak);
  EXPECT_GT(worst, 1e-12 * peak);
}

TEST(TreeCodeBackend, InfluenceMatricesAreTheWrappedBackEndsBitForBit) {
  const Cloud cloud = random_cloud(0, 40, 3);
  std::vector<VortexRing> rings;
  for (std::size_t j = 0; j < 35; ++j) {
    const Vec3 corner = cloud.targets[j] + Vec3{0.0, 0.0, 0.05};
    rings.push_back({{corner, corner + Vec3{0.1, 0.0, 0.0}, corner + Vec3{0.1, 0.1, 0.0},
                      corner + Vec3{0.0, 0.1, 0.0}},
                     0.01});
  }
  const std::vector<Vec3> normals(cloud.targets.size(), Vec3{0.0, 0.0, 1.0});
  const auto tree = with_biot_savart_summation(make_backend(BackendKind::cpu), tree_settings(1));
  std::vector<double> direct(cloud.targets.size() * rings.size());
  std::vector<double> mine(direct.size());
  make_backend(BackendKind::cpu)
      ->influence_matrix(cloud.targets, normals, rings, VortexCoreModel::vatistas, direct);
  tree->influence_matrix(cloud.targets, normals, rings, VortexCoreModel::vatistas, mine);
  EXPECT_EQ(mine, direct);
}

TEST(TreeCodeBackend, CrossoverIsTheBackEndsUnlessGiven) {
  // The measured crossovers of tree_code_backend.hpp, per back-end.
  BiotSavartSettings settings;
  settings.summation = BiotSavartSummation::tree;
  EXPECT_EQ(tree_min_segments(settings, BackendKind::cpu), 300U);
  EXPECT_EQ(tree_min_segments(settings, BackendKind::reference), 300U);
  EXPECT_GT(tree_min_segments(settings, BackendKind::cuda), 300U);
  settings.min_segments = 7;
  EXPECT_EQ(tree_min_segments(settings, BackendKind::cuda), 7U);
  EXPECT_EQ(tree_min_segments(settings, BackendKind::cpu), 7U);
}

TEST(TreeCodeBackend, RefusesAnOpeningAngleOfOne) {
  BiotSavartSettings settings = tree_settings(300);
  settings.tree.opening_angle = 1.0;
  EXPECT_THROW(
      static_cast<void>(with_biot_savart_summation(make_backend(BackendKind::cpu), settings)),
      std::invalid_argument);
}

}  // namespace
}  // namespace rotornoise::backends
