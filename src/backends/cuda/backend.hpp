#pragma once
// The cuda back-end: register-blocked target tiles against shared-memory
// segment tiles, balanced over all SMs (Biot–Savart, biot_savart.cu), one
// thread per matrix entry (influence matrix), float arithmetic for each
// segment–target interaction. Included by the .cu files only: it holds the
// device code they share.
//
// Precision. Every coordinate is taken relative to a local origin, the centre
// of the bounding box of the call's points, before it is rounded to float, so
// the rounding is 2^-24 of the size of the configuration, not of its distance
// from the global origin (a rotor 100 m from it loses nothing). The
// interaction runs in float; partial sums of at most kFloatRun interactions
// stay in float and are added in double, so the sum over many segments adds
// no error beyond that of the runs. For well-separated points that is some
// 1e-6 of the sum of the magnitudes of the contributions; within a distance d
// of a filament the rounded positions dominate, an absolute error of order
// Gamma / (2 pi d^2) * 2^-24 R, and Gamma / (4 pi rc) * (2^-24 R / rc) inside a
// core (R the half-diagonal of the bounding box).
// The same holds for the partial sums of target tiles split between blocks,
// added in double in a fixed order.
// cos th1 - cos th2 is evaluated without cancellation (see segment_velocity
// and, for Biot–Savart, the top of biot_savart.cu),
// which matters most for targets on the line beyond a segment's end: the
// nodes of a straight wake filament.
#include <cuda_runtime.h>
#include <cusolverDn.h>

#include <algorithm>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "../point_bounds.hpp"
#include "rotornoise/backends/backend.hpp"

namespace rotornoise::backends::cuda {

/// Throws std::runtime_error naming `what` and the CUDA error unless `status` is success.
inline void check(cudaError_t status, const char* what) {
  if (status != cudaSuccess) {
    throw std::runtime_error(std::string("cuda back-end: ") + what + ": " +
                             cudaGetErrorString(status));
  }
}

/// A device allocation of `count` elements of T, freed on destruction.
template <typename T>
class DeviceBuffer {
 public:
  explicit DeviceBuffer(std::size_t count) {
    if (count > 0) {
      check(cudaMalloc(reinterpret_cast<void**>(&data_), count * sizeof(T)), "cudaMalloc");
    }
  }
  /// A copy of `host` on the device.
  explicit DeviceBuffer(std::span<const T> host) : DeviceBuffer(host.size()) {
    if (!host.empty()) {
      check(cudaMemcpy(data_, host.data(), host.size_bytes(), cudaMemcpyHostToDevice),
            "cudaMemcpy to the device");
    }
  }
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  ~DeviceBuffer() {
    if (data_ != nullptr) {
      cudaFree(data_);  // A destructor cannot throw; a failed free leaks at worst.
    }
  }
  T* data() const { return data_; }

 private:
  T* data_ = nullptr;
};

/// The capacity to allocate for `count` elements when `capacity` is too
/// small: at least half as much again, so that inputs growing a little every
/// step (a wake filling to its cut-off) reallocate only some tens of times.
inline std::size_t grown_capacity(std::size_t count, std::size_t capacity) {
  return capacity == 0 ? count : std::max(count, capacity + capacity / 2);
}

/// Where a GrowingArray lives: device memory, or page-locked host memory,
/// between which and the device copies run at the link's speed and
/// asynchronously (copies from pageable memory go through the driver's
/// staging buffers).
enum class MemorySpace { device, pinned_host };

/// An allocation that grows on demand and keeps its storage between calls,
/// so that repeated kernel calls of similar size allocate nothing. The
/// contents are not kept when it grows.
template <typename T, MemorySpace Space>
class GrowingArray {
 public:
  GrowingArray() = default;
  GrowingArray(const GrowingArray&) = delete;
  GrowingArray& operator=(const GrowingArray&) = delete;
  ~GrowingArray() {
    if (data_ != nullptr) {
      release(data_);  // A destructor cannot throw; a failed free leaks at worst.
    }
  }
  /// Room for at least `count` elements.
  T* reserve(std::size_t count) {
    if (count > capacity_) {
      const std::size_t capacity = grown_capacity(count, capacity_);
      if (data_ != nullptr) {
        check(release(data_), Space == MemorySpace::device ? "cudaFree" : "cudaFreeHost");
        data_ = nullptr;
        capacity_ = 0;
      }
      // The margin is a convenience: if it does not fit, the exact size.
      if (allocate(capacity) == cudaSuccess) {
        capacity_ = capacity;
      } else {
        cudaGetLastError();  // clears the failed allocation's error
        check(allocate(count), Space == MemorySpace::device ? "cudaMalloc" : "cudaMallocHost");
        capacity_ = count;
      }
    }
    return data_;
  }
  T* data() const { return data_; }

