// cuda tree code for the Biot–Savart sum (tree_biot_savart.hpp): Barnes &
// Hut 1986 with the cpu tree code's second-order Cartesian expansion (the
// host/device moment and velocity functions of segment_multipole.hpp, whose
// comment derives them) and acceptance test.
//
// Build, every call, all on the device:
//  1. Morton keys (21 bits an axis) of the segments' midpoints and of the
//     targets in the cube of the call's local frame; two radix sorts (CUB).
//  2. The segments gathered in key order, converted to the direct kernel's
//     float layout (segment_interaction.hpp) for the leaves.
//  3. Cells: level 0 is every 32 consecutive sorted segments; a cell of level
//     k + 1 is 8 consecutive cells of level k, so every cell is one range of
//     the sorted segments and its children follow from its index. Morton
//     order keeps a range compact, but unlike an octree's cells ranges may
//     straddle octant boundaries; that costs work (larger radii), not
//     accuracy, since each cell's radius is measured from its own segments.
//     Each cell gets, in double, the box of its endpoints, the centre (the
//     box's middle, as on the cpu), the radius rho (farthest endpoint plus
//     the largest core) and the moments about the centre: a leaf from its
//     segments (one warp, a lane per segment); a cell above from its
//     children (boxes joined, moments moved to its centre: exact algebra,
//     equal up to round-off); the farthest endpoint of every cell from the
//     segments again, one thread per segment and an integer maximum per
//     cell. So no step is a serial loop over many segments (one block per
//     cell summing its segments took 8 ms of a 1e6-segment call on an H100,
//     most of it in the few large cells).
// Walk: one warp per 32 consecutive sorted targets. A cell is taken from its
// expansion when the distance from the group's bounding box to its centre
// exceeds rho / theta (so it does for every target in the group: the cpu
// test, applied to the group's nearest point) and it holds at least
// kMinExpansionSegments segments; otherwise a leaf is summed directly with
// the direct kernel's interaction (same cores and degenerate cases) and any
// other cell is opened. The decisions are the warp's, so its lanes never
// diverge. Expansions are evaluated in float and added in double, as are the
// float sums of each leaf (at most 32 interactions, kFloatRun). A call of few
// targets has few such warps, so the sources are split too (WalkSplit): each
// warp walks the subtrees of a run of cells of one level for its group, and
// the runs' sums are added per target in a fixed order.
//
// Accuracy: the group test accepts a cell only where the cpu per-target test
// would, so the truncation error is bounded as the cpu tree code's at the same
// theta (docs/performance.md measures both); float adds some 1e-6 relative.
// Deterministic on a given GPU: no atomics on the velocities or the moments
// (the work counters and the extents, a maximum, use integer atomics). The
// source split depends on the multiprocessor count, so another GPU may sum in
// another order and accept other cells (within the same error bound).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cub/device/device_radix_sort.cuh>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "../factories.hpp"
#include "../induced_velocity_arguments.hpp"
#include "../morton_key.hpp"
#include "../segment_multipole.hpp"
#include "../tree_code_options.hpp"
#include "backend.hpp"
#include "host_staging.hpp"
#include "segment_interaction.hpp"
#include "tree_biot_savart.hpp"

