// The Barnes–Hut tree codes against the direct sums of their back-ends on a
// wake-like geometry, N targets x N segments: where each tree code starts to
// win (the crossover N) and what it costs in accuracy. The cpu tree code
// (backends/tree_biot_savart.hpp) against the cpu direct sum; with the cuda
// back-end built, the cuda tree code (backends/cuda/tree_biot_savart.hpp)
// against the cuda direct sum (benchmarks named cuda_*).
//
// Geometry: the edges of a ring-lattice wake of a two-bladed rotor (radius
// 1 m), four revolutions of a contracting, descending helical sheet, each edge
// with its net circulation (closed loops, as aero/lattice_segments.hpp reduces
// a wake), Vatistas cores of 0.02 m growing with age; refined in both
// directions as N grows. Targets are the segment midpoints, as the loads stage
// of the solver uses.
//
// The cuda benchmarks also take T targets (every N / T-th midpoint) on the N
// segments: the solver's calls of few targets on a large wake.
//
// Counters: `interactions_per_second` is targets x segments / wall time for both, so the
// tree code's figure is the direct-sum-equivalent rate; `max_rel_error` and
// `rms_rel_error` are against the cpu direct sum (max |u - v| / max |v| and
// sqrt(sum |u - v|^2 / sum |v|^2)) at every max(1, N / 2000)-th target;
// `direct_per_target` and `cells_per_target` count the tree code's work, and
// `build_s` is the time of building the tree alone (part of each iteration).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "rotornoise/backends/backend.hpp"
#include "rotornoise/backends/tree_biot_savart.hpp"
#include "rotornoise/core/constants.hpp"

#if defined(ROTORNOISE_HAVE_CUDA_BACKEND)
#include "backends/cuda/tree_biot_savart.hpp"
#endif

namespace {

using rotornoise::pi;
using rotornoise::Vec3;
using namespace rotornoise::backends;

struct Inputs {
  std::vector<Vec3> targets;
  std::vector<VortexSegment> segments;
};

Inputs helical_wake(std::size_t count) {
  // About 2 blades x rows x 2 stations segments with rows = 8 stations.
  const int stations =
      static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count) / 32.0))) + 1;
  const int rows = 8 * stations;
  const double step = 4.0 * 2.0 * pi / rows;
  const auto node = [&](int blade, int row, int station) {
    const double age = row * step;
    const double span = 0.2 + 0.8 * station / (stations - 1.0);
    const double radius = span * (0.78 + 0.22 * std::exp(-age / pi));
    const double azimuth = pi * blade - age;
    return Vec3{radius * std::cos(azimuth), radius * std::sin(azimuth), -0.15 * age / (2.0 * pi)};
  };
  const auto ring = [&](int row, int station) {
    const double span = 0.2 + 0.8 * (station + 0.5) / (stations - 1.0);
    return span * span * std::sqrt(std::max(0.0, 1.0 - span * span)) *
           (1.0 + 0.2 * std::sin(row * step * 2.0));
  };
  Inputs inputs;
  for (int blade = 0; blade < 2; ++blade) {
    for (int row = 0; row <= rows; ++row) {
      const double core = std::sqrt(0.02 * 0.02 + 1e-4 * row * step);
      for (int station = 0; station < stations; ++station) {
        const double inboard = station > 0 && row < rows ? ring(row, station - 1) : 0.0;
        const double outboard = station < stations - 1 && row < rows ? ring(row, station) : 0.0;
        if (row < rows) {
          inputs.segments.push_back(
              {node(blade, row, station), node(blade, row + 1, station), outboard - inboard, core});
        }
        if (station < stations - 1) {
          const double before = row > 0 ? ring(row - 1, station) : 0.0;
          const double after = row < rows ? ring(row, station) : 0.0;
          inputs.segments.push_back(
              {node(blade, row, station + 1), node(blade, row, station), after - before, core});
        }
      }
    }
  }
  // Exactly `count`: interleave the blades' segments, then cut the oldest rows.
  std::vector<VortexSegment> interleaved;
  const std::size_t per_blade = inputs.segments.size() / 2;
  for (std::size_t j = 0; j < per_blade; ++j) {
    interleaved.push_back(inputs.segments[j]);
    interleaved.push_back(inputs.segments[per_blade + j]);
  }
  interleaved.resize(std::min(count, interleaved.size()));
  inputs.segments = interleaved;
  for (const VortexSegment& s : inputs.segments) {
    inputs.targets.push_back((s.start + s.end) * 0.5);
  }
  return inputs;
}