 private:
  cudaError_t allocate(std::size_t count) {
    void** const address = reinterpret_cast<void**>(&data_);
    if constexpr (Space == MemorySpace::device) {
      return cudaMalloc(address, count * sizeof(T));
    } else {
      return cudaMallocHost(address, count * sizeof(T));
    }
  }
  static cudaError_t release(T* data) {
    if constexpr (Space == MemorySpace::device) {
      return cudaFree(data);
    } else {
      return cudaFreeHost(data);
    }
  }
  T* data_ = nullptr;
  std::size_t capacity_ = 0;
};

template <typename T>
using DeviceArray = GrowingArray<T, MemorySpace::device>;
template <typename T>
using PinnedArray = GrowingArray<T, MemorySpace::pinned_host>;

/// Waits for `stream` when the scope is left by an exception: asynchronous
/// copies from page-locked staging buffers may still be reading them, and
/// the next call refills (or frees) those buffers.
struct SynchronizeOnThrow {
  cudaStream_t stream;
  int exceptions = std::uncaught_exceptions();
  ~SynchronizeOnThrow() {
    if (std::uncaught_exceptions() > exceptions) {
      cudaStreamSynchronize(stream);  // A destructor cannot throw: its error is dropped.
    }
  }
};

/// A non-blocking CUDA stream, destroyed with the object.
class CudaStream {
 public:
  CudaStream() {
    check(cudaStreamCreateWithFlags(&stream_, cudaStreamNonBlocking), "cudaStreamCreate");
  }
  CudaStream(const CudaStream&) = delete;
  CudaStream& operator=(const CudaStream&) = delete;
  ~CudaStream() { cudaStreamDestroy(stream_); }  // A destructor cannot throw.
  cudaStream_t get() const { return stream_; }

 private:
  cudaStream_t stream_ = nullptr;
};

/// A CUDA event without timing (for ordering streams), destroyed with the object.
class CudaEvent {
 public:
  CudaEvent() {
    check(cudaEventCreateWithFlags(&event_, cudaEventDisableTiming), "cudaEventCreate");
  }
  CudaEvent(const CudaEvent&) = delete;
  CudaEvent& operator=(const CudaEvent&) = delete;
  ~CudaEvent() { cudaEventDestroy(event_); }
  cudaEvent_t get() const { return event_; }

 private:
  cudaEvent_t event_ = nullptr;
};

/// The local frame of one call: coordinates are rounded to float relative to
/// `origin`; `radius` is the half-diagonal of the bounding box.
struct LocalFrame {
  Vec3 origin;
  double radius = 0.0;

  static LocalFrame of(const PointBounds& bounds) {
    return {(bounds.low + bounds.high) * 0.5, 0.5 * norm(bounds.high - bounds.low)};
  }

