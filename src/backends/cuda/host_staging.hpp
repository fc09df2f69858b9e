#pragma once
// The host side of the cuda Biot–Savart calls, compiled by the host compiler
// with OpenMP (host_staging.cpp; the .cu files are compiled without it):
// the inputs copied into page-locked staging buffers with their bounds found
// in the same pass, and the velocities copied out of them.
#include <span>

#include "../point_bounds.hpp"
#include "rotornoise/backends/vortex_types.hpp"

namespace rotornoise::backends::cuda {

/// copy_and_bound (staged_copy.hpp), threaded.
PointBounds stage_call_inputs(std::span<const Vec3> targets,
                              std::span<const VortexSegment> segments, Vec3* target_copy,
                              VortexSegment* segment_copy);
/// parallel_copy (staged_copy.hpp) of a call's velocities, threaded.
void copy_velocities(std::span<const Vec3> from, Vec3* to);

}  // namespace rotornoise::backends::cuda
