// cuda Biot–Savart kernel. Precision: see backend.hpp.
//
// Work layout. Targets come in tiles of kTargetTile (kThreads threads x
// kTargetsPerThread targets, register-blocked so that each segment read from
// shared memory serves several interactions), segments in tiles of
// kSegmentTile staged through shared memory. A unit of work is one target
// tile against one segment tile. The units, target-tile-major, are split into
// gridDim.x contiguous equal ranges, one per block, with as many blocks as are
// resident at once: every SM gets the same work whatever the sizes (1e4
// targets are only 10 target tiles, so one block per target tile would leave
// most of 132 SMs idle). A target tile covered by one block is written
// directly; one split between blocks leaves a partial sum per block, and a
// second kernel adds those in block order, so the result does not depend on
// timing. No atomics: the same inputs give the same bits.
//
// The interaction itself and the segments' float layout: segment_interaction.hpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "../induced_velocity_arguments.hpp"
#include "backend.hpp"
#include "host_staging.hpp"
#include "resident.hpp"
#include "segment_interaction.hpp"

namespace rotornoise::backends::cuda {
namespace {

constexpr int kThreads = 256;
constexpr int kTargetsPerThread = 2;
constexpr int kTargetTile = kThreads * kTargetsPerThread;
constexpr int kSegmentTile = 64;
static_assert(kSegmentTile % kFloatRun == 0 && kSegmentTile <= kThreads);
// Four resident blocks per SM (at most 64 registers a thread): 8 warps per
// scheduler to hide the latency of the MUFU queue (see docs/performance.md).
constexpr int kMinBlocksPerSm = 4;
/// All interactions of one shared-memory tile of segments with this thread's
/// targets; runs of kFloatRun are summed in float, then added in double.
template <VortexCoreModel Core, bool Masked>
__device__ __forceinline__ void add_segment_tile(const float3 (&p)[kTargetsPerThread],
                                                 double (&sum)[kTargetsPerThread][3],
                                                 const float4* starts, const float4* vectors,
                                                 const float* axes) {
#pragma unroll 1
  for (int run = 0; run < kSegmentTile; run += kFloatRun) {
    float3 partial[kTargetsPerThread];
#pragma unroll
    for (int t = 0; t < kTargetsPerThread; ++t) {
      partial[t] = make_float3(0.0f, 0.0f, 0.0f);
    }
#pragma unroll 4
    for (int k = run; k < run + kFloatRun; ++k) {
      const float4 start = starts[k];
      const float4 vector = vectors[k];
      const float axis = Masked ? axes[k] : 0.0f;
#pragma unroll
      for (int t = 0; t < kTargetsPerThread; ++t) {
        add_interaction<Core, Masked>(p[t], start, vector, axis, partial[t]);
      }
    }
#pragma unroll
    for (int t = 0; t < kTargetsPerThread; ++t) {
      sum[t][0] += partial[t].x;
      sum[t][1] += partial[t].y;
      sum[t][2] += partial[t].z;
    }
  }
}

/// First unit of block b when `units` units are split into `blocks` ranges.
__host__ __device__ __forceinline__ long long first_unit(long long b, long long units,
                                                         long long blocks) {
  return b * units / blocks;
}
/// The block whose range holds unit u: the largest b with first_unit(b) <= u.
__device__ __forceinline__ long long block_of_unit(long long u, long long units, long long blocks) {
  return ((u + 1) * blocks - 1) / units;
}

/// Partial sums: block b, slot 0 (its first target tile) or 1 (its last),
/// component k, tile-local target index: coalesced stores and loads.
__device__ __forceinline__ std::size_t partial_index(long long block, int slot, int component,
                                                     int local) {
  return ((static_cast<std::size_t>(block) * 2 + slot) * 3 + component) * kTargetTile + local;
}

template <VortexCoreModel Core>
__global__ void __launch_bounds__(kThreads, kMinBlocksPerSm)
    induced_velocities_kernel(const float4* __restrict__ targets, int target_count,
                              const float4* __restrict__ segment_starts,
                              const float4* __restrict__ segment_vectors,
                              const float* __restrict__ segment_axes, int segment_tiles,
                              long long units, double* __restrict__ velocities,
                              double* __restrict__ partials) {
  __shared__ float4 starts[kSegmentTile];
  __shared__ float4 vectors[kSegmentTile];
  __shared__ float axes[kSegmentTile];

  const long long begin = first_unit(blockIdx.x, units, gridDim.x);
  const long long end = first_unit(blockIdx.x + 1LL, units, gridDim.x);
  for (long long unit = begin; unit < end;) {
    const long long tile = unit / segment_tiles;
    const long long tile_begin = tile * segment_tiles;
    const long long tile_end = tile_begin + segment_tiles;
    const long long stop = min(end, tile_end);

    float3 p[kTargetsPerThread];
    double sum[kTargetsPerThread][3];
#pragma unroll
    for (int t = 0; t < kTargetsPerThread; ++t) {
      const long long i = tile * kTargetTile + t * kThreads + threadIdx.x;
      const float4 target = targets[min(i, static_cast<long long>(target_count) - 1)];
      p[t] = make_float3(target.x, target.y, target.z);
      sum[t][0] = sum[t][1] = sum[t][2] = 0.0;
    }
    for (long long u = unit; u < stop; ++u) {
      const int j = static_cast<int>(u - tile_begin) * kSegmentTile + static_cast<int>(threadIdx.x);
      __syncthreads();  // the previous tile is consumed
      bool singular = false;
      if (threadIdx.x < kSegmentTile) {
        starts[threadIdx.x] = segment_starts[j];
        vectors[threadIdx.x] = segment_vectors[j];
        axes[threadIdx.x] = segment_axes[j];
        singular = axes[threadIdx.x] >= 0.0f;
      }
      if (__syncthreads_or(singular)) {
        add_segment_tile<Core, true>(p, sum, starts, vectors, axes);
      } else {
        add_segment_tile<Core, false>(p, sum, starts, vectors, axes);
      }
    }

    if (unit == tile_begin && stop == tile_end) {
#pragma unroll
      for (int t = 0; t < kTargetsPerThread; ++t) {
        const long long i = tile * kTargetTile + t * kThreads + threadIdx.x;
        if (i < target_count) {
          double* const velocity = velocities + 3 * i;
          velocity[0] = sum[t][0];
          velocity[1] = sum[t][1];
          velocity[2] = sum[t][2];
        }
      }
    } else {
      const int slot = unit == begin ? 0 : 1;
#pragma unroll
      for (int t = 0; t < kTargetsPerThread; ++t) {
        const int local = t * kThreads + static_cast<int>(threadIdx.x);
        for (int k = 0; k < 3; ++k) {
          partials[partial_index(blockIdx.x, slot, k, local)] = sum[t][k];
        }
      }
    }
    unit = stop;
  }
}

/// velocities of the target tiles split between blocks: the blocks' partial
/// sums added in block order. One thread per target component.
__global__ void __launch_bounds__(256)
    add_partial_sums_kernel(int target_count, int segment_tiles, long long units, long long blocks,
                            const double* __restrict__ partials, double* __restrict__ velocities) {
  const long long index = static_cast<long long>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (index >= 3LL * target_count) {
    return;
  }
  const long long i = index / 3;
  const int component = static_cast<int>(index % 3);
  const long long tile = i / kTargetTile;
  const int local = static_cast<int>(i % kTargetTile);
  const long long first = block_of_unit(tile * segment_tiles, units, blocks);
  const long long last = block_of_unit((tile + 1) * segment_tiles - 1, units, blocks);
  if (first == last) {
    return;  // one block covered the tile and wrote it
  }
  double sum = 0.0;
  for (long long b = first; b <= last; ++b) {
    const int slot = first_unit(b, units, blocks) / segment_tiles == tile ? 0 : 1;
    sum += partials[partial_index(b, slot, component, local)];
  }
  velocities[index] = sum;
}

__global__ void prepare_targets_kernel(const Vec3* __restrict__ targets, int count, Vec3 origin,
                                       float4* __restrict__ local) {
  const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i < count) {
    const Vec3 p = targets[i];
    local[i] = make_float4(static_cast<float>(p.x - origin.x), static_cast<float>(p.y - origin.y),
                           static_cast<float>(p.z - origin.z), 0.0f);
  }
}

/// Resident blocks per SM of the interaction kernel, and the SM count.
template <VortexCoreModel Core>
long long resident_blocks() {
  int device = 0;
  check(cudaGetDevice(&device), "cudaGetDevice");
  int sms = 0;
  check(cudaDeviceGetAttribute(&sms, cudaDevAttrMultiProcessorCount, device),
        "cudaDeviceGetAttribute");
  int per_sm = 0;
  check(cudaOccupancyMaxActiveBlocksPerMultiprocessor(&per_sm, induced_velocities_kernel<Core>,
                                                      kThreads, 0),
        "cudaOccupancyMaxActiveBlocksPerMultiprocessor");
  return static_cast<long long>(std::max(per_sm, 1)) * sms;
}

template <VortexCoreModel Core>
void enqueue_with(const Vec3* targets, int target_count, const VortexSegment* segments,
                  int segment_count, const LocalFrame& frame, BiotSavartWorkspace& workspace,
                  double* velocities, cudaStream_t stream) {
  // Asked once per core model: the device does not change under a process.
  static const long long max_blocks = resident_blocks<Core>();
  const int segment_tiles = (segment_count + kSegmentTile - 1) / kSegmentTile;
  const int padded_segments = segment_tiles * kSegmentTile;
  const long long target_tiles = (target_count + kTargetTile - 1) / kTargetTile;
  const long long units = target_tiles * segment_tiles;
  const long long blocks = std::min(units, max_blocks);

  float4* const local_targets = workspace.targets.reserve(target_count);
  float4* const starts = workspace.segment_starts.reserve(padded_segments);
  float4* const vectors = workspace.segment_vectors.reserve(padded_segments);
  float* const axes = workspace.segment_axes.reserve(padded_segments);
  double* const partials =
      workspace.partials.reserve(static_cast<std::size_t>(blocks) * 2 * 3 * kTargetTile);

  constexpr int kPrepareThreads = 256;
  prepare_targets_kernel<<<(target_count + kPrepareThreads - 1) / kPrepareThreads, kPrepareThreads,
                           0, stream>>>(targets, target_count, frame.origin, local_targets);
  check(cudaGetLastError(), "prepare_targets_kernel launch");
  prepare_segments_kernel<Core>
      <<<(padded_segments + kPrepareThreads - 1) / kPrepareThreads, kPrepareThreads, 0, stream>>>(
          segments, segment_count, padded_segments, frame.origin, frame.radius, starts, vectors,
          axes);
  check(cudaGetLastError(), "prepare_segments_kernel launch");
  induced_velocities_kernel<Core><<<static_cast<unsigned>(blocks), kThreads, 0, stream>>>(
      local_targets, target_count, starts, vectors, axes, segment_tiles, units, velocities,
      partials);
  check(cudaGetLastError(), "induced_velocities_kernel launch");
  if (blocks > 1) {
    const long long components = 3LL * target_count;
    add_partial_sums_kernel<<<static_cast<unsigned>((components + 255) / 256), 256, 0, stream>>>(
        target_count, segment_tiles, units, blocks, partials, velocities);
    check(cudaGetLastError(), "add_partial_sums_kernel launch");
  }
}

}  // namespace