/// Every `targets.size() / count`-th target of `inputs` (evenly spaced along
/// the wake), for the calls of few targets on many segments that the solver
/// makes (the right-hand side and the loads).
Inputs with_targets(Inputs inputs, std::size_t count) {
  std::vector<Vec3> targets;
  const std::size_t stride = std::max<std::size_t>(1, inputs.targets.size() / count);
  for (std::size_t i = 0; i < inputs.targets.size() && targets.size() < count; i += stride) {
    targets.push_back(inputs.targets[i]);
  }
  inputs.targets = targets;
  return inputs;
}

void set_rate_counter(benchmark::State& state, const Inputs& inputs) {
  const double interactions =
      static_cast<double>(inputs.targets.size()) * static_cast<double>(inputs.segments.size());
  state.counters["interactions_per_second"] =
      benchmark::Counter(interactions, benchmark::Counter::kIsIterationInvariantRate);
}

/// Accuracy on evenly spaced targets against the cpu direct sum, and the
/// tree code's work per target.
void set_accuracy_counters(benchmark::State& state, const Inputs& inputs,
                           const std::vector<Vec3>& velocities, const TreeCodeCounts& counts) {
  const std::size_t count = inputs.targets.size();
  const std::size_t stride = std::max<std::size_t>(1, count / 2000);
  std::vector<Vec3> sample;
  std::vector<Vec3> approximate;
  for (std::size_t i = 0; i < count; i += stride) {
    sample.push_back(inputs.targets[i]);
    approximate.push_back(velocities[i]);
  }
  std::vector<Vec3> exact(sample.size());
  make_backend(BackendKind::cpu)
      ->induced_velocities(sample, inputs.segments, VortexCoreModel::vatistas, exact);
  double largest_error = 0.0;
  double largest = 0.0;
  double error_squares = 0.0;
  double squares = 0.0;
  for (std::size_t i = 0; i < sample.size(); ++i) {
    const double e = norm(approximate[i] - exact[i]);
    largest_error = std::max(largest_error, e);
    largest = std::max(largest, norm(exact[i]));
    error_squares += e * e;
    squares += norm_squared(exact[i]);
  }
  state.counters["max_rel_error"] = largest_error / largest;
  state.counters["rms_rel_error"] = std::sqrt(error_squares / squares);
  state.counters["direct_per_target"] =
      static_cast<double>(counts.direct_interactions) / static_cast<double>(count);
  state.counters["cells_per_target"] =
      static_cast<double>(counts.expansion_interactions) / static_cast<double>(count);
}

/// One back-end's direct sum of `inputs`, every call a whole
/// Backend::induced_velocities (for cuda: copies to the device and back included).
void time_direct_sum(benchmark::State& state, BackendKind kind, const Inputs& inputs) {
  const std::unique_ptr<Backend> backend = make_backend(kind);
  std::vector<Vec3> velocities(inputs.targets.size());
  for (auto _ : state) {
    backend->induced_velocities(inputs.targets, inputs.segments, VortexCoreModel::vatistas,
                                velocities);
    benchmark::DoNotOptimize(velocities.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(backend->description());
  set_rate_counter(state, inputs);
}

void direct_sum(benchmark::State& state) {
  time_direct_sum(state, BackendKind::cpu, helical_wake(static_cast<std::size_t>(state.range(0))));
}

void tree_code(benchmark::State& state) {
  const auto count = static_cast<std::size_t>(state.range(0));
  const TreeCodeOptions options{static_cast<double>(state.range(1)) / 10.0,
                                static_cast<std::size_t>(state.range(2)), 2};
  const Inputs inputs = helical_wake(count);
  std::vector<Vec3> velocities(count);
  TreeCodeCounts counts;
  for (auto _ : state) {
    counts = tree_induced_velocities(inputs.targets, inputs.segments, VortexCoreModel::vatistas,
                                     velocities, options);
    benchmark::DoNotOptimize(velocities.data());
    benchmark::ClobberMemory();
  }
  set_rate_counter(state, inputs);

  const auto start = std::chrono::steady_clock::now();
  const TreeBiotSavart tree(inputs.segments, VortexCoreModel::vatistas, options);
  state.counters["build_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  set_accuracy_counters(state, inputs, velocities, counts);
  state.SetLabel("theta " + std::to_string(options.opening_angle).substr(0, 3) + ", leaf " +
                 std::to_string(options.leaf_size) + ", order 2, " +
                 std::to_string(tree.cell_count()) + " cells");
}

// Wall-clock time: the work runs on OpenMP threads. The direct sum at 1e5
// costs about a minute on two cores: one iteration.
BENCHMARK(direct_sum)
    ->Arg(100)
    ->Arg(300)
    ->Arg(1000)
    ->Arg(3000)
    ->Arg(10000)
    ->Arg(30000)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.3)
    ->UseRealTime();
BENCHMARK(direct_sum)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
// Args: N, 10 theta, leaf size.
BENCHMARK(tree_code)
    ->Args({100, 5, 16})
    ->Args({300, 5, 16})
    ->Args({1000, 5, 16})
    ->Args({3000, 5, 16})
    ->Args({10000, 5, 16})
    ->Args({30000, 5, 16})
    ->Args({100000, 5, 16})
    ->Args({100000, 3, 16})
    ->Args({100000, 7, 16})
    ->Args({30000, 5, 4})
    ->Args({30000, 5, 8})
    ->Args({30000, 5, 32})
    ->Args({30000, 5, 64})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.3)
    ->UseRealTime();

}  // namespace