namespace rotornoise::backends::cuda {
namespace {

constexpr int kLeafSize = 32;  // one segment per lane
constexpr int kBranching = 8;
/// Levels of the widest tree: 32 * 8^10 > 2^31 segments (checked_count's limit).
constexpr int kMaxLevels = 12;
/// A walk starts from at most 8 cells of one level (WalkSplit), pops one
/// cell and pushes at most 8: at most 7 per level below stay behind.
constexpr int kStackSize = kBranching + (kBranching - 1) * kMaxLevels;
constexpr int kWalkWarps = 8;  // warps per block of the walk
/// Walk warps wanted per multiprocessor: the sources are split until the walk
/// has about this many (WalkSplit), so that few targets still fill the GPU.
constexpr int kWalkWarpsPerMultiprocessor = 32;
constexpr int kBuildThreads = 256;
/// Floats per cell: the moments of segment_multipole.hpp.
constexpr int kMoments = kMultipoleMoments;
/// As the cpu tree code: smaller cells are summed directly, which costs about
/// as much as one expansion and is exact.
constexpr int kMinExpansionSegments = 3;
constexpr unsigned kFullWarp = 0xffffffffu;

/// Level sizes of the tree of `segments` segments (at least one). Cells are
/// stored root first: level k's cells are cells offset[k] ... offset[k] + count[k] - 1.
struct TreeShape {
  int levels = 0;  // level 0: the leaves; levels - 1: the root
  int count[kMaxLevels] = {};
  int offset[kMaxLevels] = {};
  int cells = 0;
};

TreeShape tree_shape(int segments) {
  TreeShape shape;
  int count = static_cast<int>((static_cast<long long>(segments) + kLeafSize - 1) / kLeafSize);
  while (true) {
    if (shape.levels == kMaxLevels) {
      throw std::length_error("cuda tree code: too many segments");
    }
    shape.count[shape.levels++] = count;
    if (count == 1) {
      break;
    }
    count = (count + kBranching - 1) / kBranching;
  }
  int offset = 0;
  for (int level = shape.levels - 1; level >= 0; --level) {
    shape.offset[level] = offset;
    offset += shape.count[level];
  }
  shape.cells = offset;
  return shape;
}

struct TreeCell {
  /// xyz: the expansion centre (local frame); w: (rho / theta)^2, the squared
  /// distance beyond which the expansion is taken; +inf: never.
  float4 centre;
  int begin;  // sorted segments begin .. end - 1
  int end;
  int first_child;
  int child_count;  // 0: a leaf
};

__global__ void segment_keys_kernel(const VortexSegment* __restrict__ segments, int count,
                                    Vec3 origin, double half_side,
                                    unsigned long long* __restrict__ keys,
                                    int* __restrict__ order) {
  const int j = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (j < count) {
    const VortexSegment s = segments[j];
    keys[j] =
        morton_key(0.5 * (s.start.x + s.end.x) - origin.x, 0.5 * (s.start.y + s.end.y) - origin.y,
                   0.5 * (s.start.z + s.end.z) - origin.z, half_side);
    order[j] = j;
  }
}

__global__ void target_keys_kernel(const Vec3* __restrict__ targets, int count, Vec3 origin,
                                   double half_side, unsigned long long* __restrict__ keys,
                                   int* __restrict__ order) {
  const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i < count) {
    const Vec3 p = targets[i];
    keys[i] = morton_key(p.x - origin.x, p.y - origin.y, p.z - origin.z, half_side);
    order[i] = i;
  }
}

__global__ void gather_segments_kernel(const VortexSegment* __restrict__ segments,
                                       const int* __restrict__ order, int count,
                                       VortexSegment* __restrict__ sorted) {
  const int k = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (k < count) {
    sorted[k] = segments[order[k]];
  }
}

__global__ void gather_targets_kernel(const Vec3* __restrict__ targets,
                                      const int* __restrict__ order, int count, Vec3 origin,
                                      float4* __restrict__ sorted) {
  const int k = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (k < count) {
    const Vec3 p = targets[order[k]];
    sorted[k] = make_float4(static_cast<float>(p.x - origin.x), static_cast<float>(p.y - origin.y),
                            static_cast<float>(p.z - origin.z), 0.0f);
  }
}

/// Sums the walk's partial velocities of each sorted target over the source
/// chunks, in chunk order (deterministic), into the caller's order.
__global__ void scatter_velocities_kernel(const double* __restrict__ partials, int chunks,
                                          const int* __restrict__ order, int count,
                                          double* __restrict__ velocities) {
  const int index = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (index < 3 * count) {
    const std::size_t stride = 3 * static_cast<std::size_t>(count);
    double sum = 0.0;
    for (int chunk = 0; chunk < chunks; ++chunk) {
      sum += partials[chunk * stride + index];
    }
    const int k = index / 3;
    velocities[3 * order[k] + index % 3] = sum;
  }
}

/// The warp's sum (Max: maximum) of one value per lane, in every lane.
template <bool Max>
__device__ __forceinline__ double warp_reduce(double value) {
  for (int offset = 16; offset > 0; offset /= 2) {
    const double other = __shfl_xor_sync(kFullWarp, value, offset);
    value = Max ? fmax(value, other) : value + other;
  }
  return value;
}

/// Whether a segment induces anything (the reference's zeros are left out of
/// the cells' geometry and moments, as on the cpu).
__device__ __forceinline__ bool induces(const VortexSegment& s) {
  return s.circulation != 0.0 &&
         (s.end.x != s.start.x || s.end.y != s.start.y || s.end.z != s.start.z);
}

/// What the build sums per cell, in double in the call's local frame, before
/// the cells are written (finish_cells_kernel).
struct CellSums {
  double* moments;  // cells x kMoments, raw (Q with its trace)
  double* boxes;    // cells x 6: the endpoints' box, low xyz then high xyz
  double* centres;  // cells x 3: the box's middle (0 for an empty cell)
  double* cores;    // the largest core radius
  int* kept;        // the segments that induce
  /// The squared distance from the centre to the farthest endpoint, as the
  /// bits of a non-negative double (which order as the double), for atomicMax.
  unsigned long long* extents;

