#pragma once
// Constructors of the concrete back-ends, each defined in its own folder.
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "rotornoise/backends/backend.hpp"
#include "rotornoise/backends/tree_biot_savart.hpp"

namespace rotornoise::backends {

/// A Biot–Savart sum with the contract of Backend::induced_velocities.
using BiotSavartSum =
    std::function<void(std::span<const Vec3> targets, std::span<const VortexSegment> segments,
                       VortexCoreModel core, std::span<Vec3> velocities)>;

std::unique_ptr<Backend> make_reference_backend();
#if defined(ROTORNOISE_HAVE_CPU_BACKEND)
std::unique_ptr<Backend> make_cpu_backend();
#endif
#if defined(ROTORNOISE_HAVE_CUDA_BACKEND)
/// `host` runs the work the device does not (acoustic observers on trajectories).
std::unique_ptr<Backend> make_cuda_backend(std::unique_ptr<Backend> host);
/// Empty when a usable CUDA device is present, else the reason there is none.
std::string cuda_device_unavailable_reason();
/// CUDA devices present (0 when the runtime finds none).
int cuda_visible_device_count();
/// Whether the cuda back-end was built with NCCL.
bool cuda_built_with_nccl();
/// multi_gpu_backend.hpp's back-end on GPUs 0 .. gpus - 1 (checked by the
/// caller); `host` as for make_cuda_backend.
std::unique_ptr<Backend> make_cuda_multi_gpu_backend(int gpus, std::unique_ptr<Backend> host);
/// The GPU tree code's sum (cuda/tree_biot_savart.hpp) on the current device,
/// for tree_code_backend.hpp's back-end; throws std::invalid_argument for bad options.
BiotSavartSum make_cuda_tree_sum(const TreeCodeOptions& options);
#endif

}  // namespace rotornoise::backends
