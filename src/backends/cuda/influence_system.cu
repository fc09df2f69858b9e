// cuda influence-system solve (Katz & Plotkin §13.12): the matrix assembled
// on the device by the influence-matrix kernel, the Kutta condition's buffer
// rings added to their trailing-edge columns, an LU with partial pivoting by
// cuSOLVER (getrf, Golub & Van Loan §3.4.4) and the two triangular solves
// (getrs). The matrix never leaves the device: only the right-hand side goes
// in, and the solution and the residual come back. Precision: the entries
// are those of influence_matrix (float interactions, backend.hpp); the
// factorisation, the solve and the residual are in double.
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

#include "backend.hpp"

namespace rotornoise::backends::cuda {
namespace {

constexpr int kThreadsPerBlock = 256;
constexpr int kWarpSize = 32;

void check_cusolver(cusolverStatus_t status, const char* what) {
  if (status != CUSOLVER_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cuda back-end: ") + what + ": cuSOLVER status " +
                             std::to_string(static_cast<int>(status)));
  }
}

/// matrix[i * n + columns[k]] += kutta_influence[i * kutta_count + k]: the buffer ring
/// k's influence on its trailing-edge column. Atomic, as two Kutta rings may
/// share a column; the order of the additions then varies, by round-off only.
__global__ void add_kutta_columns_kernel(const double* __restrict__ kutta_influence,
                                         int kutta_count,
                                         const unsigned long long* __restrict__ columns, int n,
                                         double* __restrict__ matrix) {
  const long long entry = static_cast<long long>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (entry >= static_cast<long long>(n) * kutta_count) {
    return;
  }
  const long long i = entry / kutta_count;
  const long long k = entry % kutta_count;
  atomicAdd(&matrix[i * n + static_cast<long long>(columns[k])], kutta_influence[entry]);
}

/// residual[i] = b[i] - sum_j A[i][j] x[j], A row-major n x n: one warp per
/// row, so that the row is read in coalesced runs; double throughout.
__global__ void residual_kernel(const double* __restrict__ matrix, const double* __restrict__ x,
                                const double* __restrict__ b, int n,
                                double* __restrict__ residual) {
  const long long warp =
      (static_cast<long long>(blockIdx.x) * blockDim.x + threadIdx.x) / kWarpSize;
  const int lane = static_cast<int>(threadIdx.x % kWarpSize);
  if (warp >= n) {
    return;
  }
  const double* row = matrix + warp * n;
  double sum = 0.0;
  for (int j = lane; j < n; j += kWarpSize) {
    sum += row[j] * x[j];
  }
  for (int offset = kWarpSize / 2; offset > 0; offset /= 2) {
    sum += __shfl_down_sync(0xffffffffu, sum, offset);
  }
  if (lane == 0) {
    residual[warp] = b[warp] - sum;
  }
}

int blocks_for(long long threads) {
  return static_cast<int>((threads + kThreadsPerBlock - 1) / kThreadsPerBlock);
}

}  // namespace

cusolverDnHandle_t CusolverHandle::get() {
  if (handle_ == nullptr) {
    check_cusolver(cusolverDnCreate(&handle_), "cusolverDnCreate");
  }
  return handle_;
}

