// The solver's count of Biot–Savart work (aero/biot_savart_work.hpp): each
// stage's target–segment pairs, checked against counts made independently
// from the lattice before and after each step, and its sum over the run.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "rotornoise/aero/lattice_segments.hpp"
#include "rotornoise/aero/uvlm_solver.hpp"
#include "rotornoise/backends/backend.hpp"
#include "rotornoise/io/case_file.hpp"
#include "rotornoise/io/uvlm_run.hpp"
#include "unit/flapping_rotor_case.hpp"

using namespace rotornoise;

namespace {

std::uint64_t wake_node_count(const aero::UvlmSolver& solver) {
  std::uint64_t count = 0;
  for (const aero::Wake& wake : solver.wakes()) {
    count += wake.nodes().size();
  }
  return count;
}

// One force segment per bound edge but the trailing edge: rows x columns
// spanwise, rows x (columns + 1) chordwise (UvlmSolver::compute_loads).
std::uint64_t bound_segment_midpoint_count(const aero::UvlmSolver& solver) {
  std::uint64_t count = 0;
  for (const aero::BoundSurface& surface : solver.surfaces()) {
    const auto rows = static_cast<std::uint64_t>(surface.rows());
    const auto columns = static_cast<std::uint64_t>(surface.columns());
    count += rows * columns + rows * (columns + 1);
  }
  return count;
}

std::uint64_t panel_count(const aero::UvlmSolver& solver) {
  std::uint64_t count = 0;
  for (const aero::BoundSurface& surface : solver.surfaces()) {
    count += static_cast<std::uint64_t>(surface.panel_count());
  }
  return count;
}

// Edges of non-zero net circulation of every wake behind its buffer row,
// counted by the lattice's own segment rule (lattice_segments.hpp).
std::uint64_t known_wake_segment_count(const aero::UvlmSolver& solver) {
  std::vector<backends::VortexSegment> segments;
  for (const aero::Wake& wake : solver.wakes()) {
    aero::append_lattice_segments(
        wake.grid(1), [](aero::EdgeDirection, int, double) { return 0.0; }, segments);
  }
  return segments.size();
}

TEST(UvlmBiotSavartWork, CountsTargetsTimesSegmentsOfEachStageAndSumsThem) {
  const auto backend = backends::make_backend(backends::BackendKind::cpu);
  aero::UvlmSolver solver(
      io::make_uvlm_problem(io::parse_case(
          test_support::flapping_rotor_case(2, test_support::kSteadyControls), "flapping.toml")),
      *backend);
  ASSERT_EQ(solver.problem().wake.model, aero::WakeModel::free);
  aero::BiotSavartWork sum;
  while (solver.steps_done() < 10) {
    // The wake moves first, with the segments of the state before the step.
    const std::uint64_t convected = wake_node_count(solver) * solver.vortex_segment_count();
    solver.advance();
    const aero::BiotSavartWork& step = solver.last_step_biot_savart_work();
    EXPECT_EQ(step.wake_velocity, convected) << "step " << solver.steps_done();
    EXPECT_EQ(step.loads, bound_segment_midpoint_count(solver) * solver.vortex_segment_count())
        << "step " << solver.steps_done();
    // The known wake: every wake without its buffer row.
    EXPECT_EQ(step.wake_right_hand_side, panel_count(solver) * known_wake_segment_count(solver))
        << "step " << solver.steps_done();
    if (solver.steps_done() == 1) {
      EXPECT_EQ(step.wake_right_hand_side, 0u);  // one ring row shed: the buffer alone
    } else {
      EXPECT_GT(step.wake_right_hand_side, 0u) << "step " << solver.steps_done();
    }
    sum.wake_velocity += step.wake_velocity;
    sum.wake_right_hand_side += step.wake_right_hand_side;
    sum.loads += step.loads;
  }
  const aero::BiotSavartWork& run = solver.biot_savart_work();
  EXPECT_EQ(run.wake_velocity, sum.wake_velocity);
  EXPECT_EQ(run.wake_right_hand_side, sum.wake_right_hand_side);
  EXPECT_EQ(run.loads, sum.loads);
  EXPECT_EQ(run.total(), sum.wake_velocity + sum.wake_right_hand_side + sum.loads);
}

}  // namespace