void enqueue_induced_velocities(const Vec3* targets, int target_count,
                                const VortexSegment* segments, int segment_count,
                                const LocalFrame& frame, VortexCoreModel core,
                                BiotSavartWorkspace& workspace, double* velocities,
                                cudaStream_t stream) {
  with_core_model(core, [&](auto model) {
    enqueue_with<decltype(model)::value>(targets, target_count, segments, segment_count, frame,
                                         workspace, velocities, stream);
  });
}

LocalFrame local_frame(std::span<const Vec3> points) {
  return LocalFrame::of(stage_call_inputs(points, {}, nullptr, nullptr));
}

LocalFrame local_frame(std::span<const Vec3> targets, std::span<const VortexSegment> segments) {
  return LocalFrame::of(stage_call_inputs(targets, segments, nullptr, nullptr));
}

float core_parameter(VortexCoreModel core, double core_radius, double length,
                     const LocalFrame& frame) {
  const double rc_squared = core_radius * core_radius;
  double parameter = 0.0;
  switch (core) {
    case VortexCoreModel::vatistas:
      parameter = rc_squared * rc_squared;
      break;
    case VortexCoreModel::rankine:
      parameter = rc_squared;
      break;
    case VortexCoreModel::lamb_oseen:
      parameter = rc_squared > 0.0 ? lamb_oseen_alpha / rc_squared : 0.0;
      break;
  }
  const auto as_float = static_cast<float>(parameter);
  if (as_float > 0.0f && std::isfinite(as_float)) {
    return as_float;
  }
  // A zero core, or one whose parameter is no float (rc below some 1e-11 m for
  // vatistas): the singular law, which so small a core does not change.
  constexpr double float_round_off = std::numeric_limits<float>::epsilon() / 2.0;  // 2^-24
  const double axis_h =
      std::max(singular_axis_tolerance * length, 8.0 * float_round_off * (frame.radius + length));
  return -static_cast<float>(axis_h * axis_h);
}

