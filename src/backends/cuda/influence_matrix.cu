// cuda influence-matrix assembly (Katz & Plotkin section 12.3): one thread per
// matrix entry, consecutive threads on consecutive rings of one row, so that
// the row-major stores coalesce. Precision: see backend.hpp.
#include <algorithm>
#include <vector>

#include "backend.hpp"
#include "rotornoise/core/constants.hpp"

namespace rotornoise::backends::cuda {
namespace {

constexpr int kRingsPerBlock = 32;
constexpr int kTargetsPerBlock = 8;
constexpr int kMaxGridY = 65535;

/// matrix[i * ring_count + j] = (velocity at targets[i] induced by ring j with
/// unit circulation) . normals[i]. Ring j is corners[4 j + s], s = 0..3, with
/// corners[4 j + s].w the core parameter of side s (corner s -> corner s + 1).
template <VortexCoreModel Core>
__global__ void __launch_bounds__(kRingsPerBlock* kTargetsPerBlock)
    influence_matrix_kernel(const float4* __restrict__ targets, const float4* __restrict__ normals,
                            int target_count, const float4* __restrict__ corners, int ring_count,
                            double* __restrict__ matrix) {
  const int j = static_cast<int>(blockIdx.x * kRingsPerBlock + threadIdx.x);
  if (j >= ring_count) {
    return;
  }
  float3 corner[4];
  float parameter[4];
  for (int s = 0; s < 4; ++s) {
    const float4 c = corners[4 * j + s];
    corner[s] = make_float3(c.x, c.y, c.z);
    parameter[s] = c.w;
  }
  float3 r0[4];
  float inv_r0_squared[4];
  for (int s = 0; s < 4; ++s) {
    const float3 a = corner[s];
    const float3 b = corner[(s + 1) % 4];
    r0[s] = make_float3(b.x - a.x, b.y - a.y, b.z - a.z);
    const float r0_squared = r0[s].x * r0[s].x + r0[s].y * r0[s].y + r0[s].z * r0[s].z;
    inv_r0_squared[s] = r0_squared > 0.0f ? __frcp_rn(r0_squared) : 0.0f;
  }
  const float circulation_over_4pi = static_cast<float>(1.0 / (4.0 * pi));
  for (int i = static_cast<int>(blockIdx.y * kTargetsPerBlock + threadIdx.y); i < target_count;
       i += static_cast<int>(gridDim.y * kTargetsPerBlock)) {
    const float4 target = targets[i];
    const float4 normal = normals[i];
    const float3 p = make_float3(target.x, target.y, target.z);
    float3 velocity = make_float3(0.0f, 0.0f, 0.0f);
    for (int s = 0; s < 4; ++s) {
      const float3 v =
          segment_velocity<Core>(p, corner[s], corner[(s + 1) % 4], r0[s], inv_r0_squared[s],
                                 circulation_over_4pi, parameter[s]);
      velocity.x += v.x;
      velocity.y += v.y;
      velocity.z += v.z;
    }
    matrix[static_cast<std::size_t>(i) * ring_count + j] =
        velocity.x * normal.x + velocity.y * normal.y + velocity.z * normal.z;
  }
}

/// Ring j's corners relative to `frame`, the .w of corner s the core parameter of
/// side s (corner s -> corner s + 1).
std::vector<float4> ring_corners(std::span<const VortexRing> rings, VortexCoreModel core,
                                 const LocalFrame& frame) {
  std::vector<float4> corners(4 * rings.size());
  for (std::size_t j = 0; j < rings.size(); ++j) {
    const VortexRing& ring = rings[j];
    for (std::size_t s = 0; s < 4; ++s) {
      const double length = norm(ring.corners[(s + 1) % 4] - ring.corners[s]);
      corners[4 * j + s] =
          frame.point(ring.corners[s], core_parameter(core, ring.core_radius, length, frame));
    }
  }
  return corners;
}

}  // namespace

FramedInfluenceInput framed_influence_input(std::span<const Vec3> targets,
                                            std::span<const Vec3> normals,
                                            std::span<const VortexRing> rings,
                                            VortexCoreModel core) {
  std::vector<Vec3> points(targets.begin(), targets.end());
  for (const VortexRing& ring : rings) {
    points.insert(points.end(), ring.corners.begin(), ring.corners.end());
  }
  const LocalFrame frame = local_frame(points);
  FramedInfluenceInput input;
  input.targets.reserve(targets.size());
  input.normals.reserve(targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i) {
    input.targets.push_back(frame.point(targets[i], 0.0f));
    input.normals.push_back(make_float4(static_cast<float>(normals[i].x),
                                        static_cast<float>(normals[i].y),
                                        static_cast<float>(normals[i].z), 0.0f));
  }
  input.corners = ring_corners(rings, core, frame);
  return input;
}

void enqueue_influence_matrix(const float4* targets, const float4* normals, int target_count,
                              const float4* corners, int ring_count, VortexCoreModel core,
                              double* matrix, cudaStream_t stream) {
  const dim3 block(kRingsPerBlock, kTargetsPerBlock);
  const dim3 grid((ring_count + kRingsPerBlock - 1) / kRingsPerBlock,
                  std::min((target_count + kTargetsPerBlock - 1) / kTargetsPerBlock, kMaxGridY));
  with_core_model(core, [&](auto model) {
    influence_matrix_kernel<decltype(model)::value>
        <<<grid, block, 0, stream>>>(targets, normals, target_count, corners, ring_count, matrix);
    check(cudaGetLastError(), "influence_matrix_kernel launch");
  });
}

void CudaBackend::influence_matrix(std::span<const Vec3> targets, std::span<const Vec3> normals,
                                   std::span<const VortexRing> rings, VortexCoreModel core,
                                   std::span<double> matrix) const {
  if (normals.size() != targets.size() || matrix.size() != targets.size() * rings.size()) {
    throw std::invalid_argument("influence_matrix: inconsistent sizes");
  }
  if (matrix.empty()) {
    return;
  }
  const int target_count = checked_count(targets.size(), "targets");
  const int ring_count = checked_count(rings.size(), "rings");

  const FramedInfluenceInput input = framed_influence_input(targets, normals, rings, core);

  check(cudaSetDevice(device_), "cudaSetDevice");
  const DeviceBuffer<float4> device_targets{std::span<const float4>(input.targets)};
  const DeviceBuffer<float4> device_normals{std::span<const float4>(input.normals)};
  const DeviceBuffer<float4> device_corners{std::span<const float4>(input.corners)};
  const DeviceBuffer<double> device_matrix(matrix.size());
  enqueue_influence_matrix(device_targets.data(), device_normals.data(), target_count,
                           device_corners.data(), ring_count, core, device_matrix.data(), nullptr);
  check(
      cudaMemcpy(matrix.data(), device_matrix.data(), matrix.size_bytes(), cudaMemcpyDeviceToHost),
      "cudaMemcpy of the matrix (or the kernel before it)");
}

}  // namespace rotornoise::backends::cuda