#if defined(ROTORNOISE_HAVE_CUDA_BACKEND)
// The same on the GPU: the cuda back-end's direct sum and the cuda tree code
// (leaves of 32, order 2), each a whole Backend-style call (copies of the
// inputs to the device and of the velocities back included, as the solver
// calls them). Skipped without a GPU.
bool skip_without_gpu(benchmark::State& state) {
  if (const std::string reason = backend_unavailable_reason(BackendKind::cuda); !reason.empty()) {
    state.SkipWithError(("no CUDA device: " + reason).c_str());
    return true;
  }
  return false;
}

/// N segments (argument 0) and T targets (argument `targets_argument`; 0: the
/// N midpoints).
Inputs cuda_inputs(const benchmark::State& state, int targets_argument) {
  const auto count = static_cast<std::size_t>(state.range(0));
  Inputs inputs = helical_wake(count);
  if (const auto targets = static_cast<std::size_t>(state.range(targets_argument)); targets > 0) {
    inputs = with_targets(inputs, targets);
  }
  return inputs;
}

void cuda_direct_sum(benchmark::State& state) {
  if (!skip_without_gpu(state)) {
    time_direct_sum(state, BackendKind::cuda, cuda_inputs(state, 1));
  }
}

void cuda_tree_code(benchmark::State& state) {
  if (skip_without_gpu(state)) {
    return;
  }
  const TreeCodeOptions options{static_cast<double>(state.range(1)) / 10.0, 32, 2};
  const Inputs inputs = cuda_inputs(state, 2);
  cuda::TreeBiotSavart tree(options);
  std::vector<Vec3> velocities(inputs.targets.size());
  TreeCodeCounts counts;
  for (auto _ : state) {
    counts = tree.induced_velocities(inputs.targets, inputs.segments, VortexCoreModel::vatistas,
                                     velocities);
    benchmark::DoNotOptimize(velocities.data());
    benchmark::ClobberMemory();
  }
  set_rate_counter(state, inputs);
  set_accuracy_counters(state, inputs, velocities, counts);
  state.SetLabel("cuda tree code, theta " + std::to_string(options.opening_angle).substr(0, 3) +
                 ", leaf 32, order 2");
}

// Args: N, 0 (N x N).
BENCHMARK(cuda_direct_sum)
    ->Args({1000, 0})
    ->Args({3000, 0})
    ->Args({10000, 0})
    ->Args({30000, 0})
    ->Args({100000, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.3)
    ->UseRealTime();
BENCHMARK(cuda_direct_sum)
    ->Args({300000, 0})
    ->Args({1000000, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
// Args: N segments, T targets (the solver's right-hand side and loads: about
// 1 000 collocation points or 2 000 segment midpoints on a large wake).
BENCHMARK(cuda_direct_sum)
    ->Args({100000, 1000})
    ->Args({100000, 3000})
    ->Args({100000, 10000})
    ->Args({300000, 1000})
    ->Args({1000000, 1000})
    ->Args({1000000, 10000})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.3)
    ->UseRealTime();
// Args: N, 10 theta, 0 (N x N).
BENCHMARK(cuda_tree_code)
    ->Args({1000, 5, 0})
    ->Args({3000, 5, 0})
    ->Args({10000, 5, 0})
    ->Args({30000, 5, 0})
    ->Args({100000, 5, 0})
    ->Args({300000, 5, 0})
    ->Args({1000000, 5, 0})
    ->Args({100000, 3, 0})
    ->Args({100000, 7, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.3)
    ->UseRealTime();
// Args: N segments, 10 theta, T targets.
BENCHMARK(cuda_tree_code)
    ->Args({100000, 5, 1000})
    ->Args({100000, 5, 3000})
    ->Args({100000, 5, 10000})
    ->Args({300000, 5, 1000})
    ->Args({1000000, 5, 1000})
    ->Args({1000000, 5, 10000})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.3)
    ->UseRealTime();
#endif
