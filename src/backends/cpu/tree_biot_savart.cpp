// Barnes–Hut tree code for the Biot–Savart sum (Barnes & Hut 1986; the
// vortex form of Lindsay & Krasny 2001): an octree of the segments by
// midpoint, a second-order multipole expansion per cell (segment_multipole.hpp)
// and, per target, a depth-first walk that takes a cell's expansion when the
// cell is far enough and sums a leaf's segments with the cpu back-end's exact
// kernel otherwise. OpenMP over targets, which are visited in Morton order so
// that neighbouring iterations walk the same cells.
#include "rotornoise/backends/tree_biot_savart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include "../morton_key.hpp"
#include "../segment_multipole.hpp"
#include "../tree_code_options.hpp"
#include "backend.hpp"
#include "point_octree.hpp"

namespace rotornoise::backends {
namespace {

using cpu::OctreeCell;
using cpu::PointOctree;
using cpu::SegmentArrays;
using cpu::SegmentMultipole;

/// Cells of fewer segments are summed directly even when far enough: one
/// second-order expansion costs about as much as two direct interactions
/// (some 90 flops, one square root and one division against some 40 flops,
/// two roots and a division), and the direct sum is exact.
constexpr std::uint32_t kMinExpansionSegments = 3;

struct TreeCell {
  OctreeCell range;
  /// (rho / theta)^2: the expansion is taken when |x - c|^2 exceeds this;
  /// +infinity for theta = 0.
  double acceptance_distance_squared = 0.0;
  SegmentMultipole expansion;
};

}  // namespace

struct TreeBiotSavart::Impl {
  VortexCoreModel core;
  TreeCodeOptions options;
  SegmentArrays segments{0};  ///< in tree order
  std::vector<TreeCell> cells;
  Vec3 box_centre;
  double box_half_side = 0.0;

  Impl(std::span<const VortexSegment> input, VortexCoreModel core_model,
       const TreeCodeOptions& tree_options);

  template <VortexCoreModel Core, int Order>
  Vec3 velocity_at(const Vec3& target, std::size_t& direct, std::size_t& expansions) const;

  template <VortexCoreModel Core, int Order>
  void evaluate(std::span<const Vec3> targets, std::span<Vec3> velocities,
                TreeCodeCounts& counts) const;
};

TreeBiotSavart::Impl::Impl(std::span<const VortexSegment> input, VortexCoreModel core_model,
                           const TreeCodeOptions& tree_options)
    : core(core_model), options(tree_options) {
  check_opening_angle_and_order(options);
  if (options.leaf_size == 0) {
    throw std::invalid_argument("TreeBiotSavart: leaf_size must be at least 1");
  }
  // Segments the reference kernel maps to zero everywhere stay out of the tree.
  std::vector<VortexSegment> kept;
  kept.reserve(input.size());
  for (const VortexSegment& s : input) {
    if (s.circulation != 0.0 && norm_squared(s.end - s.start) > 0.0) {
      kept.push_back(s);
    }
  }
  std::vector<Vec3> midpoints(kept.size());
  for (std::size_t j = 0; j < kept.size(); ++j) {
    midpoints[j] = (kept[j].start + kept[j].end) * 0.5;
  }
  const PointOctree octree(midpoints, options.leaf_size);
  box_centre = octree.box_centre();
  box_half_side = octree.box_half_side();

  std::vector<VortexSegment> sorted(kept.size());
  segments = SegmentArrays(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    sorted[k] = kept[octree.order()[k]];
    segments.set(k, sorted[k].start, sorted[k].end, sorted[k].circulation, sorted[k].core_radius);
  }

  const std::vector<OctreeCell>& octree_cells = octree.cells();
  cells.resize(octree_cells.size());
  const double theta = options.opening_angle;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    TreeCell& cell = cells[c];
    cell.range = octree_cells[c];
    const std::span<const VortexSegment> members(sorted.data() + cell.range.begin,
                                                 cell.range.size());
    // Expansion centre: the middle of the box around the segments' endpoints.
    Vec3 low = members.front().start;
    Vec3 high = low;
    double largest_core = 0.0;
    for (const VortexSegment& s : members) {
      for (const Vec3& p : {s.start, s.end}) {
        low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
        high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
      }
      largest_core = std::max(largest_core, std::abs(s.core_radius));
    }
    const Vec3 centre = (low + high) * 0.5;
    // rho: every point of every segment (a straight segment's farthest point
    // from c is an endpoint) and of its core tube lies within rho of c. A
    // target beyond rho / theta > rho is then outside every core, where the
    // singular law's expansion applies (docs/theory.md bounds the core error).
    double extent_squared = 0.0;
    for (const VortexSegment& s : members) {
      extent_squared =
          std::max({extent_squared, norm_squared(s.start - centre), norm_squared(s.end - centre)});
    }
    const double rho = std::sqrt(extent_squared) + largest_core;
    cell.acceptance_distance_squared =
        theta > 0.0 ? (rho / theta) * (rho / theta) : std::numeric_limits<double>::infinity();
    cell.expansion = SegmentMultipole(centre);
    for (const VortexSegment& s : members) {
      cell.expansion.add(s);
    }
    cell.expansion.make_second_moment_traceless();
  }
}

