#pragma once
/// A back-end whose large Biot–Savart sums use a tree code and whose small
/// ones, influence matrices and F1A kernels are those of the back-end it
/// wraps: "direct sum where it wins, a tree code where it wins" (issue 6).
/// On a cuda back-end the tree code is the GPU's (src/backends/cuda/
/// tree_biot_savart.hpp), on any other the cpu's (tree_biot_savart.hpp). The
/// crossover is in segments per call, measured per back-end
/// (docs/performance.md, "Tree code"): calls with fewer than
/// tree_min_segments segments stay direct.
#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>

#include "rotornoise/backends/backend.hpp"
#include "rotornoise/backends/tree_biot_savart.hpp"

namespace rotornoise::backends {

/// How the solver sums Biot–Savart ([solver] biot_savart in case files).
enum class BiotSavartSummation { direct, tree };

struct BiotSavartSettings {
  BiotSavartSummation summation = BiotSavartSummation::direct;
  TreeCodeOptions tree;  ///< used with BiotSavartSummation::tree
  /// Fewer segments in a call: the direct sum. Unset: the back-end's measured
  /// crossover (tree_min_segments).
  std::optional<std::size_t> min_segments;
};

/// settings.min_segments, else the crossover measured for `kind`: 300 on the
/// cpu (2 cores: the tree code at theta = 0.5 matched the direct sum at 100
/// segments and was 1.5 times faster at 300); 20 000 on cuda (an H100: the cuda
/// tree code at theta = 0.5 was 1.7 times slower than the direct sum at 1e4 x 1e4
/// and 1.2 times faster at 3e4 x 3e4; docs/performance.md, 2026-12-14).
std::size_t tree_min_segments(const BiotSavartSettings& settings, BackendKind kind);

std::string_view to_string(BiotSavartSummation summation);

/// `direct` itself for BiotSavartSummation::direct; otherwise a back-end that
/// sends calls with at least tree_min_segments(settings, direct->kind())
/// segments to the tree code of direct's kind (the GPU's for cuda: on the
/// current device, so not spread over the GPUs of a multi-GPU back-end) and
/// everything else to `direct`.
std::unique_ptr<Backend> with_biot_savart_summation(std::unique_ptr<Backend> direct,
                                                    const BiotSavartSettings& settings);

}  // namespace rotornoise::backends