  float4 point(const Vec3& p, float w) const {
    return make_float4(static_cast<float>(p.x - origin.x), static_cast<float>(p.y - origin.y),
                       static_cast<float>(p.z - origin.z), w);
  }
};

/// The frame of the bounding box of `points` (at least one).
LocalFrame local_frame(std::span<const Vec3> points);
/// The frame of the bounding box of the targets and segment endpoints (at least one point).
LocalFrame local_frame(std::span<const Vec3> targets, std::span<const VortexSegment> segments);

/// What the kernels know of a segment's core, in one float:
///   > 0: a cored segment: rc^4 (vatistas), rc^2 (rankine), alpha / rc^2 (lamb-oseen);
///  <= 0: the singular law, zero where h^2 <= -value. The reference's axis rule
///        is h <= singular_axis_tolerance |r0|; in float the round-off of h is
///        of order 2^-24 (R + |r0|), so the kernels widen it to that.
float core_parameter(VortexCoreModel core, double core_radius, double length,
                     const LocalFrame& frame);

/// `count` as the int the kernels index with; throws std::length_error when it does not fit.
int checked_count(std::size_t count, const char* what);

/// Calls f(std::integral_constant<VortexCoreModel, core>{}), so that f can
/// instantiate a kernel for the model; throws std::logic_error for an unknown one.
template <typename F>
void with_core_model(VortexCoreModel core, F&& f) {
  switch (core) {
    case VortexCoreModel::vatistas:
      return f(std::integral_constant<VortexCoreModel, VortexCoreModel::vatistas>{});
    case VortexCoreModel::rankine:
      return f(std::integral_constant<VortexCoreModel, VortexCoreModel::rankine>{});
    case VortexCoreModel::lamb_oseen:
      return f(std::integral_constant<VortexCoreModel, VortexCoreModel::lamb_oseen>{});
  }
  throw std::logic_error("unknown vortex core model");
}

/// Interactions summed in float before the partial sum is added in double.
inline constexpr int kFloatRun = 32;

/// K(h) / h^2 for a cored segment (core_parameter > 0), finite at h = 0, as the
/// reference's core_factor_over_h_squared.
template <VortexCoreModel Core>
__device__ __forceinline__ float cored_factor_over_h_squared(float h_squared, float parameter) {
  if constexpr (Core == VortexCoreModel::vatistas) {
    // Vatistas n = 2, paper eq. 6: h / sqrt(rc^4 + h^4) in place of 1/h.
    return rsqrtf(fmaf(h_squared, h_squared, parameter));
  } else if constexpr (Core == VortexCoreModel::rankine) {
    return __fdividef(1.0f, fmaxf(h_squared, parameter));
  } else {
    // Lamb-Oseen: -expm1(-x) / h^2 with x = alpha h^2 / rc^2 -> alpha / rc^2 as h -> 0.
    const float x = parameter * h_squared;
    return x > 0.0f ? __fdividef(-expm1f(-x), h_squared) : parameter;
  }
}

/// Velocity induced at p by the segment a -> b (r0 = b - a, inv_r0_squared =
/// 1/|r0|^2 or 0 for a zero-length segment): Katz & Plotkin eq. 10.115 with a
/// core factor (paper eqs. 5-6), in float (rsqrtf and __fdividef: 2 ulp), with
/// the reference's zeros (target at an endpoint, zero-length segment, on the
/// axis of a singular segment).
///   r1 x r2 = r0 x r1, which has no cancellation for distant targets; and
///   r0 . (r1/|r1| - r2/|r2|) = (1/|r1| + 1/|r2|) (|r1||r2| - r1.r2),
/// where |r1||r2| - r1.r2 = |r1 x r2|^2 / (|r1||r2| + r1.r2) is used when
/// r1.r2 > 0, so neither form subtracts nearly equal numbers.
template <VortexCoreModel Core>
__device__ __forceinline__ float3 segment_velocity(float3 p, float3 a, float3 b, float3 r0,
                                                   float inv_r0_squared, float circulation_over_4pi,
                                                   float core_parameter) {
  const float r1x = p.x - a.x;
  const float r1y = p.y - a.y;
  const float r1z = p.z - a.z;
  const float r2x = p.x - b.x;
  const float r2y = p.y - b.y;
  const float r2z = p.z - b.z;
  const float r1_squared = r1x * r1x + r1y * r1y + r1z * r1z;
  const float r2_squared = r2x * r2x + r2y * r2y + r2z * r2z;
  const float inv_r1 = rsqrtf(r1_squared);
  const float inv_r2 = rsqrtf(r2_squared);

  const float cx = r0.y * r1z - r0.z * r1y;
  const float cy = r0.z * r1x - r0.x * r1z;
  const float cz = r0.x * r1y - r0.y * r1x;
  const float c_squared = cx * cx + cy * cy + cz * cz;
  const float h_squared = c_squared * inv_r0_squared;

  const float r1_r2 = (r1_squared * inv_r1) * (r2_squared * inv_r2);
  const float r1_dot_r2 = r1x * r2x + r1y * r2y + r1z * r2z;
  const float angle_term =
      r1_dot_r2 > 0.0f ? __fdividef(c_squared, r1_r2 + r1_dot_r2) : r1_r2 - r1_dot_r2;
  const float cos_difference_times_r0 = (inv_r1 + inv_r2) * angle_term;

  float factor;  // K / h^2
  if (core_parameter > 0.0f) {
    factor = cored_factor_over_h_squared<Core>(h_squared, core_parameter);
  } else {
    factor = h_squared > -core_parameter ? __fdividef(1.0f, h_squared) : 0.0f;
  }
  const float scale = circulation_over_4pi * cos_difference_times_r0 * inv_r0_squared * factor;
  const float masked_scale = r1_squared > 0.0f && r2_squared > 0.0f ? scale : 0.0f;
  return make_float3(cx * masked_scale, cy * masked_scale, cz * masked_scale);
}

/// Device storage of the Biot–Savart kernel (biot_savart.cu): the kernel's
/// float layout of targets and segments and the partial sums of split target
/// tiles. Kept between calls; grows to the largest call seen.
struct BiotSavartWorkspace {
  DeviceArray<float4> targets;          // (p - origin, 0)
  DeviceArray<float4> segment_starts;   // (a - origin, Gamma / (4 pi))
  DeviceArray<float4> segment_vectors;  // (b - a, core parameter P')
  DeviceArray<float> segment_axes;      // axis threshold of |r0 x r1|^2, < 0 for a cored segment
  DeviceArray<double> partials;         // per block: two target tiles x 3 components
};

/// Enqueues on `stream` everything one Biot–Savart call does on the device:
/// converts `targets` and `segments` (device copies of the caller's doubles)
/// to the kernel's float layout relative to `frame`, runs the interaction
/// kernel and sums the partial sums of split target tiles, in a fixed order
/// (the result does not depend on timing). `velocities` (device, 3 doubles per
/// target) is overwritten. Counts must be positive.
void enqueue_induced_velocities(const Vec3* targets, int target_count,
                                const VortexSegment* segments, int segment_count,
                                const LocalFrame& frame, VortexCoreModel core,
                                BiotSavartWorkspace& workspace, double* velocities,
                                cudaStream_t stream);

/// The influence-matrix kernel's input for one influence_matrix call, in that
/// call's own local frame (the bounding box of the targets and the rings'
/// corners): targets and normals as float4 (.w unused), and ring j as
/// corners[4 j + s], s = 0..3, with .w the core parameter of side s (corner s
/// -> corner s + 1). Host side, for influence_matrix.cu and
/// influence_system.cu, so that both give the same entries to the bit.
struct FramedInfluenceInput {
  std::vector<float4> targets;
  std::vector<float4> normals;
  std::vector<float4> corners;
};
/// `normals` has one entry per target; targets and rings are not both empty.
FramedInfluenceInput framed_influence_input(std::span<const Vec3> targets,
                                            std::span<const Vec3> normals,
                                            std::span<const VortexRing> rings,
                                            VortexCoreModel core);
/// Enqueues on `stream` the influence-matrix kernel: `matrix` (device,
/// row-major target_count x ring_count) is overwritten. Counts must be positive.
void enqueue_influence_matrix(const float4* targets, const float4* normals, int target_count,
                              const float4* corners, int ring_count, VortexCoreModel core,
                              double* matrix, cudaStream_t stream);

/// A cuSOLVER dense handle, created on first use, destroyed with the object.
class CusolverHandle {
 public:
  CusolverHandle() = default;
  CusolverHandle(const CusolverHandle&) = delete;
  CusolverHandle& operator=(const CusolverHandle&) = delete;
  ~CusolverHandle() {
    if (handle_ != nullptr) {
      cusolverDnDestroy(handle_);  // A destructor cannot throw.
    }
  }
  /// The handle; throws std::runtime_error when cuSOLVER cannot start.
  cusolverDnHandle_t get();

