// cuda tree code for the Biot–Savart sum (tree_biot_savart.hpp): Barnes &
// Hut 1986 with the cpu tree code's second-order Cartesian expansion
// (cpu/segment_multipole.hpp, whose comment derives it) and acceptance test.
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
//     One block per cell sums, in double, the box of its endpoints, the
//     centre (the box's middle, as on the cpu), the radius rho (farthest
//     endpoint plus the largest core) and the moments about the centre.
// Walk: one warp per 32 consecutive sorted targets. A cell is taken from its
// expansion when the distance from the group's bounding box to its centre
// exceeds rho / theta (so it does for every target in the group: the cpu
// test, applied to the group's nearest point) and it holds at least
// kMinExpansionSegments segments; otherwise a leaf is summed directly with
// the direct kernel's interaction (same cores and degenerate cases) and any
// other cell is opened. The decisions are the warp's, so its lanes never
// diverge. Expansions are evaluated in float and added in double, as are the
// float sums of each leaf (at most 32 interactions, kFloatRun).
//
// Accuracy: the group test accepts a cell only where the cpu per-target test
// would, so the truncation error is bounded as the cpu tree code's at the same
// theta (docs/performance.md measures both); float adds some 1e-6 relative.
// Deterministic: no atomics on the velocities (the work counters use integer
// atomics).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cub/device/device_radix_sort.cuh>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "../factories.hpp"
#include "../forwarding_backend.hpp"
#include "../induced_velocity_arguments.hpp"
#include "../morton_key.hpp"
#include "backend.hpp"
#include "segment_interaction.hpp"
#include "tree_biot_savart.hpp"

