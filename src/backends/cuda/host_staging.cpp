#include "host_staging.hpp"

#include "../staged_copy.hpp"

namespace rotornoise::backends::cuda {

PointBounds stage_call_inputs(std::span<const Vec3> targets,
                              std::span<const VortexSegment> segments, Vec3* target_copy,
                              VortexSegment* segment_copy) {
  return copy_and_bound(targets, segments, target_copy, segment_copy);
}

void copy_velocities(std::span<const Vec3> from, Vec3* to) { parallel_copy(from, to); }

}  // namespace rotornoise::backends::cuda
