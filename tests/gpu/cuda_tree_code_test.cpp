// The cuda tree code (src/backends/cuda/tree_biot_savart.hpp) against the
// reference direct sum: the cuda direct sum's error at opening angle 0, the
// cpu tree code's error bounds at theta > 0, awkward sizes (a warp of
// targets partly filled, a leaf of segments partly filled, one segment),
// targets on segments and inside cores, and the wrapper back-end that
// with_biot_savart_summation makes on cuda. Skipped without a GPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "backend/backend_tolerance.hpp"
#include "backend/random_vortex_inputs.hpp"
#include "backend/tree_code_test_inputs.hpp"
#include "gpu/cuda_tolerance.hpp"
#include "rotornoise/backends/backend.hpp"
#include "rotornoise/backends/tree_biot_savart.hpp"
#include "rotornoise/backends/tree_code_backend.hpp"

#if defined(ROTORNOISE_HAVE_CUDA_BACKEND)
#include "backends/cuda/tree_biot_savart.hpp"
#endif

namespace rotornoise::backends {
namespace {

using consistency::kCoreModels;
using consistency::kCudaTolerance;
using tree_test::awkward_targets;
using tree_test::helical_sheet;
using tree_test::random_segments;
using tree_test::reference_sum;
using tree_test::relative_errors;
using tree_test::RelativeErrors;

#if defined(ROTORNOISE_HAVE_CUDA_BACKEND)

class CudaTreeCode : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string reason = backend_unavailable_reason(BackendKind::cuda); !reason.empty()) {
      GTEST_SKIP() << "no CUDA device: " << reason;
    }
  }
};

/// The cuda tree code's velocities (NaN first: every entry must be written).
std::vector<Vec3> cuda_tree_sum(cuda::TreeBiotSavart& tree, std::span<const Vec3> targets,
                                std::span<const VortexSegment> segments, VortexCoreModel core,
                                TreeCodeCounts* counts = nullptr) {
  std::vector<Vec3> velocities(targets.size(), Vec3{std::nan(""), std::nan(""), std::nan("")});
  const TreeCodeCounts c = tree.induced_velocities(targets, segments, core, velocities);
  if (counts != nullptr) {
    *counts = c;
  }
  return velocities;
}

/// Every target within the cuda direct sum's tolerance of the reference.
void expect_within_cuda_tolerance(std::span<const Vec3> targets,
                                  std::span<const VortexSegment> segments, VortexCoreModel core,
                                  std::span<const Vec3> actual, std::span<const Vec3> expected) {
  tree_test::expect_within_tolerance(targets, segments, core, kCudaTolerance, actual, expected);
}

TEST_F(CudaTreeCode, OpeningAngleZeroIsTheDirectSumInFloat) {
  // theta = 0 accepts no cell, so every leaf is summed with the direct
  // kernel's interaction in runs of at most 32 (kFloatRun): the cuda direct
  // sum's tolerance (gpu/cuda_tolerance.hpp), targets on segments, at their
  // ends and inside cores included. Sizes: one segment (a tree of one leaf),
  // 31 and 33 (a leaf partly filled, two leaves), 1000 and 5000 (three and
  // four levels); 97 random targets and 5 awkward ones per segment (up to 12
  // segments): 102 or 157, so the last warp is partly filled.
  constexpr std::size_t kSizes[] = {1, 31, 33, 1000, 5000};
  std::mt19937 rng(20261213);
  cuda::TreeBiotSavart tree({0.0, 16, 2});
  for (VortexCoreModel core : kCoreModels) {
    for (std::size_t segment_count : kSizes) {
      SCOPED_TRACE(std::to_string(segment_count) + " segments, core " +
                   std::string(to_string(core)));
      const std::vector<VortexSegment> segments = random_segments(rng, segment_count);
      const std::vector<Vec3> targets = awkward_targets(rng, segments, 97, 12);
      TreeCodeCounts counts;
      const std::vector<Vec3> actual = cuda_tree_sum(tree, targets, segments, core, &counts);
      expect_within_cuda_tolerance(targets, segments, core, actual,
                                   reference_sum(targets, segments, core));
      EXPECT_EQ(counts.expansion_interactions, 0U);
      // Leaves whose segments all induce nothing are skipped; the others are summed whole.
      const auto kept = static_cast<std::size_t>(std::count_if(
          segments.begin(), segments.end(),
          [](const VortexSegment& s) { return s.circulation != 0.0 && s.end != s.start; }));
      EXPECT_GE(counts.direct_interactions, kept * targets.size());
      EXPECT_LE(counts.direct_interactions, segments.size() * targets.size());
    }
  }
}

// Bounds for theta > 0: the cpu tree code's, on the same inputs
// (tree_code_test_inputs.hpp). The cuda walk accepts a cell only where the
// cpu's per-target test would for every target of the warp's group, so the
// truncation error per cell is bounded alike; its cells (32-segment leaves,
// ranges of the Morton order) differ from the cpu's octree, so the sums'
// errors differ, and both are printed ("[ measured ]"; the cpu tree code's
// under "cpu tree"). Float adds some 1e-6 relative. At theta = 0.3 the
// group's box may leave no cell of the 2 m cloud far enough (32-segment
// cells some 0.7 m in radius need 2.3 m), so expansions are required from
// theta = 0.5 on.
void expect_errors_below(const std::vector<VortexSegment>& segments,
                         const std::vector<Vec3>& targets,
                         std::span<const tree_test::ErrorBound> bounds, const std::string& name) {
  tree_test::expect_errors_below(
      segments, targets, bounds, name + ", cuda tree",
      [&](VortexCoreModel core, double theta, TreeCodeCounts& counts) {
        cuda::TreeBiotSavart tree({theta, 16, 2});
        return cuda_tree_sum(tree, targets, segments, core, &counts);
      },
      0.5);
  for (VortexCoreModel core : kCoreModels) {
    const std::vector<Vec3> expected = reference_sum(targets, segments, core);
    for (const tree_test::ErrorBound& bound : bounds) {
      std::vector<Vec3> cpu(targets.size());
      tree_induced_velocities(targets, segments, core, cpu, {bound.theta, 16, 2});
      const RelativeErrors errors = relative_errors(cpu, expected);
      std::cout << "[ measured ] " << name << ", cpu tree, " << to_string(core) << ", theta "
                << bound.theta << ": max " << errors.max << ", rms " << errors.rms << '\n';
    }
  }
}