double CudaBackend::solve_influence_system(const InfluenceSystem& system,
                                           std::span<double> solution) const {
  check_influence_system(system, solution.size());
  if (system.targets.empty()) {
    return 0.0;
  }
  const int n = checked_count(system.targets.size(), "unknowns");
  const int kutta_count = checked_count(system.kutta_rings.size(), "Kutta rings");
  const auto entries = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  // The bound rings' block and the Kutta rings' columns as two
  // influence_matrix calls would compute them, each in its own frame.
  const FramedInfluenceInput bound =
      framed_influence_input(system.targets, system.normals, system.rings, system.core);
  const FramedInfluenceInput kutta =
      framed_influence_input(system.targets, system.normals, system.kutta_rings, system.core);
  const std::vector<unsigned long long> kutta_columns(system.kutta_columns.begin(),
                                                      system.kutta_columns.end());

  const std::lock_guard<std::mutex> lock(buffers_mutex_);
  InfluenceSystemBuffers& buffers = system_buffers_;
  check(cudaSetDevice(device_), "cudaSetDevice");
  const cudaStream_t stream = nullptr;  // the legacy default stream: calls stay in order
  // Copies from pageable memory are staged before cudaMemcpyAsync returns,
  // so the host vectors may go before the kernels run.
  const auto upload = [&]<typename T>(DeviceArray<T>& device, std::span<const T> host) {
    auto* data = device.reserve(host.size());
    check(cudaMemcpyAsync(data, host.data(), host.size_bytes(), cudaMemcpyHostToDevice, stream),
          "cudaMemcpy to the device");
    return data;
  };
  double* matrix = buffers.matrix.reserve(entries);
  enqueue_influence_matrix(upload(buffers.targets, std::span<const float4>(bound.targets)),
                           upload(buffers.normals, std::span<const float4>(bound.normals)), n,
                           upload(buffers.corners, std::span<const float4>(bound.corners)), n,
                           system.core, matrix, stream);
  if (kutta_count > 0) {
    double* kutta_influence =
        buffers.kutta_matrix.reserve(static_cast<std::size_t>(n) * kutta_count);
    enqueue_influence_matrix(upload(buffers.kutta_targets, std::span<const float4>(kutta.targets)),
                             upload(buffers.kutta_normals, std::span<const float4>(kutta.normals)),
                             n,
                             upload(buffers.kutta_corners, std::span<const float4>(kutta.corners)),
                             kutta_count, system.core, kutta_influence, stream);
    add_kutta_columns_kernel<<<blocks_for(static_cast<long long>(n) * kutta_count),
                               kThreadsPerBlock, 0, stream>>>(
        kutta_influence, kutta_count,
        upload(buffers.kutta_columns, std::span<const unsigned long long>(kutta_columns)), n,
        matrix);
    check(cudaGetLastError(), "add_kutta_columns_kernel launch");
  }
  double* matrix_copy = buffers.matrix_copy.reserve(entries);
  check(cudaMemcpyAsync(matrix_copy, matrix, entries * sizeof(double), cudaMemcpyDeviceToDevice,
                        stream),
        "cudaMemcpy of the matrix on the device");
  const double* device_b = upload(buffers.right_hand_side, system.right_hand_side);

  // cuSOLVER is column-major: the row-major A is, read so, A^T. getrf
  // factorises A^T = P L U (partial pivoting of A^T's rows, A's columns: as
  // backward stable) and getrs with CUBLAS_OP_T solves (A^T)^T x = b.
  const cusolverDnHandle_t handle = buffers.solver.get();
  check_cusolver(cusolverDnSetStream(handle, stream), "cusolverDnSetStream");
  int workspace_size = 0;  // in doubles
  check_cusolver(cusolverDnDgetrf_bufferSize(handle, n, n, matrix, n, &workspace_size),
                 "cusolverDnDgetrf_bufferSize");
  double* workspace = buffers.workspace.reserve(static_cast<std::size_t>(workspace_size) + 1);
  int* pivots = buffers.pivots.reserve(static_cast<std::size_t>(n));
  int* getrf_info = buffers.getrf_info.reserve(1);
  int* getrs_info = buffers.getrs_info.reserve(1);
  check_cusolver(cusolverDnDgetrf(handle, n, n, matrix, n, workspace, pivots, getrf_info),
                 "cusolverDnDgetrf");
  double* x = buffers.solution.reserve(static_cast<std::size_t>(n));
  check(cudaMemcpyAsync(x, device_b, static_cast<std::size_t>(n) * sizeof(double),
                        cudaMemcpyDeviceToDevice, stream),
        "cudaMemcpy of the right-hand side on the device");
  check_cusolver(cusolverDnDgetrs(handle, CUBLAS_OP_T, n, 1, matrix, n, pivots, x, n, getrs_info),
                 "cusolverDnDgetrs");
  double* residual = buffers.residual.reserve(static_cast<std::size_t>(n));
  residual_kernel<<<blocks_for(static_cast<long long>(n) * kWarpSize), kThreadsPerBlock, 0,
                    stream>>>(matrix_copy, x, device_b, n, residual);
  check(cudaGetLastError(), "residual_kernel launch");

  // Copies to pageable memory return when done; the synchronisation below
  // also reports any failure of the kernels before them.
  int host_getrf_info = 0;
  int host_getrs_info = 0;
  check(cudaMemcpyAsync(&host_getrf_info, getrf_info, sizeof(int), cudaMemcpyDeviceToHost, stream),
        "cudaMemcpy of getrf's info");
  check(cudaMemcpyAsync(&host_getrs_info, getrs_info, sizeof(int), cudaMemcpyDeviceToHost, stream),
        "cudaMemcpy of getrs's info");
  std::vector<double> host_residual(static_cast<std::size_t>(n));
  check(cudaMemcpyAsync(solution.data(), x, solution.size_bytes(), cudaMemcpyDeviceToHost, stream),
        "cudaMemcpy of the solution");
  check(cudaMemcpyAsync(host_residual.data(), residual, host_residual.size() * sizeof(double),
                        cudaMemcpyDeviceToHost, stream),
        "cudaMemcpy of the residual");
  check(cudaStreamSynchronize(stream), "the influence-system kernels");
  if (host_getrf_info < 0 || host_getrs_info < 0) {
    throw std::logic_error("cuda back-end: cuSOLVER refused argument " +
                           std::to_string(-std::min(host_getrf_info, host_getrs_info)));
  }
  if (host_getrf_info > 0) {  // U(info, info) is exactly zero
    std::fill(solution.begin(), solution.end(), std::numeric_limits<double>::quiet_NaN());
    return std::numeric_limits<double>::quiet_NaN();
  }
  double residual_squared = 0.0;
  double b_squared = 0.0;
  for (std::size_t i = 0; i < host_residual.size(); ++i) {
    residual_squared += host_residual[i] * host_residual[i];
    b_squared += system.right_hand_side[i] * system.right_hand_side[i];
  }
  return b_squared > 0.0 ? std::sqrt(residual_squared / b_squared) : 0.0;
}

}  // namespace rotornoise::backends::cuda