namespace rotornoise::backends::cuda {
namespace {

constexpr int kLeafSize = 32;  // one segment per lane
constexpr int kBranching = 8;
/// Levels of the widest tree: 32 * 8^10 > 2^31 segments (checked_count's limit).
constexpr int kMaxLevels = 12;
/// A walk pops one cell and pushes at most 8: at most 7 per level stay behind.
constexpr int kStackSize = (kBranching - 1) * kMaxLevels + 2;
constexpr int kWalkWarps = 8;  // warps per block of the walk
constexpr int kBuildThreads = 256;
constexpr int kBuildWarps = kBuildThreads / 32;
/// A / (4 pi) (3), M / (4 pi) (9), traceless Q / (4 pi) (18): cpu::SegmentMultipole's layout.
constexpr int kMoments = 30;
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
  int count = (segments + kLeafSize - 1) / kLeafSize;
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

__device__ __forceinline__ void include_point(double3& low, double3& high, double x, double y,
                                              double z) {
  low = make_double3(fmin(low.x, x), fmin(low.y, y), fmin(low.z, z));
  high = make_double3(fmax(high.x, x), fmax(high.y, y), fmax(high.z, z));
}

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

__global__ void scatter_velocities_kernel(const double* __restrict__ sorted,
                                          const int* __restrict__ order, int count,
                                          double* __restrict__ velocities) {
  const int index = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (index < 3 * count) {
    const int k = index / 3;
    velocities[3 * order[k] + index % 3] = sorted[index];
  }
}

/// The block's sum (Max: maximum) of one value per thread, in thread 0.
template <bool Max>
__device__ __forceinline__ double block_reduce(double value, double* scratch) {
  for (int offset = 16; offset > 0; offset /= 2) {
    const double other = __shfl_down_sync(kFullWarp, value, offset);
    value = Max ? fmax(value, other) : value + other;
  }
  __syncthreads();  // scratch is free
  if (threadIdx.x % 32 == 0) {
    scratch[threadIdx.x / 32] = value;
  }
  __syncthreads();
  if (threadIdx.x == 0) {
    for (int w = 1; w < kBuildWarps; ++w) {
      value = Max ? fmax(value, scratch[w]) : value + scratch[w];
    }
  }
  return value;
}

/// Whether a segment induces anything (the reference's zeros are left out of
/// the cells' geometry and moments, as on the cpu).
__device__ __forceinline__ bool induces(const VortexSegment& s) {
  return s.circulation != 0.0 &&
         (s.end.x != s.start.x || s.end.y != s.start.y || s.end.z != s.start.z);
}

/// One block per cell: its range and children from its index (TreeShape),
/// then its centre, acceptance distance and moments from its segments.
__global__ void __launch_bounds__(kBuildThreads)
    build_cells_kernel(const VortexSegment* __restrict__ sorted, int count, Vec3 origin,
                       TreeShape shape, double opening_angle, TreeCell* __restrict__ cells,
                       float* __restrict__ moments) {
  __shared__ double scratch[kBuildWarps];
  __shared__ double shared_centre[3];
  const int cell_index = static_cast<int>(blockIdx.x);
  int level = 0;
  while (cell_index < shape.offset[level]) {
    ++level;  // levels are stored root first, so offsets fall with the level
  }
  const int index = cell_index - shape.offset[level];
  long long span = kLeafSize;
  for (int k = 0; k < level; ++k) {
    span *= kBranching;
  }
  const int begin = static_cast<int>(min(static_cast<long long>(count), index * span));
  const int end = static_cast<int>(min(static_cast<long long>(count), (index + 1) * span));

  // Pass 1: the box of the endpoints, the largest core, the segments kept.
  double3 low = make_double3(INFINITY, INFINITY, INFINITY);
  double3 high = make_double3(-INFINITY, -INFINITY, -INFINITY);
  double largest_core = 0.0;
  double kept = 0.0;
  for (int j = begin + static_cast<int>(threadIdx.x); j < end; j += kBuildThreads) {
    const VortexSegment s = sorted[j];
    if (induces(s)) {
      include_point(low, high, s.start.x - origin.x, s.start.y - origin.y, s.start.z - origin.z);
      include_point(low, high, s.end.x - origin.x, s.end.y - origin.y, s.end.z - origin.z);
      largest_core = fmax(largest_core, fabs(s.core_radius));
      kept += 1.0;
    }
  }
  // Minima as maxima of the negatives.
  const double low_x = -block_reduce<true>(-low.x, scratch);
  const double low_y = -block_reduce<true>(-low.y, scratch);
  const double low_z = -block_reduce<true>(-low.z, scratch);
  const double high_x = block_reduce<true>(high.x, scratch);
  const double high_y = block_reduce<true>(high.y, scratch);
  const double high_z = block_reduce<true>(high.z, scratch);
  largest_core = block_reduce<true>(largest_core, scratch);
  kept = block_reduce<false>(kept, scratch);
  if (threadIdx.x == 0) {
    // An empty cell's box is inverted (infinite): give it a finite centre.
    const bool none = kept == 0.0;
    shared_centre[0] = none ? 0.0 : 0.5 * (low_x + high_x);
    shared_centre[1] = none ? 0.0 : 0.5 * (low_y + high_y);
    shared_centre[2] = none ? 0.0 : 0.5 * (low_z + high_z);
    scratch[0] = kept;
  }
  __syncthreads();
  const double centre[3] = {shared_centre[0], shared_centre[1], shared_centre[2]};
  const bool empty = scratch[0] == 0.0;
  __syncthreads();

  // Pass 2: the farthest endpoint and the moments about the centre
  // (cpu::SegmentMultipole::add, in the same layout).
  double extent_squared = 0.0;
  double sums[kMoments] = {};
  for (int j = begin + static_cast<int>(threadIdx.x); j < end && !empty; j += kBuildThreads) {
    const VortexSegment s = sorted[j];
    if (!induces(s)) {
      continue;
    }
    const double a[3] = {s.start.x - origin.x - centre[0], s.start.y - origin.y - centre[1],
                         s.start.z - origin.z - centre[2]};
    const double b[3] = {s.end.x - origin.x - centre[0], s.end.y - origin.y - centre[1],
                         s.end.z - origin.z - centre[2]};
    extent_squared = fmax(extent_squared, fmax(a[0] * a[0] + a[1] * a[1] + a[2] * a[2],
                                               b[0] * b[0] + b[1] * b[1] + b[2] * b[2]));
    const double l[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double d[3] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
    const double scale = s.circulation / (4.0 * pi);
    double second[6];
    int m = 0;
    for (int p = 0; p < 3; ++p) {
      for (int q = p; q < 3; ++q) {
        second[m++] = d[p] * d[q] + l[p] * l[q] / 12.0;
      }
    }
    for (int p = 0; p < 3; ++p) {
      const double alpha = l[p] * scale;
      sums[p] += alpha;
      for (int q = 0; q < 3; ++q) {
        sums[3 + 3 * p + q] += alpha * d[q];
      }
      for (int k = 0; k < 6; ++k) {
        sums[12 + 6 * p + k] += alpha * second[k];
      }
    }
  }
  extent_squared = block_reduce<true>(extent_squared, scratch);
  for (int k = 0; k < kMoments; ++k) {
    sums[k] = block_reduce<false>(sums[k], scratch);
  }
  if (threadIdx.x != 0) {
    return;
  }
  TreeCell cell;
  cell.begin = begin;
  cell.end = end;
  cell.first_child = level > 0 ? shape.offset[level - 1] + kBranching * index : 0;
  cell.child_count = level > 0 ? min(kBranching, shape.count[level - 1] - kBranching * index) : 0;
  if (empty) {
    // Nothing in it induces: no segments, no children, never expanded.
    cell.end = begin;
    cell.child_count = 0;
  }
  const double rho = sqrt(extent_squared) + largest_core;
  float acceptance = INFINITY;
  if (!empty && kept >= kMinExpansionSegments && opening_angle > 0.0) {
    acceptance = static_cast<float>((rho / opening_angle) * (rho / opening_angle));
  }
  cell.centre = make_float4(static_cast<float>(centre[0]), static_cast<float>(centre[1]),
                            static_cast<float>(centre[2]), acceptance);
  cells[cell_index] = cell;
  // Q traceless in its last two indices (grad^2 G = 0, segment_multipole.hpp).
  for (int p = 0; p < 3; ++p) {
    double* q = &sums[12 + 6 * p];
    const double third_trace = (q[0] + q[3] + q[5]) / 3.0;
    q[0] -= third_trace;
    q[3] -= third_trace;
    q[5] -= third_trace;
  }
  for (int k = 0; k < kMoments; ++k) {
    moments[static_cast<std::size_t>(cell_index) * kMoments + k] = static_cast<float>(sums[k]);
  }
}

/// cpu::SegmentMultipole::velocity<Order> in float: the velocity at r = x - c
/// of the moments `m` (kMoments floats, read by the whole warp at once).
template <int Order>
__device__ __forceinline__ float3 expansion_velocity(float rx, float ry, float rz,
                                                     const float* __restrict__ m) {
  const float r2 = rx * rx + ry * ry + rz * rz;
  const float inv_r = rsqrtf(r2);
  const float inv_r2 = inv_r * inv_r;
  const float inv_r3 = inv_r * inv_r2;
  // Order 0: A x R / r^3.
  float ux = (__ldg(m + 1) * rz - __ldg(m + 2) * ry) * inv_r3;
  float uy = (__ldg(m + 2) * rx - __ldg(m + 0) * rz) * inv_r3;
  float uz = (__ldg(m + 0) * ry - __ldg(m + 1) * rx) * inv_r3;
  if constexpr (Order >= 1) {
    // Order 1: -w / r^3 + 3 (M R) x R / r^5.
    float f[9];
#pragma unroll
    for (int k = 0; k < 9; ++k) {
      f[k] = __ldg(m + 3 + k);
    }
    const float wx = f[5] - f[7];
    const float wy = f[6] - f[2];
    const float wz = f[1] - f[3];
    const float mx = f[0] * rx + f[1] * ry + f[2] * rz;
    const float my = f[3] * rx + f[4] * ry + f[5] * rz;
    const float mz = f[6] * rx + f[7] * ry + f[8] * rz;
    const float inv_r5_3 = 3.0f * inv_r3 * inv_r2;
    ux += -wx * inv_r3 + (my * rz - mz * ry) * inv_r5_3;
    uy += -wy * inv_r3 + (mz * rx - mx * rz) * inv_r5_3;
    uz += -wz * inv_r3 + (mx * ry - my * rx) * inv_r5_3;
  }
  if constexpr (Order >= 2) {
    // Order 2: -3 v / r^5 + 15/2 (q x R) / r^7, P_ap = Q_ape R_e.
    float p[9];
#pragma unroll
    for (int a = 0; a < 3; ++a) {
      const float* q = m + 12 + 6 * a;
      p[3 * a + 0] = __ldg(q + 0) * rx + __ldg(q + 1) * ry + __ldg(q + 2) * rz;
      p[3 * a + 1] = __ldg(q + 1) * rx + __ldg(q + 3) * ry + __ldg(q + 4) * rz;
      p[3 * a + 2] = __ldg(q + 2) * rx + __ldg(q + 4) * ry + __ldg(q + 5) * rz;
    }
    const float vx = p[5] - p[7];
    const float vy = p[6] - p[2];
    const float vz = p[1] - p[3];
    const float qx = p[0] * rx + p[1] * ry + p[2] * rz;
    const float qy = p[3] * rx + p[4] * ry + p[5] * rz;
    const float qz = p[6] * rx + p[7] * ry + p[8] * rz;
    const float inv_r5 = inv_r3 * inv_r2;
    const float inv_r7 = inv_r5 * inv_r2;
    ux += -3.0f * vx * inv_r5 + 7.5f * (qy * rz - qz * ry) * inv_r7;
    uy += -3.0f * vy * inv_r5 + 7.5f * (qz * rx - qx * rz) * inv_r7;
    uz += -3.0f * vz * inv_r5 + 7.5f * (qx * ry - qy * rx) * inv_r7;
  }
  return make_float3(ux, uy, uz);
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

/// One warp per 32 sorted targets (see the top of the file). `work` gets the
/// pairs summed directly ([0]) and the expansions taken ([1]), per target.
template <VortexCoreModel Core, int Order>
__global__ void __launch_bounds__(kWalkWarps * 32)
    walk_kernel(const float4* __restrict__ targets, int target_count,
                const TreeCell* __restrict__ cells, const float* __restrict__ moments,
                const float4* __restrict__ segment_starts,
                const float4* __restrict__ segment_vectors, const float* __restrict__ segment_axes,
                double* __restrict__ velocities, unsigned long long* __restrict__ work) {
  __shared__ int stacks[kWalkWarps][kStackSize];
  __shared__ float4 leaf_starts[kWalkWarps][kLeafSize];
  __shared__ float4 leaf_vectors[kWalkWarps][kLeafSize];
  __shared__ float leaf_axes[kWalkWarps][kLeafSize];
  const int warp = static_cast<int>(threadIdx.x) / 32;
  const int lane = static_cast<int>(threadIdx.x) % 32;
  const int first = (static_cast<int>(blockIdx.x) * kWalkWarps + warp) * 32;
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
  if (lane == 0) {
    stack[0] = 0;  // the root
  }
  __syncwarp();
  int top = 1;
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
      const float3 v = expansion_velocity<Order>(
          p.x - cx, p.y - cy, p.z - cz, moments + static_cast<std::size_t>(node) * kMoments);
      sum_x += v.x;
      sum_y += v.y;
      sum_z += v.z;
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
    velocities[3 * i + 0] = sum_x;
    velocities[3 * i + 1] = sum_y;
    velocities[3 * i + 2] = sum_z;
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
  CudaStream stream;
  DeviceArray<Vec3> targets;
  DeviceArray<VortexSegment> segments;
  DeviceArray<VortexSegment> sorted_segments;
  DeviceArray<unsigned long long> keys[2];
  DeviceArray<int> order[2];
  DeviceArray<unsigned char> sort_storage;
  DeviceArray<float4> sorted_targets;
  DeviceArray<float4> starts;
  DeviceArray<float4> vectors;
  DeviceArray<float> axes;
  DeviceArray<TreeCell> cells;
  DeviceArray<float> moments;
  DeviceArray<double> sorted_velocities;
  DeviceArray<double> velocities;
  DeviceArray<unsigned long long> work;

  /// Sorts `count` keys (keys[0]) with their indices (order[0]); the sorted
  /// indices end in the returned buffer.
  int* sort_by_key(int count);
};

int* TreeBiotSavart::State::sort_by_key(int count) {
  cub::DoubleBuffer<unsigned long long> key_buffer(keys[0].data(), keys[1].data());
  cub::DoubleBuffer<int> order_buffer(order[0].data(), order[1].data());
  std::size_t bytes = 0;
  check(cub::DeviceRadixSort::SortPairs(nullptr, bytes, key_buffer, order_buffer, count, 0, 63,
                                        stream.get()),
        "cub::DeviceRadixSort (size query)");
  check(
      cub::DeviceRadixSort::SortPairs(sort_storage.reserve(std::max<std::size_t>(bytes, 1)), bytes,
                                      key_buffer, order_buffer, count, 0, 63, stream.get()),
      "cub::DeviceRadixSort");
  return order_buffer.Current();
}

TreeBiotSavart::TreeBiotSavart(const TreeCodeOptions& options) : state_(std::make_unique<State>()) {
  // As the cpu tree code checks them.
  if (!(options.opening_angle >= 0.0 && options.opening_angle < 1.0)) {
    throw std::invalid_argument("TreeBiotSavart: opening_angle must lie in [0, 1)");
  }
  if (options.expansion_order < 0 || options.expansion_order > 2) {
    throw std::invalid_argument("TreeBiotSavart: expansion_order must be 0, 1 or 2");
  }
  state_->options = options;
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
  const int target_count = checked_count(targets.size(), "targets");
  const int segment_count = checked_count(segments.size(), "segments");
  const TreeShape shape = tree_shape(segment_count);
  const LocalFrame frame = local_frame(targets, segments);
  // The cube about the frame's origin with half side its half-diagonal holds every point.
  const double half_side = frame.radius;
  const cudaStream_t stream = s.stream.get();
  constexpr int kThreads = 256;

  Vec3* const device_targets = s.targets.reserve(targets.size());
  VortexSegment* const device_segments = s.segments.reserve(segments.size());
  check(cudaMemcpyAsync(device_targets, targets.data(), targets.size_bytes(),
                        cudaMemcpyHostToDevice, stream),
        "cudaMemcpy of the targets");
  check(cudaMemcpyAsync(device_segments, segments.data(), segments.size_bytes(),
                        cudaMemcpyHostToDevice, stream),
        "cudaMemcpy of the segments");
  const int largest = std::max(target_count, segment_count);
  s.keys[0].reserve(largest);
  s.keys[1].reserve(largest);
  s.order[0].reserve(largest);
  s.order[1].reserve(largest);

  // Segments: keys, sort, gather, the leaves' float layout.
  segment_keys_kernel<<<blocks_for(segment_count, kThreads), kThreads, 0, stream>>>(
      device_segments, segment_count, frame.origin, half_side, s.keys[0].data(), s.order[0].data());
  check(cudaGetLastError(), "segment_keys_kernel launch");
  const int* segment_order = s.sort_by_key(segment_count);
  VortexSegment* const sorted = s.sorted_segments.reserve(segments.size());
  gather_segments_kernel<<<blocks_for(segment_count, kThreads), kThreads, 0, stream>>>(
      device_segments, segment_order, segment_count, sorted);
  check(cudaGetLastError(), "gather_segments_kernel launch");
  float4* const starts = s.starts.reserve(segments.size());
  float4* const vectors = s.vectors.reserve(segments.size());
  float* const axes = s.axes.reserve(segments.size());
  with_core_model(core, [&](auto model) {
    prepare_segments_kernel<decltype(model)::value>
        <<<blocks_for(segment_count, kThreads), kThreads, 0, stream>>>(
            sorted, segment_count, segment_count, frame.origin, frame.radius, starts, vectors,
            axes);
  });
  check(cudaGetLastError(), "prepare_segments_kernel launch");

  // Cells.
  TreeCell* const cells = s.cells.reserve(static_cast<std::size_t>(shape.cells));
  float* const moments = s.moments.reserve(static_cast<std::size_t>(shape.cells) * kMoments);
  build_cells_kernel<<<static_cast<unsigned>(shape.cells), kBuildThreads, 0, stream>>>(
      sorted, segment_count, frame.origin, shape, s.options.opening_angle, cells, moments);
  check(cudaGetLastError(), "build_cells_kernel launch");

  // Targets: keys, sort, gather (local float layout).
  target_keys_kernel<<<blocks_for(target_count, kThreads), kThreads, 0, stream>>>(
      device_targets, target_count, frame.origin, half_side, s.keys[0].data(), s.order[0].data());
  check(cudaGetLastError(), "target_keys_kernel launch");
  const int* target_order = s.sort_by_key(target_count);
  float4* const sorted_targets = s.sorted_targets.reserve(targets.size());
  gather_targets_kernel<<<blocks_for(target_count, kThreads), kThreads, 0, stream>>>(
      device_targets, target_order, target_count, frame.origin, sorted_targets);
  check(cudaGetLastError(), "gather_targets_kernel launch");

  // Walk, then the velocities back in the caller's order.
  double* const sorted_velocities = s.sorted_velocities.reserve(3 * targets.size());
  double* const device_velocities = s.velocities.reserve(3 * targets.size());
  unsigned long long* const work = s.work.reserve(2);
  check(cudaMemsetAsync(work, 0, 2 * sizeof(unsigned long long), stream), "cudaMemset");
  const unsigned walk_blocks = blocks_for(target_count, kWalkWarps * 32);
  with_core_model(core, [&](auto model) {
    constexpr VortexCoreModel Core = decltype(model)::value;
    switch (s.options.expansion_order) {
      case 0:
        walk_kernel<Core, 0><<<walk_blocks, kWalkWarps * 32, 0, stream>>>(
            sorted_targets, target_count, cells, moments, starts, vectors, axes, sorted_velocities,
            work);
        break;
      case 1:
        walk_kernel<Core, 1><<<walk_blocks, kWalkWarps * 32, 0, stream>>>(
            sorted_targets, target_count, cells, moments, starts, vectors, axes, sorted_velocities,
            work);
        break;
      default:
        walk_kernel<Core, 2><<<walk_blocks, kWalkWarps * 32, 0, stream>>>(
            sorted_targets, target_count, cells, moments, starts, vectors, axes, sorted_velocities,
            work);
        break;
    }
  });
  check(cudaGetLastError(), "walk_kernel launch");
  scatter_velocities_kernel<<<blocks_for(3LL * target_count, kThreads), kThreads, 0, stream>>>(
      sorted_velocities, target_order, target_count, device_velocities);
  check(cudaGetLastError(), "scatter_velocities_kernel launch");

  unsigned long long host_work[2] = {0, 0};
  check(cudaMemcpyAsync(velocities.data(), device_velocities, velocities.size_bytes(),
                        cudaMemcpyDeviceToHost, stream),
        "cudaMemcpy of the velocities");
  check(cudaMemcpyAsync(host_work, work, sizeof host_work, cudaMemcpyDeviceToHost, stream),
        "cudaMemcpy of the work counts");
  check(cudaStreamSynchronize(stream), "cudaStreamSynchronize (or the tree code's kernels)");
  counts.direct_interactions = static_cast<std::size_t>(host_work[0]);
  counts.expansion_interactions = static_cast<std::size_t>(host_work[1]);
  return counts;
}

namespace {

/// with_biot_savart_summation's back-end on a cuda back-end: sums of at least
/// min_segments segments on the GPU tree code, the others direct.
class CudaTreeCodeBackend final : public ForwardingBackend {
 public:
  CudaTreeCodeBackend(std::unique_ptr<Backend> direct, const TreeCodeOptions& options,
                      std::size_t min_segments)
      : ForwardingBackend(std::move(direct)), min_segments_(min_segments), tree_(options) {}
  std::string description() const override {
    char text[96];
    std::snprintf(text, sizeof text,
                  "; Biot-Savart of %zu or more segments: cuda tree code, theta %g", min_segments_,
                  tree_.options().opening_angle);
    return wrapped().description() + text;
  }
  void induced_velocities(std::span<const Vec3> targets, std::span<const VortexSegment> segments,
                          VortexCoreModel core, std::span<Vec3> velocities) const override {
    if (segments.size() < min_segments_) {
      wrapped().induced_velocities(targets, segments, core, velocities);
      return;
    }
    const std::lock_guard lock(mutex_);
    tree_.induced_velocities(targets, segments, core, velocities);
  }

 private:
  std::size_t min_segments_;
  mutable std::mutex mutex_;
  mutable TreeBiotSavart tree_;
};

}  // namespace
}  // namespace rotornoise::backends::cuda

namespace rotornoise::backends {

std::unique_ptr<Backend> make_cuda_tree_code_backend(std::unique_ptr<Backend> direct,
                                                     const TreeCodeOptions& options,
                                                     std::size_t min_segments) {
  return std::make_unique<cuda::CudaTreeCodeBackend>(std::move(direct), options, min_segments);
}

}  // namespace rotornoise::backends
