#include "rotornoise/backends/tree_code_backend.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "factories.hpp"
#include "forwarding_backend.hpp"

namespace rotornoise::backends {
namespace {

/// The crossovers of tree_min_segments (docs/performance.md, "Tree code").
constexpr std::size_t kCpuTreeMinSegments = 300;
constexpr std::size_t kCudaTreeMinSegments = 20000;

class TreeCodeBackend final : public ForwardingBackend {
 public:
  TreeCodeBackend(std::unique_ptr<Backend> direct, const TreeCodeOptions& options,
                  std::size_t min_segments)
      : ForwardingBackend(std::move(direct)), options_(options), min_segments_(min_segments) {
    // Builds nothing, but refuses bad options now rather than at the first large call.
    const TreeBiotSavart check({}, VortexCoreModel::vatistas, options_);
  }
  std::string description() const override {
    char text[96];
    std::snprintf(text, sizeof text,
                  "; Biot-Savart of %zu or more segments: cpu tree code, theta %g", min_segments_,
                  options_.opening_angle);
    return wrapped().description() + text;
  }
  void induced_velocities(std::span<const Vec3> targets, std::span<const VortexSegment> segments,
                          VortexCoreModel core, std::span<Vec3> velocities) const override {
    if (segments.size() < min_segments_) {
      wrapped().induced_velocities(targets, segments, core, velocities);
      return;
    }
    tree_induced_velocities(targets, segments, core, velocities, options_);
  }

 private:
  TreeCodeOptions options_;
  std::size_t min_segments_;
};

}  // namespace

std::string_view to_string(BiotSavartSummation summation) {
  switch (summation) {
    case BiotSavartSummation::direct:
      return "direct";
    case BiotSavartSummation::tree:
      return "tree";
  }
  throw std::logic_error("unknown Biot-Savart summation");
}

std::size_t tree_min_segments(const BiotSavartSettings& settings, BackendKind kind) {
  if (settings.min_segments) {
    return *settings.min_segments;
  }
  return kind == BackendKind::cuda ? kCudaTreeMinSegments : kCpuTreeMinSegments;
}

std::unique_ptr<Backend> with_biot_savart_summation(std::unique_ptr<Backend> direct,
                                                    const BiotSavartSettings& settings) {
  if (settings.summation == BiotSavartSummation::direct) {
    return direct;
  }
  const std::size_t min_segments = tree_min_segments(settings, direct->kind());
#if defined(ROTORNOISE_HAVE_CUDA_BACKEND)
  if (direct->kind() == BackendKind::cuda) {
    return make_cuda_tree_code_backend(std::move(direct), settings.tree, min_segments);
  }
#endif
  return std::make_unique<TreeCodeBackend>(std::move(direct), settings.tree, min_segments);
}

}  // namespace rotornoise::backends
