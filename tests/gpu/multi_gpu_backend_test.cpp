// Biot–Savart over several GPUs through NCCL (multi_gpu_backend.hpp): on one
// GPU it must give the cuda back-end's velocities to the bit (the same
// kernel on the same inputs in the same frame; the in-place all-gather moves
// nothing), and on
// every GPU present the reference's within the cuda tolerance. Skipped, with
// the reason, without a GPU or without NCCL in the build.
#include "rotornoise/backends/multi_gpu_backend.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "../validation/wing_cases.hpp"
#include "backend/backend_tolerance.hpp"
#include "backend/random_vortex_inputs.hpp"
#include "gpu/cuda_tolerance.hpp"

namespace rotornoise::backends::consistency {
namespace {

std::vector<Vec3> velocities_of(const Backend& backend, std::span<const Vec3> targets,
                                std::span<const VortexSegment> segments) {
  std::vector<Vec3> velocities(targets.size(), Vec3{std::nan(""), 0.0, 0.0});
  backend.induced_velocities(targets, segments, VortexCoreModel::vatistas, velocities);
  return velocities;
}

// Awkward sizes: not multiples of the kernel's tiles, nor of the GPU count.
constexpr std::size_t kTargetCounts[] = {1, 31, 33, 1000};
constexpr std::size_t kSegmentCounts[] = {1, 33, 1000};

/// Calls check(targets, segments) on seeded random inputs of every pair of
/// those sizes.
template <typename Check>
void for_each_random_input(unsigned seed, Check check) {
  std::mt19937 rng(seed);
  for (const std::size_t target_count : kTargetCounts) {
    for (const std::size_t segment_count : kSegmentCounts) {
      const std::vector<Vec3> targets = random_points(rng, target_count);
      const std::vector<VortexSegment> segments = random_segments(rng, segment_count);
      check(targets, segments);
    }
  }
}

TEST(MultiGpuBackend, OneGpuGivesTheCudaBackendsVelocitiesToTheBit) {
  if (const std::string reason = multi_gpu_unavailable_reason(1); !reason.empty()) {
    GTEST_SKIP() << "no CUDA device or NCCL: " << reason;
  }
  const auto multi = make_multi_gpu_backend(1);
  const auto cuda = make_backend(BackendKind::cuda);
  EXPECT_EQ(multi->kind(), BackendKind::cuda);
  EXPECT_NE(multi->description().find("NCCL"), std::string::npos) << multi->description();
  for_each_random_input(
      2026, [&](const std::vector<Vec3>& targets, const std::vector<VortexSegment>& segments) {
        const std::vector<Vec3> expected = velocities_of(*cuda, targets, segments);
        const std::vector<Vec3> actual = velocities_of(*multi, targets, segments);
        EXPECT_EQ(std::memcmp(actual.data(), expected.data(), actual.size() * sizeof(Vec3)), 0)
            << targets.size() << " targets, " << segments.size() << " segments";
      });
}

TEST(MultiGpuBackend, EveryGpuPresentMatchesTheReference) {
  const int gpus = cuda_device_count();
  if (const std::string reason = multi_gpu_unavailable_reason(std::max(gpus, 1)); !reason.empty()) {
    GTEST_SKIP() << "no CUDA device or NCCL: " << reason;
  }
  const auto multi = make_multi_gpu_backend(gpus);
  const auto reference = make_backend(BackendKind::reference);
  for_each_random_input(
      13, [&](const std::vector<Vec3>& targets, const std::vector<VortexSegment>& segments) {
        const std::vector<Vec3> expected = velocities_of(*reference, targets, segments);
        const std::vector<Vec3> actual = velocities_of(*multi, targets, segments);
        const double radius = half_diagonal(targets, segments);
        for (std::size_t i = 0; i < targets.size(); ++i) {
          const double allowed = allowed_error(targets[i], segments, VortexCoreModel::vatistas,
                                               kCudaTolerance, radius);
          EXPECT_LE(norm(actual[i] - expected[i]), allowed)
              << gpus << " GPUs, target " << i << " of " << targets.size() << ", "
              << segments.size() << " segments";
        }
      });
}

TEST(MultiGpuBackend, AWingRunOnOneGpuEqualsTheCudaBackendsRun) {
  // The whole UVLM through the NCCL path: every Biot–Savart call the bit of
  // the cuda back-end's, so every load and wake node too.
  if (const std::string reason = multi_gpu_unavailable_reason(1); !reason.empty()) {
    GTEST_SKIP() << "no CUDA device or NCCL: " << reason;
  }
  const auto multi = make_multi_gpu_backend(1);
  const auto cuda = make_backend(BackendKind::cuda);
  validation::WingCase wing;
  wing.span = 4.0;
  wing.travelled_chords = 2.0;
  aero::UvlmSolver on_multi(validation::make_wing_problem(wing), *multi);
  aero::UvlmSolver on_cuda(validation::make_wing_problem(wing), *cuda);
  while (on_cuda.steps_done() < on_cuda.total_steps()) {
    on_multi.advance();
    on_cuda.advance();
    EXPECT_EQ(on_multi.loads().force.z, on_cuda.loads().force.z) << "step " << on_cuda.steps_done();
  }
  const auto multi_nodes = on_multi.wakes().front().nodes();
  const auto cuda_nodes = on_cuda.wakes().front().nodes();
  ASSERT_EQ(multi_nodes.size(), cuda_nodes.size());
  EXPECT_EQ(std::memcmp(multi_nodes.data(), cuda_nodes.data(), multi_nodes.size() * sizeof(Vec3)),
            0);
}

TEST(MultiGpuBackend, RefusesMoreGpusThanArePresentAndNoneAtAll) {
  const int present = cuda_device_count();
  EXPECT_FALSE(multi_gpu_unavailable_reason(present + 1).empty());
  EXPECT_THROW(make_multi_gpu_backend(present + 1), std::runtime_error);
  EXPECT_NE(multi_gpu_unavailable_reason(0).find("at least 1"), std::string::npos);
}

}  // namespace
}  // namespace rotornoise::backends::consistency