TEST_F(CudaTreeCode, RelativeErrorIsBoundedOnARandomCloud) {
  std::mt19937 rng(7);
  const std::vector<VortexSegment> segments = random_segments(rng, 5000);
  const std::vector<Vec3> targets = awkward_targets(rng, segments, 2000, 20);
  expect_errors_below(segments, targets, tree_test::kRandomCloudBounds, "random cloud");
}

TEST_F(CudaTreeCode, RelativeErrorIsBoundedOnAHelicalSheet) {
  const std::vector<VortexSegment> segments = helical_sheet(72, 18);
  std::vector<Vec3> targets;
  for (std::size_t j = 0; j < segments.size(); j += 2) {
    targets.push_back(segments[j].start);  // the wake nodes, as the solver's targets
  }
  expect_errors_below(segments, targets, tree_test::kHelicalSheetBounds, "helical sheet");
}

TEST_F(CudaTreeCode, AwkwardTargetCountsAndRepeatedCallsOfChangingSize) {
  // Target counts that fill no warp, one, or leave the last partly filled,
  // and segment counts that grow and shrink between calls of one object (its
  // device buffers are reused). At theta = 0 every call is held to the cuda
  // direct sum's tolerance (a relative bound of a theta > 0 tree code means
  // little for a single target); at theta = 0.5 the same call twice gives
  // the same bits and every value is finite.
  std::mt19937 rng(99);
  cuda::TreeBiotSavart exact({0.0, 16, 2});
  cuda::TreeBiotSavart tree({0.5, 16, 2});
  for (const auto& [target_count, segment_count] : {std::pair<std::size_t, std::size_t>{1, 4000},
                                                    {31, 33},
                                                    {33, 20000},
                                                    {1000, 1},
                                                    {1000, 6000},
                                                    {4097, 300}}) {
    SCOPED_TRACE(std::to_string(target_count) + " targets x " + std::to_string(segment_count) +
                 " segments");
    const std::vector<VortexSegment> segments = random_segments(rng, segment_count);
    const std::vector<Vec3> targets = awkward_targets(rng, segments, target_count, 0);
    const VortexCoreModel core = VortexCoreModel::vatistas;
    expect_within_cuda_tolerance(targets, segments, core,
                                 cuda_tree_sum(exact, targets, segments, core),
                                 reference_sum(targets, segments, core));
    const std::vector<Vec3> first = cuda_tree_sum(tree, targets, segments, core);
    EXPECT_TRUE(std::all_of(first.begin(), first.end(), [](const Vec3& v) {
      return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    }));
    EXPECT_TRUE(cuda_tree_sum(tree, targets, segments, core) == first);
  }
}

TEST_F(CudaTreeCode, WrapperSendsLargeSumsToTheGpuTreeCodeAndSmallOnesDirect) {
  BiotSavartSettings settings;
  settings.summation = BiotSavartSummation::tree;
  settings.min_segments = 1000;
  const auto tree = with_biot_savart_summation(make_backend(BackendKind::cuda), settings);
  EXPECT_EQ(tree->kind(), BackendKind::cuda);
  EXPECT_NE(tree->description().find("cuda tree code"), std::string::npos) << tree->description();
  const auto direct = make_backend(BackendKind::cuda);
  std::mt19937 rng(5);
  // Below the crossover: the cuda direct sum, bit for bit.
  const std::vector<VortexSegment> few = random_segments(rng, 999);
  const std::vector<Vec3> targets = awkward_targets(rng, few, 300, 5);
  std::vector<Vec3> expected(targets.size());
  std::vector<Vec3> actual(targets.size());
  direct->induced_velocities(targets, few, VortexCoreModel::vatistas, expected);
  tree->induced_velocities(targets, few, VortexCoreModel::vatistas, actual);
  EXPECT_TRUE(actual == expected);
  // At the crossover: the tree code, to its error.
  const std::vector<VortexSegment> many = random_segments(rng, 1000);
  tree->induced_velocities(targets, many, VortexCoreModel::vatistas, actual);
  cuda::TreeBiotSavart gpu_tree(settings.tree);
  EXPECT_TRUE(actual == cuda_tree_sum(gpu_tree, targets, many, VortexCoreModel::vatistas));
}

TEST_F(CudaTreeCode, RefusesOptionsOutsideTheirRanges) {
  EXPECT_THROW(cuda::TreeBiotSavart({1.0, 16, 2}), std::invalid_argument);
  EXPECT_THROW(cuda::TreeBiotSavart({-0.1, 16, 2}), std::invalid_argument);
  EXPECT_THROW(cuda::TreeBiotSavart({0.5, 16, 3}), std::invalid_argument);
  cuda::TreeBiotSavart tree({0.5, 16, 2});
  std::vector<Vec3> wrong_size(2);
  const std::vector<Vec3> targets(3);
  std::mt19937 rng(1);
  EXPECT_THROW(tree.induced_velocities(targets, random_segments(rng, 5), VortexCoreModel::vatistas,
                                       wrong_size),
               std::invalid_argument);
}

#endif

}  // namespace
}  // namespace rotornoise::backends