int checked_count(std::size_t count, const char* what) {
  if (count > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::length_error(std::string("cuda back-end: too many ") + what);
  }
  return static_cast<int>(count);
}

void CudaBackend::induced_velocities(std::span<const Vec3> targets,
                                     std::span<const VortexSegment> segments, VortexCoreModel core,
                                     std::span<Vec3> velocities) const {
  if (finish_trivial_induced_velocities(targets, segments, velocities)) {
    return;
  }
  const int target_count = checked_count(targets.size(), "targets");
  const int segment_count = checked_count(segments.size(), "segments");

  static_assert(sizeof(Vec3) == 3 * sizeof(double) && std::is_trivially_copyable_v<Vec3>);
  static_assert(std::is_trivially_copyable_v<VortexSegment>);
  const std::lock_guard lock(buffers_mutex_);
  check(cudaSetDevice(device_), "cudaSetDevice");
  // The inputs go through page-locked buffers, the frame found on the way;
  // the conversion to float runs on the device: the host only copies.
  Vec3* const staged_targets = buffers_.staged_targets.reserve(targets.size());
  VortexSegment* const staged_segments = buffers_.staged_segments.reserve(segments.size());
  Vec3* const staged_velocities = buffers_.staged_velocities.reserve(targets.size());
  const LocalFrame frame =
      LocalFrame::of(stage_call_inputs(targets, segments, staged_targets, staged_segments));
  Vec3* const device_targets = buffers_.targets.reserve(targets.size());
  VortexSegment* const device_segments = buffers_.segments.reserve(segments.size());
  double* const device_velocities = buffers_.velocities.reserve(3 * targets.size());
  const SynchronizeOnThrow drain{nullptr};
  check(cudaMemcpyAsync(device_targets, staged_targets, targets.size_bytes(),
                        cudaMemcpyHostToDevice, nullptr),
        "cudaMemcpy of the targets");
  check(cudaMemcpyAsync(device_segments, staged_segments, segments.size_bytes(),
                        cudaMemcpyHostToDevice, nullptr),
        "cudaMemcpy of the segments");
  enqueue_induced_velocities(device_targets, target_count, device_segments, segment_count, frame,
                             core, buffers_.workspace, device_velocities, nullptr);
  check(cudaMemcpyAsync(staged_velocities, device_velocities, velocities.size_bytes(),
                        cudaMemcpyDeviceToHost, nullptr),
        "cudaMemcpy of the velocities");
  check(cudaStreamSynchronize(nullptr), "cudaStreamSynchronize (or the kernels before it)");
  copy_velocities({staged_velocities, velocities.size()}, velocities.data());
}

