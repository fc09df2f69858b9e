#include "rotornoise/backends/tree_code_backend.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "factories.hpp"
#include "forwarding_backend.hpp"

namespace rotornoise::backends {
namespace {

/// The crossovers of tree_min_segments (docs/performance.md: "Tree code" for
/// the cpu, 2026-12-14 for cuda).
constexpr std::size_t kCpuTreeMinSegments = 300;
constexpr std::size_t kCudaTreeMinSegments = 20000;

/// Sums of at least `min_segments` segments go to `tree_sum` (named `tree_name`
/// in the description), the others and every other kernel to the wrapped back-end.
class TreeCodeBackend final : public ForwardingBackend {
 public:
  TreeCodeBackend(std::unique_ptr<Backend> direct, BiotSavartSum tree_sum, const char* tree_name,
                  double opening_angle, std::size_t min_segments)
      : ForwardingBackend(std::move(direct)),
        tree_sum_(std::move(tree_sum)),
        tree_name_(tree_name),
        opening_angle_(opening_angle),
        min_segments_(min_segments) {}
  std::string description() const override {
    char text[96];
    std::snprintf(text, sizeof text, "; Biot-Savart of %zu or more segments: %s, theta %g",
                  min_segments_, tree_name_, opening_angle_);
    return wrapped().description() + text;
  }
  void induced_velocities(std::span<const Vec3> targets, std::span<const VortexSegment> segments,
                          VortexCoreModel core, std::span<Vec3> velocities) const override {
    if (segments.size() < min_segments_) {
      wrapped().induced_velocities(targets, segments, core, velocities);
      return;
    }
    tree_sum_(targets, segments, core, velocities);
  }

 private:
  BiotSavartSum tree_sum_;
  const char* tree_name_;
  double opening_angle_;
  std::size_t min_segments_;
};

/// The cpu tree code's sum, one tree built per call.
BiotSavartSum cpu_tree_sum(const TreeCodeOptions& options) {
  // Builds nothing, but refuses bad options now rather than at the first large call.
  const TreeBiotSavart check({}, VortexCoreModel::vatistas, options);
  return [options](std::span<const Vec3> targets, std::span<const VortexSegment> segments,
                   VortexCoreModel core, std::span<Vec3> velocities) {
    tree_induced_velocities(targets, segments, core, velocities, options);
  };
}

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
    return std::make_unique<TreeCodeBackend>(std::move(direct), make_cuda_tree_sum(settings.tree),
                                             "cuda tree code", settings.tree.opening_angle,
                                             min_segments);
  }
#endif
  return std::make_unique<TreeCodeBackend>(std::move(direct), cpu_tree_sum(settings.tree),
                                           "cpu tree code", settings.tree.opening_angle,
                                           min_segments);
}

}  // namespace rotornoise::backends