  /// Writes all of one cell's sums except its extent (cell_extents_kernel's,
  /// or the leaf build's own store).
  __device__ void store(int cell, const double (&cell_moments)[kMoments], const double (&low)[3],
                        const double (&high)[3], const double (&centre)[3], double largest_core,
                        int kept_count) const {
    for (int k = 0; k < kMoments; ++k) {
      moments[static_cast<std::size_t>(cell) * kMoments + k] = cell_moments[k];
    }
    for (int k = 0; k < 3; ++k) {
      boxes[6 * cell + k] = low[k];
      boxes[6 * cell + 3 + k] = high[k];
      centres[3 * cell + k] = centre[k];
    }
    cores[cell] = largest_core;
    kept[cell] = kept_count;
  }
};

/// Level 0: one warp per leaf, one lane per segment; the box, centre, largest
/// core, extent and moments of the leaf's segments.
__global__ void __launch_bounds__(kBuildThreads)
    build_leaves_kernel(const VortexSegment* __restrict__ sorted, int count, Vec3 origin,
                        int leaf_count, int leaf_offset, CellSums sums) {
  const int leaf = static_cast<int>((blockIdx.x * blockDim.x + threadIdx.x) / 32);
  const int lane = static_cast<int>(threadIdx.x % 32);
  if (leaf >= leaf_count) {
    return;  // the whole warp
  }
  const int j = leaf * kLeafSize + lane;
  VortexSegment segment{};
  if (j < count) {
    segment = sorted[j];
  }
  const bool live = j < count && induces(segment);
  double a[3] = {segment.start.x - origin.x, segment.start.y - origin.y,
                 segment.start.z - origin.z};
  double b[3] = {segment.end.x - origin.x, segment.end.y - origin.y, segment.end.z - origin.z};
  double low[3];
  double high[3];
  for (int k = 0; k < 3; ++k) {
    // Minima as maxima of the negatives.
    low[k] = -warp_reduce<true>(live ? -fmin(a[k], b[k]) : -INFINITY);
    high[k] = warp_reduce<true>(live ? fmax(a[k], b[k]) : -INFINITY);
  }
  const double largest_core = warp_reduce<true>(live ? fabs(segment.core_radius) : 0.0);
  const int kept = __popc(__ballot_sync(kFullWarp, live));
  double centre[3];
  for (int k = 0; k < 3; ++k) {
    // An empty cell's box is inverted (infinite): give it a finite centre.
    centre[k] = kept == 0 ? 0.0 : 0.5 * (low[k] + high[k]);
    a[k] -= centre[k];
    b[k] -= centre[k];
  }
  const double extent_squared = warp_reduce<true>(
      live ? fmax(a[0] * a[0] + a[1] * a[1] + a[2] * a[2], b[0] * b[0] + b[1] * b[1] + b[2] * b[2])
           : 0.0);
  double moments[kMoments] = {};
  if (live) {
    const double l[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double d[3] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
    add_segment_moments(moments, l, d, segment.circulation / (4.0 * pi));
  }
  for (int k = 0; k < kMoments; ++k) {
    moments[k] = warp_reduce<false>(moments[k]);
  }
  if (lane != 0) {
    return;
  }
  const int cell = leaf_offset + leaf;
  sums.store(cell, moments, low, high, centre, largest_core, kept);
  sums.extents[cell] = static_cast<unsigned long long>(__double_as_longlong(extent_squared));
}

/// Level `level` >= 1, one thread per cell, from its children: the union of
/// their boxes, its centre, the largest core and the children's moments moved
/// to the centre (exact: add_translated_moments). The extent needs the
/// segments (cell_extents_kernel).
__global__ void build_level_kernel(TreeShape shape, int level, CellSums sums) {
  const int index = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (index >= shape.count[level]) {
    return;
  }
  const int cell = shape.offset[level] + index;
  const int first_child = shape.offset[level - 1] + kBranching * index;
  const int children = min(kBranching, shape.count[level - 1] - kBranching * index);
  double low[3] = {INFINITY, INFINITY, INFINITY};
  double high[3] = {-INFINITY, -INFINITY, -INFINITY};
  double largest_core = 0.0;
  int kept = 0;
  for (int c = first_child; c < first_child + children; ++c) {
    if (sums.kept[c] == 0) {
      continue;  // an empty child's box is inverted
    }
    for (int k = 0; k < 3; ++k) {
      low[k] = fmin(low[k], sums.boxes[6 * c + k]);
      high[k] = fmax(high[k], sums.boxes[6 * c + 3 + k]);
    }
    largest_core = fmax(largest_core, sums.cores[c]);
    kept += sums.kept[c];
  }
  double centre[3];
  for (int k = 0; k < 3; ++k) {
    centre[k] = kept == 0 ? 0.0 : 0.5 * (low[k] + high[k]);
  }
  double moments[kMoments] = {};
  for (int c = first_child; c < first_child + children; ++c) {
    if (sums.kept[c] == 0) {
      continue;
    }
    const double t[3] = {sums.centres[3 * c] - centre[0], sums.centres[3 * c + 1] - centre[1],
                         sums.centres[3 * c + 2] - centre[2]};
    add_translated_moments(moments, sums.moments + static_cast<std::size_t>(c) * kMoments, t);
  }
  sums.store(cell, moments, low, high, centre, largest_core, kept);
}

/// The extents of the cells of levels >= 1 (zero beforehand): one thread per
/// sorted segment, the farthest of its endpoints from the centre of each cell
/// that holds it. A warp is one leaf, so its lanes share every cell: the
/// warp's maximum goes to one atomicMax.
__global__ void __launch_bounds__(kBuildThreads)
    cell_extents_kernel(const VortexSegment* __restrict__ sorted, int count, Vec3 origin,
                        TreeShape shape, CellSums sums) {
  const int j = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (j - static_cast<int>(threadIdx.x % 32) >= count) {
    return;  // the whole warp
  }
  VortexSegment segment{};
  if (j < count) {
    segment = sorted[j];
  }
  const bool live = j < count && induces(segment);
  long long span = kLeafSize;
  for (int level = 1; level < shape.levels; ++level) {
    span *= kBranching;
    const int cell = shape.offset[level] + static_cast<int>(j / span);
    const double* c = sums.centres + 3 * cell;
    double extent_squared = 0.0;
    if (live) {
      const double a[3] = {segment.start.x - origin.x - c[0], segment.start.y - origin.y - c[1],
                           segment.start.z - origin.z - c[2]};
      const double b[3] = {segment.end.x - origin.x - c[0], segment.end.y - origin.y - c[1],
                           segment.end.z - origin.z - c[2]};
      extent_squared =
          fmax(a[0] * a[0] + a[1] * a[1] + a[2] * a[2], b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    }
    extent_squared = warp_reduce<true>(extent_squared);
    if (threadIdx.x % 32 == 0) {
      atomicMax(sums.extents + cell,
                static_cast<unsigned long long>(__double_as_longlong(extent_squared)));
    }
  }
}

/// One thread per cell: its range and children from its index (TreeShape),
/// its acceptance distance, and its moments made traceless, in float.
__global__ void finish_cells_kernel(int count, TreeShape shape, double opening_angle, CellSums sums,
                                    TreeCell* __restrict__ cells, float* __restrict__ moments) {
  const int cell_index = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (cell_index >= shape.cells) {
    return;
  }
  int level = 0;
  while (cell_index < shape.offset[level]) {
    ++level;  // levels are stored root first, so offsets fall with the level
  }
  const int index = cell_index - shape.offset[level];
  long long span = kLeafSize;
  for (int k = 0; k < level; ++k) {
    span *= kBranching;
  }
  TreeCell cell;
  cell.begin = static_cast<int>(min(static_cast<long long>(count), index * span));
  cell.end = static_cast<int>(min(static_cast<long long>(count), (index + 1) * span));
  cell.first_child = level > 0 ? shape.offset[level - 1] + kBranching * index : 0;
  cell.child_count = level > 0 ? min(kBranching, shape.count[level - 1] - kBranching * index) : 0;
  const int kept = sums.kept[cell_index];
  if (kept == 0) {
    // Nothing in it induces: no segments, no children, never expanded.
    cell.end = cell.begin;
    cell.child_count = 0;
  }
  const double rho = sqrt(__longlong_as_double(static_cast<long long>(sums.extents[cell_index]))) +
                     sums.cores[cell_index];
  float acceptance = INFINITY;
  if (kept >= kMinExpansionSegments && opening_angle > 0.0) {
    acceptance = static_cast<float>((rho / opening_angle) * (rho / opening_angle));
  }
  const double* centre = sums.centres + 3 * cell_index;
  cell.centre = make_float4(static_cast<float>(centre[0]), static_cast<float>(centre[1]),
                            static_cast<float>(centre[2]), acceptance);
  cells[cell_index] = cell;
  double traceless[kMoments];
  for (int k = 0; k < kMoments; ++k) {
    traceless[k] = sums.moments[static_cast<std::size_t>(cell_index) * kMoments + k];
  }
  make_second_moment_traceless(traceless);
  for (int k = 0; k < kMoments; ++k) {
    moments[static_cast<std::size_t>(cell_index) * kMoments + k] = static_cast<float>(traceless[k]);
  }
}

__device__ __forceinline__ float warp_min(float value) {
  for (int offset = 16; offset > 0; offset /= 2) {
    value = fminf(value, __shfl_xor_sync(kFullWarp, value, offset));
  }
  return value;
}
__device__ __forceinline__ float warp_max(float value) {
  for (int offset = 16; offset > 0; offset /= 2) {
    value = fmaxf(value, __shfl_xor_sync(kFullWarp, value, offset));
  }
  return value;
}

/// Where the walks start: the cells of `level` in `chunks` runs of
/// `chunk_cells` (the last may be shorter). One warp walks one run for one
/// group of 32 targets, so a call of few targets still has enough warps; the
/// chunks' partial sums are added by scatter_velocities_kernel.
struct WalkSplit {
  int level = 0;
  int chunk_cells = 1;
  int chunks = 1;
};

/// The split that gives about `warps_wanted` walk warps for `target_count`
/// targets: the highest level with at least as many cells as the chunks
/// wanted (else the leaves). A cell above it is never taken whole, which only makes the sum
/// more exact. Its chunks hold at most kBranching cells: the level above has
/// fewer cells than the chunks wanted.
WalkSplit walk_split(const TreeShape& shape, int target_count, int warps_wanted) {
  const int groups = (target_count + 31) / 32;
  const int wanted = std::max(1, (warps_wanted + groups - 1) / groups);
  WalkSplit split;
  split.level = shape.levels - 1;
  while (split.level > 0 && shape.count[split.level] < wanted) {
    --split.level;
  }
  const int cells = shape.count[split.level];
  const int runs = std::min(wanted, cells);
  split.chunk_cells = (cells + runs - 1) / runs;
  split.chunks = (cells + split.chunk_cells - 1) / split.chunk_cells;
  return split;
}

/// One warp per 32 sorted targets and chunk of the split (see the top of the
/// file), writing the chunk's sums to partials[chunk][3 i + component]. `work`
/// gets the pairs summed directly ([0]) and the expansions taken ([1]).
template <VortexCoreModel Core, int Order>
__global__ void __launch_bounds__(kWalkWarps * 32)
    walk_kernel(const float4* __restrict__ targets, int target_count, TreeShape shape,
                WalkSplit split, const TreeCell* __restrict__ cells,
                const float* __restrict__ moments, const float4* __restrict__ segment_starts,
                const float4* __restrict__ segment_vectors, const float* __restrict__ segment_axes,
                double* __restrict__ partials, unsigned long long* __restrict__ work) {
  __shared__ int stacks[kWalkWarps][kStackSize];
  __shared__ float4 leaf_starts[kWalkWarps][kLeafSize];
  __shared__ float4 leaf_vectors[kWalkWarps][kLeafSize];
  __shared__ float leaf_axes[kWalkWarps][kLeafSize];
  const int warp = static_cast<int>(threadIdx.x) / 32;
  const int lane = static_cast<int>(threadIdx.x) % 32;
  const long long walk = static_cast<long long>(blockIdx.x) * kWalkWarps + warp;
  const int chunk = static_cast<int>(walk % split.chunks);
  const int first = static_cast<int>(walk / split.chunks) * 32;
  if (first >= target_count) {
    return;  // the whole warp
  }
  const int i = first + lane;
  const float4 target = targets[min(i, target_count - 1)];
  const float3 p = make_float3(target.x, target.y, target.z);
  // The group's box (lanes past the end repeat the last target).
  const float3 low = make_float3(warp_min(p.x), warp_min(p.y), warp_min(p.z));
  const float3 high = make_float3(warp_max(p.x), warp_max(p.y), warp_max(p.z));

  int* const stack = stacks[warp];
  const int run_begin = chunk * split.chunk_cells;
  const int top_cells = min(split.chunk_cells, shape.count[split.level] - run_begin);
  if (lane == 0) {
    for (int c = 0; c < top_cells; ++c) {
      stack[c] = shape.offset[split.level] + run_begin + c;
    }
  }
  __syncwarp();
  int top = top_cells;
  double sum_x = 0.0;
  double sum_y = 0.0;
  double sum_z = 0.0;
  unsigned long long direct = 0;
  unsigned long long expansions = 0;
  while (top > 0) {
    const int node = stack[--top];
    const TreeCell cell = cells[node];
    const float cx = cell.centre.x;
    const float cy = cell.centre.y;
    const float cz = cell.centre.z;
    // Squared distance from the group's box to the centre: the nearest target's at most.
    const float dx = fmaxf(fmaxf(low.x - cx, cx - high.x), 0.0f);
    const float dy = fmaxf(fmaxf(low.y - cy, cy - high.y), 0.0f);
    const float dz = fmaxf(fmaxf(low.z - cz, cz - high.z), 0.0f);
    if (dx * dx + dy * dy + dz * dz > cell.centre.w) {
      float v[3];
      expansion_velocity<Order>(moments + static_cast<std::size_t>(node) * kMoments, p.x - cx,
                                p.y - cy, p.z - cz, v);
      sum_x += v[0];
      sum_y += v[1];
      sum_z += v[2];
      ++expansions;
    } else if (cell.child_count == 0) {
      const int count = cell.end - cell.begin;
      __syncwarp();  // the previous leaf is consumed
      if (lane < count) {
        leaf_starts[warp][lane] = segment_starts[cell.begin + lane];
        leaf_vectors[warp][lane] = segment_vectors[cell.begin + lane];
        leaf_axes[warp][lane] = segment_axes[cell.begin + lane];
      }
      __syncwarp();
      float3 partial = make_float3(0.0f, 0.0f, 0.0f);
      for (int k = 0; k < count; ++k) {
        add_interaction<Core, true>(p, leaf_starts[warp][k], leaf_vectors[warp][k],
                                    leaf_axes[warp][k], partial);
      }
      sum_x += partial.x;
      sum_y += partial.y;
      sum_z += partial.z;
      direct += static_cast<unsigned long long>(count);
    } else {
      __syncwarp();  // every lane has read stack[top]
      if (lane == 0) {
        for (int c = 0; c < cell.child_count; ++c) {
          stack[top + c] = cell.first_child + c;
        }
      }
      top += cell.child_count;
      __syncwarp();
    }
  }
  if (i < target_count) {
    double* const partial = partials + chunk * (3 * static_cast<std::size_t>(target_count));
    partial[3 * i + 0] = sum_x;
    partial[3 * i + 1] = sum_y;
    partial[3 * i + 2] = sum_z;
  }
  if (lane == 0) {
    const unsigned long long group = static_cast<unsigned long long>(min(32, target_count - first));
    atomicAdd(work + 0, direct * group);
    atomicAdd(work + 1, expansions * group);
  }
}

unsigned blocks_for(long long items, int threads) {
  return static_cast<unsigned>((items + threads - 1) / threads);
}

}  // namespace

struct TreeBiotSavart::State {
  TreeCodeOptions options;
  int device = 0;  // the device current at construction, where the stream and buffers live
  CudaStream stream;
  // The inputs and the velocities pass through page-locked host buffers.
  PinnedArray<Vec3> staged_targets;
  PinnedArray<VortexSegment> staged_segments;
  PinnedArray<Vec3> staged_velocities;
  DeviceArray<Vec3> targets;
  DeviceArray<VortexSegment> segments;
  DeviceArray<VortexSegment> sorted_segments;
  DeviceArray<unsigned long long> keys[2];
  DeviceArray<int> order[2];
  DeviceArray<unsigned char> sort_storage;
  std::size_t sort_storage_bytes = 0;
  DeviceArray<float4> sorted_targets;
  DeviceArray<float4> starts;
  DeviceArray<float4> vectors;
  DeviceArray<float> axes;
  DeviceArray<TreeCell> cells;
  DeviceArray<float> moments;
  // CellSums' arrays.
  DeviceArray<double> cell_moments;
  DeviceArray<double> cell_boxes;
  DeviceArray<double> cell_centres;
  DeviceArray<double> cell_cores;
  DeviceArray<int> cell_kept;
  DeviceArray<unsigned long long> cell_extents;
  DeviceArray<double> partial_velocities;
  DeviceArray<double> velocities;
  DeviceArray<unsigned long long> work;
  int walk_warps_wanted = 0;  // kWalkWarpsPerMultiprocessor on every multiprocessor

  /// Room for a call of these sizes, all reserved before the call's first
  /// launch: a buffer that grows is freed, and cudaFree waits for the device.
  void reserve(std::size_t target_count, std::size_t segment_count, std::size_t cell_count,
               std::size_t chunks);
  CellSums cell_sums() {
    return {cell_moments.data(), cell_boxes.data(), cell_centres.data(),
            cell_cores.data(),   cell_kept.data(),  cell_extents.data()};
  }
  /// Sorts `count` keys (keys[0]) with their indices (order[0]); the sorted
  /// indices end in the returned buffer.
  int* sort_by_key(int count);
};

void TreeBiotSavart::State::reserve(std::size_t target_count, std::size_t segment_count,
                                    std::size_t cell_count, std::size_t chunks) {
  const std::size_t largest = std::max(target_count, segment_count);
  staged_targets.reserve(target_count);
  staged_segments.reserve(segment_count);
  staged_velocities.reserve(target_count);
  targets.reserve(target_count);
  segments.reserve(segment_count);
  sorted_segments.reserve(segment_count);
  for (int k = 0; k < 2; ++k) {
    keys[k].reserve(largest);
    order[k].reserve(largest);
  }
  // The radix sort's scratch, for the larger of the call's two sorts.
  cub::DoubleBuffer<unsigned long long> key_buffer(keys[0].data(), keys[1].data());
  cub::DoubleBuffer<int> order_buffer(order[0].data(), order[1].data());
  std::size_t bytes = 0;
  check(cub::DeviceRadixSort::SortPairs(nullptr, bytes, key_buffer, order_buffer,
                                        static_cast<int>(largest), 0, 63, stream.get()),
        "cub::DeviceRadixSort (size query)");
  sort_storage.reserve(std::max<std::size_t>(bytes, 1));
  sort_storage_bytes = std::max(sort_storage_bytes, bytes);
  sorted_targets.reserve(target_count);
  starts.reserve(segment_count);
  vectors.reserve(segment_count);
  axes.reserve(segment_count);
  cells.reserve(cell_count);
  moments.reserve(cell_count * kMoments);
  cell_moments.reserve(cell_count * kMoments);
  cell_boxes.reserve(cell_count * 6);
  cell_centres.reserve(cell_count * 3);
  cell_cores.reserve(cell_count);
  cell_kept.reserve(cell_count);
  cell_extents.reserve(cell_count);
  partial_velocities.reserve(3 * target_count * chunks);
  velocities.reserve(3 * target_count);
  work.reserve(2);
}

int* TreeBiotSavart::State::sort_by_key(int count) {
  cub::DoubleBuffer<unsigned long long> key_buffer(keys[0].data(), keys[1].data());
  cub::DoubleBuffer<int> order_buffer(order[0].data(), order[1].data());
  std::size_t bytes = 0;
  check(cub::DeviceRadixSort::SortPairs(nullptr, bytes, key_buffer, order_buffer, count, 0, 63,
                                        stream.get()),
        "cub::DeviceRadixSort (size query)");
  if (bytes > sort_storage_bytes) {
    throw std::logic_error("cuda tree code: radix sort scratch reserved too small");
  }
  check(cub::DeviceRadixSort::SortPairs(sort_storage.data(), bytes, key_buffer, order_buffer, count,
                                        0, 63, stream.get()),
        "cub::DeviceRadixSort");
  return order_buffer.Current();
}

TreeBiotSavart::TreeBiotSavart(const TreeCodeOptions& options) {
  check_opening_angle_and_order(options);
  int device = 0;
  check(cudaGetDevice(&device), "cudaGetDevice");
  int multiprocessors = 0;
  check(cudaDeviceGetAttribute(&multiprocessors, cudaDevAttrMultiProcessorCount, device),
        "cudaDeviceGetAttribute (multiprocessors)");
  state_ = std::make_unique<State>();
  state_->options = options;
  state_->device = device;
  state_->walk_warps_wanted = kWalkWarpsPerMultiprocessor * multiprocessors;
}

TreeBiotSavart::~TreeBiotSavart() = default;

const TreeCodeOptions& TreeBiotSavart::options() const { return state_->options; }

TreeCodeCounts TreeBiotSavart::induced_velocities(std::span<const Vec3> targets,
                                                  std::span<const VortexSegment> segments,
                                                  VortexCoreModel core,
                                                  std::span<Vec3> velocities) {
  TreeCodeCounts counts;
  if (finish_trivial_induced_velocities(targets, segments, velocities)) {
    return counts;
  }
  State& s = *state_;
  // 3 per target: the velocity components are indexed in int.
  checked_count(3 * targets.size(), "targets");
  const int target_count = static_cast<int>(targets.size());
  const int segment_count = checked_count(segments.size(), "segments");
  const TreeShape shape = tree_shape(segment_count);
  const WalkSplit split = walk_split(shape, target_count, s.walk_warps_wanted);
  check(cudaSetDevice(s.device), "cudaSetDevice");
  s.reserve(targets.size(), segments.size(), static_cast<std::size_t>(shape.cells),
            static_cast<std::size_t>(split.chunks));
  const cudaStream_t stream = s.stream.get();
  constexpr int kThreads = 256;

  // Staged in page-locked memory, the frame found on the way.
  const SynchronizeOnThrow drain{stream};
  const LocalFrame frame = LocalFrame::of(
      stage_call_inputs(targets, segments, s.staged_targets.data(), s.staged_segments.data()));
  // The cube about the frame's origin with half side its half-diagonal holds every point.
  const double half_side = frame.radius;
  Vec3* const device_targets = s.targets.data();
  VortexSegment* const device_segments = s.segments.data();
  check(cudaMemcpyAsync(device_targets, s.staged_targets.data(), targets.size_bytes(),
                        cudaMemcpyHostToDevice, stream),
        "cudaMemcpy of the targets");
  check(cudaMemcpyAsync(device_segments, s.staged_segments.data(), segments.size_bytes(),
                        cudaMemcpyHostToDevice, stream),
        "cudaMemcpy of the segments");

  // Segments: keys, sort, gather, the leaves' float layout.
  segment_keys_kernel<<<blocks_for(segment_count, kThreads), kThreads, 0, stream>>>(
      device_segments, segment_count, frame.origin, half_side, s.keys[0].data(), s.order[0].data());
  check(cudaGetLastError(), "segment_keys_kernel launch");
  const int* segment_order = s.sort_by_key(segment_count);
  VortexSegment* const sorted = s.sorted_segments.data();
  gather_segments_kernel<<<blocks_for(segment_count, kThreads), kThreads, 0, stream>>>(
      device_segments, segment_order, segment_count, sorted);
  check(cudaGetLastError(), "gather_segments_kernel launch");
  float4* const starts = s.starts.data();
  float4* const vectors = s.vectors.data();
  float* const axes = s.axes.data();
  with_core_model(core, [&](auto model) {
    prepare_segments_kernel<decltype(model)::value>
        <<<blocks_for(segment_count, kThreads), kThreads, 0, stream>>>(
            sorted, segment_count, segment_count, frame.origin, frame.radius, starts, vectors,
            axes);
  });
  check(cudaGetLastError(), "prepare_segments_kernel launch");

  // Cells: the leaves from their segments, each level above from its
  // children, the extents from the segments again, then the cells' layout.
  const CellSums sums = s.cell_sums();
  check(cudaMemsetAsync(sums.extents, 0, shape.cells * sizeof(unsigned long long), stream),
        "cudaMemset of the extents");
  const int leaf_count = shape.count[0];
  build_leaves_kernel<<<blocks_for(32LL * leaf_count, kBuildThreads), kBuildThreads, 0, stream>>>(
      sorted, segment_count, frame.origin, leaf_count, shape.offset[0], sums);
  check(cudaGetLastError(), "build_leaves_kernel launch");
  for (int level = 1; level < shape.levels; ++level) {
    build_level_kernel<<<blocks_for(shape.count[level], kThreads), kThreads, 0, stream>>>(
        shape, level, sums);
    check(cudaGetLastError(), "build_level_kernel launch");
  }
  cell_extents_kernel<<<blocks_for(32LL * leaf_count, kBuildThreads), kBuildThreads, 0, stream>>>(
      sorted, segment_count, frame.origin, shape, sums);
  check(cudaGetLastError(), "cell_extents_kernel launch");
  TreeCell* const cells = s.cells.data();
  float* const moments = s.moments.data();
  finish_cells_kernel<<<blocks_for(shape.cells, kThreads), kThreads, 0, stream>>>(
      segment_count, shape, s.options.opening_angle, sums, cells, moments);
  check(cudaGetLastError(), "finish_cells_kernel launch");

  // Targets: keys, sort, gather (local float layout).
  target_keys_kernel<<<blocks_for(target_count, kThreads), kThreads, 0, stream>>>(
      device_targets, target_count, frame.origin, half_side, s.keys[0].data(), s.order[0].data());
  check(cudaGetLastError(), "target_keys_kernel launch");
  const int* target_order = s.sort_by_key(target_count);
  float4* const sorted_targets = s.sorted_targets.data();
  gather_targets_kernel<<<blocks_for(target_count, kThreads), kThreads, 0, stream>>>(
      device_targets, target_order, target_count, frame.origin, sorted_targets);
  check(cudaGetLastError(), "gather_targets_kernel launch");

  // Walk, then the velocities back in the caller's order.
  double* const partials = s.partial_velocities.data();
  double* const device_velocities = s.velocities.data();
  unsigned long long* const work = s.work.data();
  check(cudaMemsetAsync(work, 0, 2 * sizeof(unsigned long long), stream), "cudaMemset");
  const unsigned walk_blocks =
      blocks_for(static_cast<long long>((target_count + 31) / 32) * split.chunks, kWalkWarps);
  with_core_model(core, [&](auto model) {
    constexpr VortexCoreModel Core = decltype(model)::value;
    switch (s.options.expansion_order) {
      case 0:
        walk_kernel<Core, 0><<<walk_blocks, kWalkWarps * 32, 0, stream>>>(
            sorted_targets, target_count, shape, split, cells, moments, starts, vectors, axes,
            partials, work);
        break;
      case 1:
        walk_kernel<Core, 1><<<walk_blocks, kWalkWarps * 32, 0, stream>>>(
            sorted_targets, target_count, shape, split, cells, moments, starts, vectors, axes,
            partials, work);
        break;
      default:
        walk_kernel<Core, 2><<<walk_blocks, kWalkWarps * 32, 0, stream>>>(
            sorted_targets, target_count, shape, split, cells, moments, starts, vectors, axes,
            partials, work);
        break;
    }
  });
  check(cudaGetLastError(), "walk_kernel launch");
  scatter_velocities_kernel<<<blocks_for(3LL * target_count, kThreads), kThreads, 0, stream>>>(
      partials, split.chunks, target_order, target_count, device_velocities);
  check(cudaGetLastError(), "scatter_velocities_kernel launch");

  unsigned long long host_work[2] = {0, 0};
  check(cudaMemcpyAsync(s.staged_velocities.data(), device_velocities, velocities.size_bytes(),
                        cudaMemcpyDeviceToHost, stream),
        "cudaMemcpy of the velocities");
  check(cudaMemcpyAsync(host_work, work, sizeof host_work, cudaMemcpyDeviceToHost, stream),
        "cudaMemcpy of the work counts");
  check(cudaStreamSynchronize(stream), "cudaStreamSynchronize (or the tree code's kernels)");
  copy_velocities({s.staged_velocities.data(), velocities.size()}, velocities.data());
  counts.direct_interactions = static_cast<std::size_t>(host_work[0]);
  counts.expansion_interactions = static_cast<std::size_t>(host_work[1]);
  return counts;
}

}  // namespace rotornoise::backends::cuda

namespace rotornoise::backends {

BiotSavartSum make_cuda_tree_sum(const TreeCodeOptions& options) {
  // Shared by the copies of the returned function; the mutex serialises the
  // calls, which share the tree code's device buffers.
  struct Shared {
    std::mutex mutex;
    cuda::TreeBiotSavart tree;
    explicit Shared(const TreeCodeOptions& o) : tree(o) {}
  };
  const auto shared = std::make_shared<Shared>(options);
  return [shared](std::span<const Vec3> targets, std::span<const VortexSegment> segments,
                  VortexCoreModel core, std::span<Vec3> velocities) {
    const std::lock_guard lock(shared->mutex);
    shared->tree.induced_velocities(targets, segments, core, velocities);
  };
}

}  // namespace rotornoise::backends
