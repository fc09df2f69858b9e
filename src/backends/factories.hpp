#pragma once
// Constructors of the concrete back-ends, each defined in its own folder.
#include <memory>
#include <string>

#include "rotornoise/backends/backend.hpp"
#include "rotornoise/backends/tree_biot_savart.hpp"

namespace rotornoise::backends {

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
/// tree_code_backend.hpp's back-end with the GPU tree code (cuda/tree_biot_savart.hpp)
/// on the current device for sums of at least `min_segments` segments.
std::unique_ptr<Backend> make_cuda_tree_code_backend(std::unique_ptr<Backend> direct,
                                                     const TreeCodeOptions& options,
                                                     std::size_t min_segments);
#endif

}  // namespace rotornoise::backends