template <VortexCoreModel Core, int Order>
Vec3 TreeBiotSavart::Impl::velocity_at(const Vec3& target, std::size_t& direct,
                                       std::size_t& expansions) const {
  // Depth-first walk; every pop leaves at most 7 siblings per level behind.
  std::array<std::uint32_t, 7 * PointOctree::kMaxDepth + 8> stack;
  std::size_t top = 0;
  stack[top++] = 0;
  const SegmentArrays::View s = segments.view();
  double vx = 0.0;
  double vy = 0.0;
  double vz = 0.0;
  while (top > 0) {
    const TreeCell& cell = cells[stack[--top]];
    const Vec3 r = target - cell.expansion.centre;
    if (norm_squared(r) > cell.acceptance_distance_squared &&
        cell.range.size() >= kMinExpansionSegments) {
      const Vec3 v = cell.expansion.velocity<Order>(target);
      vx += v.x;
      vy += v.y;
      vz += v.z;
      ++expansions;
    } else if (cell.range.is_leaf()) {
      double lx = 0.0;
      double ly = 0.0;
      double lz = 0.0;
      RN_OMP(simd reduction(+ : lx, ly, lz))
      for (std::size_t j = cell.range.begin; j < cell.range.end; ++j) {
        const Vec3 v = cpu::detail::segment_velocity<Core>(target.x, target.y, target.z, s, j);
        lx += v.x;
        ly += v.y;
        lz += v.z;
      }
      vx += lx;
      vy += ly;
      vz += lz;
      direct += cell.range.size();
    } else {
      for (std::uint32_t c = 0; c < cell.range.child_count; ++c) {
        stack[top++] = cell.range.first_child + c;
      }
    }
  }
  return {vx, vy, vz};
}

template <VortexCoreModel Core, int Order>
void TreeBiotSavart::Impl::evaluate(std::span<const Vec3> targets, std::span<Vec3> velocities,
                                    TreeCodeCounts& counts) const {
  // Morton order of the targets: consecutive iterations open the same cells.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Vec3 p = targets[i] - box_centre;
    order[i] = {morton_key(p.x, p.y, p.z, box_half_side), static_cast<std::uint32_t>(i)};
  }
  std::sort(order.begin(), order.end());
  std::size_t direct = 0;
  std::size_t expansions = 0;
  // A target costs at least min(n, a few hundred) interactions; below
  // kMinParallelInteractions in all, the OpenMP team costs more than it saves.
  [[maybe_unused]] const bool parallel =
      targets.size() * std::min<std::size_t>(segments.size(), 256) >= cpu::kMinParallelInteractions;
  const auto count = static_cast<std::ptrdiff_t>(targets.size());
  // Dynamic: targets in dense regions open many more cells than others.
  RN_OMP(parallel for schedule(dynamic, 16) reduction(+ : direct, expansions) if (parallel))
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    const std::uint32_t i = order[k].second;
    velocities[i] = velocity_at<Core, Order>(targets[i], direct, expansions);
  }
  counts.direct_interactions = direct;
  counts.expansion_interactions = expansions;
}

TreeBiotSavart::TreeBiotSavart(std::span<const VortexSegment> segments, VortexCoreModel core,
                               const TreeCodeOptions& options)
    : impl_(std::make_unique<Impl>(segments, core, options)) {}

TreeBiotSavart::~TreeBiotSavart() = default;
TreeBiotSavart::TreeBiotSavart(TreeBiotSavart&&) noexcept = default;
TreeBiotSavart& TreeBiotSavart::operator=(TreeBiotSavart&&) noexcept = default;

std::size_t TreeBiotSavart::segment_count() const { return impl_->segments.size(); }
std::size_t TreeBiotSavart::cell_count() const { return impl_->cells.size(); }
const TreeCodeOptions& TreeBiotSavart::options() const { return impl_->options; }

TreeCodeCounts TreeBiotSavart::induced_velocities(std::span<const Vec3> targets,
                                                  std::span<Vec3> velocities) const {
  if (velocities.size() != targets.size()) {
    throw std::invalid_argument("TreeBiotSavart: velocities and targets differ in size");
  }
  TreeCodeCounts counts;
  if (impl_->cells.empty()) {
    std::fill(velocities.begin(), velocities.end(), Vec3{});
    return counts;
  }
  const auto dispatch = [&]<VortexCoreModel Core>() {
    switch (impl_->options.expansion_order) {
      case 0:
        return impl_->evaluate<Core, 0>(targets, velocities, counts);
      case 1:
        return impl_->evaluate<Core, 1>(targets, velocities, counts);
      default:
        return impl_->evaluate<Core, 2>(targets, velocities, counts);
    }
  };
  switch (impl_->core) {
    case VortexCoreModel::vatistas:
      dispatch.operator()<VortexCoreModel::vatistas>();
      return counts;
    case VortexCoreModel::rankine:
      dispatch.operator()<VortexCoreModel::rankine>();
      return counts;
    case VortexCoreModel::lamb_oseen:
      dispatch.operator()<VortexCoreModel::lamb_oseen>();
      return counts;
  }
  throw std::logic_error("unknown vortex core model");
}

TreeCodeCounts tree_induced_velocities(std::span<const Vec3> targets,
                                       std::span<const VortexSegment> segments,
                                       VortexCoreModel core, std::span<Vec3> velocities,
                                       const TreeCodeOptions& options) {
  if (velocities.size() != targets.size()) {
    throw std::invalid_argument("tree_induced_velocities: velocities and targets differ in size");
  }
  return TreeBiotSavart(segments, core, options).induced_velocities(targets, velocities);
}

}  // namespace rotornoise::backends
