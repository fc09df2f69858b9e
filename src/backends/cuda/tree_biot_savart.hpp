#pragma once
// The cuda tree code for the Biot–Savart sum (tree_biot_savart.cu): the cpu
// tree code's expansion and acceptance test (backends/tree_biot_savart.hpp,
// docs/theory.md "Tree code") built and walked on the GPU. Plain C++ (no CUDA
// headers), so that host-only code (benchmarks) can use it.
//
// The tree is built on the device for every call: the segments are sorted by
// the Morton key of their midpoints, cut into leaves of 32 consecutive
// segments (one per lane of a warp), and 8 consecutive cells of a level make
// one cell of the next; a leaf's centre and second-order moments are summed
// from its segments, a cell's above from its children's (moved to its centre),
// and every radius from the segments. The targets, sorted the same way, are
// walked in groups of 32 (one warp): a cell is taken from its expansion when
// the group's bounding box is far enough for every target in it, so one warp
// takes one path through the tree without divergence. Calls of few targets
// split the sources among several warps per group as well.
#include <memory>
#include <span>

#include "rotornoise/backends/tree_biot_savart.hpp"
#include "rotornoise/backends/vortex_types.hpp"

namespace rotornoise::backends::cuda {

class TreeBiotSavart {
 public:
  /// Throws std::invalid_argument for options outside their ranges (as the
  /// cpu tree code; leaf_size is ignored: leaves hold 32 segments), and
  /// std::runtime_error when no CUDA device can be used.
  explicit TreeBiotSavart(const TreeCodeOptions& options);
  ~TreeBiotSavart();
  TreeBiotSavart(const TreeBiotSavart&) = delete;
  TreeBiotSavart& operator=(const TreeBiotSavart&) = delete;

  /// The contract of Backend::induced_velocities, on the device that was
  /// current at construction. Returns the work done: target–segment pairs
  /// summed directly (a leaf is summed whole, so its segments that induce
  /// nothing count too, unlike the cpu tree code's count) and target–cell
  /// expansions. Device buffers are kept between calls; not thread-safe
  /// (the caller serialises calls).
  TreeCodeCounts induced_velocities(std::span<const Vec3> targets,
                                    std::span<const VortexSegment> segments, VortexCoreModel core,
                                    std::span<Vec3> velocities);

  const TreeCodeOptions& options() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rotornoise::backends::cuda