 private:
  cusolverDnHandle_t handle_ = nullptr;
};

class CudaBackend final : public Backend {
 public:
  /// Uses the current CUDA device; throws std::runtime_error when it cannot be
  /// queried. `host` runs the acoustic observers that follow host-side trajectories.
  explicit CudaBackend(std::unique_ptr<Backend> host);
  BackendKind kind() const override { return BackendKind::cuda; }
  std::string description() const override { return description_; }
  void induced_velocities(std::span<const Vec3> targets, std::span<const VortexSegment> segments,
                          VortexCoreModel core, std::span<Vec3> velocities) const override;
  void influence_matrix(std::span<const Vec3> targets, std::span<const Vec3> normals,
                        std::span<const VortexRing> rings, VortexCoreModel core,
                        std::span<double> matrix) const override;
  /// Assembled, factorised (cuSOLVER getrf, partial pivoting) and solved on
  /// the device; only the solution and the residual come back.
  double solve_influence_system(const InfluenceSystem& system,
                                std::span<double> solution) const override;
  /// Fixed and constant-velocity observers on the device (source_time_dominant.cu);
  /// observers on trajectories on the host back-end.
  F1aFailure compact_f1a_pressures(
      const F1aProblem<acoustics::CompactSourceState>& problem) const override;
  F1aFailure panel_f1a_pressures(
      const F1aProblem<acoustics::PanelSourceState>& problem) const override;