// ResidentBiotSavart (resident.hpp)

struct ResidentBiotSavart::State {
  int target_count = 0;
  int segment_count = 0;
  VortexCoreModel core = VortexCoreModel::vatistas;
  LocalFrame frame;
  DeviceArray<Vec3> targets;
  DeviceArray<VortexSegment> segments;
  DeviceArray<double> velocities;
  BiotSavartWorkspace workspace;
  cudaStream_t stream = nullptr;
  cudaEvent_t start = nullptr;
  cudaEvent_t stop = nullptr;

  ~State() {
    // Destructors cannot throw; failures leak at worst.
    if (start != nullptr) cudaEventDestroy(start);
    if (stop != nullptr) cudaEventDestroy(stop);
    if (stream != nullptr) cudaStreamDestroy(stream);
  }
};

ResidentBiotSavart::ResidentBiotSavart(std::span<const Vec3> targets,
                                       std::span<const VortexSegment> segments,
                                       VortexCoreModel core)
    : state_(std::make_unique<State>()) {
  if (targets.empty() || segments.empty()) {
    throw std::invalid_argument("ResidentBiotSavart: no targets or no segments");
  }
  State& s = *state_;
  s.target_count = checked_count(targets.size(), "targets");
  s.segment_count = checked_count(segments.size(), "segments");
  s.core = core;
  s.frame = local_frame(targets, segments);
  check(cudaStreamCreateWithFlags(&s.stream, cudaStreamNonBlocking), "cudaStreamCreate");
  check(cudaEventCreate(&s.start), "cudaEventCreate");
  check(cudaEventCreate(&s.stop), "cudaEventCreate");
  check(cudaMemcpy(s.targets.reserve(targets.size()), targets.data(), targets.size_bytes(),
                   cudaMemcpyHostToDevice),
        "cudaMemcpy of the targets");
  check(cudaMemcpy(s.segments.reserve(segments.size()), segments.data(), segments.size_bytes(),
                   cudaMemcpyHostToDevice),
        "cudaMemcpy of the segments");
  s.velocities.reserve(3 * targets.size());
}

