#pragma once
// The host side of a Biot–Savart call on a device: the inputs copied into
// staging buffers (page-locked memory on the cuda back-end, so that the
// upload runs at the link's speed) and their bounding box found in the same
// pass, in parallel for large inputs. The box sets the call's local frame
// (cuda/backend.hpp, LocalFrame); min and max do not depend on the order, so
// it is the box a serial loop finds, bit for bit (but for the sign of a zero
// bound, which std::min and std::max take from their first argument).
//
// Only for host code compiled with OpenMP where the build has it (the cuda
// back-end's host_staging.cpp, the tests): compiled without it in another
// file, this inline code would have two definitions.
#ifdef __CUDACC__
#error "staged_copy.hpp is host code: include cuda/host_staging.hpp in .cu files"
#endif
#include <cstddef>
#include <span>

#include "point_bounds.hpp"
#include "rotornoise/backends/vortex_types.hpp"
#include "rotornoise/core/parallel.hpp"

namespace rotornoise::backends {

/// Copies `targets` to `target_copy` and `segments` to `segment_copy` (a
/// null destination is not written) and returns the bounds of the targets
/// and of the segments' end points. At least one target or segment.
inline PointBounds copy_and_bound(std::span<const Vec3> targets,
                                  std::span<const VortexSegment> segments, Vec3* target_copy,
                                  VortexSegment* segment_copy) {
  const Vec3 first = targets.empty() ? segments.front().start : targets.front();
  PointBounds bounds{first, first};
  const auto target_count = static_cast<std::ptrdiff_t>(targets.size());
  const auto segment_count = static_cast<std::ptrdiff_t>(segments.size());
  // Threads pay off from some 1e4 elements (a fork costs microseconds).
  const bool threaded = target_count + segment_count >= 16384;
  RN_OMP(parallel if (threaded)) {
    PointBounds local{first, first};
    RN_OMP(for schedule(static) nowait)
    for (std::ptrdiff_t i = 0; i < target_count; ++i) {
      const Vec3& p = targets[static_cast<std::size_t>(i)];
      if (target_copy != nullptr) {
        target_copy[i] = p;
      }
      local.include(p);
    }
    RN_OMP(for schedule(static) nowait)
    for (std::ptrdiff_t k = 0; k < segment_count; ++k) {
      const VortexSegment& segment = segments[static_cast<std::size_t>(k)];
      if (segment_copy != nullptr) {
        segment_copy[k] = segment;
      }
      local.include(segment.start);
      local.include(segment.end);
    }
    RN_OMP(critical)
    bounds.include(local);
  }
  return bounds;
}

/// Copies `from` to `to` (the same size), in parallel for large arrays.
template <typename T>
void parallel_copy(std::span<const T> from, T* to) {
  const auto count = static_cast<std::ptrdiff_t>(from.size());
  RN_OMP(parallel for schedule(static) if(count >= 16384))
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    to[i] = from[static_cast<std::size_t>(i)];
  }
}

}  // namespace rotornoise::backends
