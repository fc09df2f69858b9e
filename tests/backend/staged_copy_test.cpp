// The host side of a device call (src/backends/staged_copy.hpp): the copies
// are exact and the bounds are the serial loop's, bit for bit, whether the
// threads run (from 16384 elements) or not; awkward sizes and empty parts.
#include "backends/staged_copy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "backend/random_vortex_inputs.hpp"

using namespace rotornoise;
using namespace rotornoise::backends;

namespace {

PointBounds serial_bounds(const std::vector<Vec3>& targets,
                          const std::vector<VortexSegment>& segments) {
  Vec3 low = targets.empty() ? segments.front().start : targets.front();
  Vec3 high = low;
  const auto include = [&](const Vec3& p) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  };
  for (const Vec3& p : targets) include(p);
  for (const VortexSegment& s : segments) {
    include(s.start);
    include(s.end);
  }
  return {low, high};
}

void expect_same(const Vec3& a, const Vec3& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
}

}  // namespace

TEST(StagedCopy, CopiesExactlyAndBoundsAsASerialLoop) {
#if defined(_OPENMP)
  // At least two threads, so that the threaded branch and its merge run
  // on a one-core machine too.
  omp_set_num_threads(std::max(2, omp_get_max_threads()));
#endif
  std::mt19937 rng(4242);
  const std::size_t sizes[][2] = {{1, 0}, {0, 1}, {31, 33}, {1000, 1}, {1, 20000}, {40001, 70003}};
  // (A bound of zero may differ from the serial loop's in its sign:
  // staged_copy.hpp; random points never are zero.)
  for (const auto& [target_count, segment_count] : sizes) {
    const std::vector<Vec3> targets = consistency::random_points(rng, target_count);
    const std::vector<VortexSegment> segments = consistency::random_segments(rng, segment_count);
    std::vector<Vec3> target_copy(target_count);
    std::vector<VortexSegment> segment_copy(segment_count);
    const PointBounds bounds =
        copy_and_bound(targets, segments, target_copy.data(), segment_copy.data());
    const PointBounds expected = serial_bounds(targets, segments);
    SCOPED_TRACE(std::to_string(target_count) + " targets, " + std::to_string(segment_count) +
                 " segments");
    expect_same(bounds.low, expected.low);
    expect_same(bounds.high, expected.high);
    for (std::size_t i = 0; i < target_count; ++i) {
      expect_same(target_copy[i], targets[i]);
    }
    for (std::size_t k = 0; k < segment_count; ++k) {
      expect_same(segment_copy[k].start, segments[k].start);
      expect_same(segment_copy[k].end, segments[k].end);
      EXPECT_EQ(segment_copy[k].circulation, segments[k].circulation);
      EXPECT_EQ(segment_copy[k].core_radius, segments[k].core_radius);
    }
    // Bounds only: no destination written.
    const PointBounds only = copy_and_bound(targets, segments, nullptr, nullptr);
    expect_same(only.low, expected.low);
    expect_same(only.high, expected.high);
  }
}

TEST(StagedCopy, ParallelCopyCopiesEveryElement) {
  std::mt19937 rng(77);
  for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{16383},
                                  std::size_t{16384}, std::size_t{50001}}) {
    const std::vector<Vec3> from = consistency::random_points(rng, count);
    std::vector<Vec3> to(count);
    parallel_copy<Vec3>(from, to.data());
    for (std::size_t i = 0; i < count; ++i) {
      expect_same(to[i], from[i]);
    }
  }
}