 private:
  template <class State>
  F1aFailure device_f1a_pressures(const F1aProblem<State>& problem) const;

  int device_ = 0;
  std::string description_;
  // Device and page-locked host buffers reused between calls (allocation
  // costs more than the kernel for small calls); the mutex keeps concurrent
  // calls apart.
  struct InducedVelocityBuffers {
    PinnedArray<Vec3> staged_targets;
    PinnedArray<VortexSegment> staged_segments;
    PinnedArray<Vec3> staged_velocities;
    DeviceArray<Vec3> targets;
    DeviceArray<VortexSegment> segments;
    DeviceArray<double> velocities;
    BiotSavartWorkspace workspace;
  };
  // The series and outputs of one batch of observers (source_time_dominant.cu).
  struct AcousticBuffers {
    DeviceArray<double> times;
    DeviceArray<double> thickness;
    DeviceArray<double> loading;
    DeviceArray<unsigned long long> failure;
    DeviceArray<std::size_t> chunk_offsets;
    DeviceArray<std::size_t> output_offsets;
    // Two output slots: one batch is interpolated into one while the other is copied out.
    DeviceArray<double> thickness_out[2];
    DeviceArray<double> loading_out[2];
  };
  // The dense system of solve_influence_system (influence_system.cu). The
  // bound and the Kutta rings are in the frames of their own influence_matrix
  // calls, so the targets are there twice.
  struct InfluenceSystemBuffers {
    DeviceArray<float4> targets;
    DeviceArray<float4> normals;
    DeviceArray<float4> corners;
    DeviceArray<float4> kutta_targets;
    DeviceArray<float4> kutta_normals;
    DeviceArray<float4> kutta_corners;
    DeviceArray<unsigned long long> kutta_columns;
    DeviceArray<double> kutta_matrix;  // targets x Kutta rings
    DeviceArray<double> matrix;        // A, overwritten by its LU factors
    DeviceArray<double> matrix_copy;   // A, for the residual
    DeviceArray<double> right_hand_side;
    DeviceArray<double> solution;
    DeviceArray<double> residual;
    DeviceArray<double> workspace;
    DeviceArray<int> pivots;
    DeviceArray<int> getrf_info;
    DeviceArray<int> getrs_info;
    CusolverHandle solver;
  };
  mutable std::mutex buffers_mutex_;
  mutable InducedVelocityBuffers buffers_;
  mutable InfluenceSystemBuffers system_buffers_;
  mutable AcousticBuffers acoustic_buffers_;
  // Runs what the device does not: observers on host-side trajectories.
  std::unique_ptr<Backend> host_;
};

}  // namespace rotornoise::backends::cuda