ResidentBiotSavart::~ResidentBiotSavart() = default;

void ResidentBiotSavart::enqueue() {
  State& s = *state_;
  enqueue_induced_velocities(s.targets.data(), s.target_count, s.segments.data(), s.segment_count,
                             s.frame, s.core, s.workspace, s.velocities.data(), s.stream);
}

double ResidentBiotSavart::time_calls_ms(int calls) {
  State& s = *state_;
  check(cudaEventRecord(s.start, s.stream), "cudaEventRecord");
  for (int call = 0; call < calls; ++call) {
    enqueue();
  }
  check(cudaEventRecord(s.stop, s.stream), "cudaEventRecord");
  check(cudaEventSynchronize(s.stop), "cudaEventSynchronize (or the kernels before it)");
  float milliseconds = 0.0f;
  check(cudaEventElapsedTime(&milliseconds, s.start, s.stop), "cudaEventElapsedTime");
  return static_cast<double>(milliseconds) / std::max(calls, 1);
}

std::vector<Vec3> ResidentBiotSavart::velocities() const {
  const State& s = *state_;
  std::vector<Vec3> result(static_cast<std::size_t>(s.target_count));
  check(cudaStreamSynchronize(s.stream), "cudaStreamSynchronize (or the kernels before it)");
  check(cudaMemcpy(result.data(), s.velocities.data(), result.size() * sizeof(Vec3),
                   cudaMemcpyDeviceToHost),
        "cudaMemcpy of the velocities");
  return result;
}

}  // namespace rotornoise::backends::cuda
