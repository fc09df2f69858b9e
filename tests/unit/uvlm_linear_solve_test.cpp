// The vortex-lattice solve that keeps its LU factors from step to step
// (aero/refined_lu_solver.hpp, Golub & Van Loan §3.5.3) against a direct LU
// solve of every step, and the solver's stage timings (UvlmStageTimes).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>

#include "rotornoise/aero/refined_lu_solver.hpp"
#include "rotornoise/aero/uvlm_solver.hpp"
#include "rotornoise/backends/backend.hpp"
#include "rotornoise/io/case_file.hpp"
#include "rotornoise/io/uvlm_run.hpp"
#include "unit/flapping_rotor_case.hpp"

using namespace rotornoise;
using test_support::circulation_difference;
using test_support::flapping_rotor_case;
using test_support::kSteadyControls;

namespace {

// A diagonally dominant random matrix, so well conditioned (kappa of order 1).
aero::InfluenceMatrix random_matrix(Eigen::Index n, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  aero::InfluenceMatrix matrix(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      matrix(i, j) = uniform(generator);
    }
    matrix(i, i) += 2.0 * static_cast<double>(n);
  }
  return matrix;
}

double relative_residual(const aero::InfluenceMatrix& a, const Eigen::VectorXd& b,
                         const Eigen::VectorXd& x) {
  return (b - a * x).norm() / b.norm();
}

aero::UvlmProblem problem_of(const std::string& text, aero::LinearSolveMethod method) {
  aero::UvlmProblem problem = io::make_uvlm_problem(io::parse_case(text, "flapping.toml"));
  problem.linear_solve.method = method;
  return problem;
}

// Both methods solve every system to a relative residual of at most 1e-12
// (the refinement's tolerance; a direct solve leaves about 1e-15), so per step
// their solutions differ by at most about kappa(A) (1e-12 + 1e-15) relative
// to the solution (GVL §3.5.3). kappa_1 of this lattice's matrix is about 6
// (1 / Eigen's rcond over the run, measured), so 6e-12. The free wake carries
// each step's difference into the next step's geometry and right-hand side;
// over the revolution the largest relative difference measured was 1.3e-12.
// 1e-10 is 17 times the per-step bound and 77 times the measured value, and
// still far below anything physical: a refinement stopped at 1e-8 or a stale
// matrix would fail it.
constexpr double kCirculationTolerance = 1e-10;

}  // namespace

TEST(UvlmLinearSolve, RefinementOfAChangedMatrixMeetsTheToleranceWithTheOldFactors) {
  const aero::InfluenceMatrix first = random_matrix(60, 1);
  aero::InfluenceMatrix second = first;
  second += 1e-3 * random_matrix(60, 2);  // a small change, as from one step to the next
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(60, 1.0, 2.0);

  aero::RefinedLuSolver solver;
  Eigen::VectorXd x;
  solver.solve(first, b, x);
  EXPECT_EQ(solver.statistics().factorisations, 1);
  solver.solve(second, b, x);
  EXPECT_EQ(solver.statistics().factorisations, 1) << "refinement should have converged";
  EXPECT_GT(solver.statistics().refinement_iterations, 0);
  EXPECT_LE(relative_residual(second, b, x), solver.settings().relative_tolerance);
  const Eigen::VectorXd direct = second.partialPivLu().solve(b);
  // Diagonal dominance bounds kappa_inf(second) by about 3, so the two
  // solutions agree to 3 (1e-12 + 1e-16).
  EXPECT_LE((x - direct).norm(), 1e-11 * direct.norm());
}

TEST(UvlmLinearSolve, AMatrixTheOldFactorsCannotRefineIsFactorisedAndSolvedDirectly) {
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(40, -1.0, 3.0);
  const aero::InfluenceMatrix first = random_matrix(40, 3);
  // Another matrix altogether, with its rows in reverse order: the old
  // factors are no approximation of it and the refinement diverges.
  const aero::InfluenceMatrix second = random_matrix(40, 4).colwise().reverse();

  aero::RefinedLuSolver solver;
  Eigen::VectorXd x;
  solver.solve(first, b, x);
  solver.solve(second, b, x);
  EXPECT_EQ(solver.statistics().solves, 2);
  EXPECT_EQ(solver.statistics().factorisations, 2);
  const Eigen::VectorXd direct = second.partialPivLu().solve(b);
  // The same factorisation of the same matrix: the direct answer to round-off.
  EXPECT_LE((x - direct).norm(), 1e-14 * direct.norm());
}

TEST(UvlmLinearSolve, TheDirectMethodFactorisesEverySystem) {
  aero::LinearSolveSettings settings;
  settings.method = aero::LinearSolveMethod::direct;
  aero::RefinedLuSolver solver(settings);
  const aero::InfluenceMatrix a = random_matrix(20, 5);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(20);
  Eigen::VectorXd x;
  for (int k = 0; k < 3; ++k) {
    solver.solve(a, b, x);
  }
  EXPECT_EQ(solver.statistics().factorisations, 3);
  EXPECT_EQ(solver.statistics().refinement_iterations, 0);
  EXPECT_LE(solver.statistics().largest_relative_residual, 1e-14);
}

TEST(UvlmLinearSolve, RefusesSettingsThatCannotStop) {
  aero::LinearSolveSettings settings;
  settings.relative_tolerance = 0.0;
  EXPECT_THROW(aero::RefinedLuSolver{settings}, std::invalid_argument);
  settings = {};
  settings.max_iterations = 0;
  EXPECT_THROW(aero::RefinedLuSolver{settings}, std::invalid_argument);
}

TEST(UvlmLinearSolve, RefinedCirculationEqualsTheDirectSolveEveryStepOfAFlappingRotor) {
  const auto backend = backends::make_backend(backends::BackendKind::cpu);
  const std::string text = flapping_rotor_case(2, kSteadyControls);
  aero::UvlmSolver refined(problem_of(text, aero::LinearSolveMethod::refined_lu), *backend);
  aero::UvlmSolver direct(problem_of(text, aero::LinearSolveMethod::direct), *backend);
  while (direct.steps_done() < direct.total_steps()) {
    refined.advance();
    direct.advance();
    EXPECT_LE(circulation_difference(refined, direct), kCirculationTolerance)
        << "step " << direct.steps_done();
  }
  const aero::LinearSolveStatistics& statistics = refined.linear_solve_statistics();
  EXPECT_EQ(statistics.solves, direct.total_steps());
  // The scheme must actually have reused factors, or the test compares the
  // direct solve with itself.
  EXPECT_LT(statistics.factorisations, statistics.solves / 2);
  EXPECT_LE(statistics.largest_relative_residual, 1e-12);
  EXPECT_EQ(direct.linear_solve_statistics().factorisations, direct.total_steps());
}

TEST(UvlmLinearSolve, GmresOfAChangedMatrixMeetsTheToleranceInNoMoreProductsThanTheRefinement) {
  const aero::InfluenceMatrix first = random_matrix(60, 1);
  aero::InfluenceMatrix second = first;
  second += 2e-2 * random_matrix(60, 2);  // a larger change than above: several corrections
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(60, 1.0, 2.0);
  long products[2] = {0, 0};
  const aero::LinearSolveMethod methods[2] = {aero::LinearSolveMethod::refined_lu,
                                              aero::LinearSolveMethod::gmres_lu};
  for (int m = 0; m < 2; ++m) {
    aero::LinearSolveSettings settings;
    settings.method = methods[m];
    aero::RefinedLuSolver solver(settings);
    Eigen::VectorXd x;
    solver.solve(first, b, x);
    x.setZero();
    solver.solve(second, b, x);
    EXPECT_EQ(solver.statistics().factorisations, 1) << to_string(methods[m]);
    EXPECT_LE(relative_residual(second, b, x), settings.relative_tolerance);
    products[m] = solver.statistics().refinement_iterations;
  }
  // GMRES minimises the residual over the polynomials of each degree, of which
  // the Richardson iteration's (1 - z)^k is one (Saad §6.5), so it never needs
  // more products; here it needs fewer.
  EXPECT_LT(products[1], products[0]);
}

TEST(UvlmLinearSolve, GmresCirculationEqualsTheDirectSolveEveryStepOfAFlappingRotor) {
  // As RefinedCirculationEqualsTheDirectSolveEveryStepOfAFlappingRotor, with
  // the same tolerance and reasoning (both accept on the true residual).
  const auto backend = backends::make_backend(backends::BackendKind::cpu);
  const std::string text = flapping_rotor_case(2, kSteadyControls);
  aero::UvlmSolver gmres(problem_of(text, aero::LinearSolveMethod::gmres_lu), *backend);
  aero::UvlmSolver refined(problem_of(text, aero::LinearSolveMethod::refined_lu), *backend);
  aero::UvlmSolver direct(problem_of(text, aero::LinearSolveMethod::direct), *backend);
  while (direct.steps_done() < direct.total_steps()) {
    gmres.advance();
    refined.advance();
    direct.advance();
    EXPECT_LE(circulation_difference(gmres, direct), kCirculationTolerance)
        << "step " << direct.steps_done();
  }
  const aero::LinearSolveStatistics& statistics = gmres.linear_solve_statistics();
  EXPECT_LT(statistics.factorisations, statistics.solves / 2);
  EXPECT_LE(statistics.largest_relative_residual, 1e-12);
  EXPECT_LE(statistics.refinement_iterations,
            refined.linear_solve_statistics().refinement_iterations);
}

TEST(UvlmLinearSolve, TheBackendsSolveEqualsTheDirectSolveEveryStepOfAFlappingRotor) {
  // backend_lu: the cpu back-end assembles the same matrix with the same
  // kernel and factorises it with the same LU, so the two differ by the
  // round-off of the assembly's order at most (the reasoning and tolerance
  // of RefinedCirculationEqualsTheDirectSolveEveryStepOfAFlappingRotor).
  const auto backend = backends::make_backend(backends::BackendKind::cpu);
  const std::string text = flapping_rotor_case(2, kSteadyControls);
  aero::UvlmSolver on_backend(problem_of(text, aero::LinearSolveMethod::backend_lu), *backend);
  aero::UvlmSolver direct(problem_of(text, aero::LinearSolveMethod::direct), *backend);
  while (direct.steps_done() < direct.total_steps()) {
    on_backend.advance();
    direct.advance();
    EXPECT_LE(circulation_difference(on_backend, direct), kCirculationTolerance)
        << "step " << direct.steps_done();
  }
  const aero::LinearSolveStatistics& statistics = on_backend.linear_solve_statistics();
  EXPECT_EQ(statistics.solves, direct.total_steps());
  EXPECT_EQ(statistics.factorisations, direct.total_steps());
  EXPECT_EQ(statistics.refinement_iterations, 0);
  EXPECT_GT(statistics.largest_relative_residual, 0.0);  // it was recorded
  EXPECT_LE(statistics.largest_relative_residual, 1e-12);
}

TEST(UvlmLinearSolve, RefinedLuSolverLeavesBackendLuToTheBackend) {
  aero::LinearSolveSettings settings;
  settings.method = aero::LinearSolveMethod::backend_lu;
  aero::RefinedLuSolver solver(settings);
  Eigen::VectorXd x;
  EXPECT_THROW(solver.solve(random_matrix(4, 1), Eigen::VectorXd::Ones(4), x), std::logic_error);
}

TEST(UvlmLinearSolve, AJumpInPitchAndFlapRefactorisesAndStillGivesTheDirectCirculation) {
  // Six blades; between steps 5 (t = 0.010 s) and 6 the collective jumps from
  // 8 to 40 deg and the coning from 2 to 60 deg: the blades swing towards one
  // another and their trailing edges move, so the inter-blade blocks and the
  // buffer columns of the matrix change at once (each blade's own block does
  // not: it is rigid). The refinement from the old factors then contracts by
  // only 0.32 per correction and would need about 23 corrections (measured);
  // with at most 15 it must refactorise at that step.
  const auto backend = backends::make_backend(backends::BackendKind::cpu);
  const std::string text = flapping_rotor_case(
      6,
      "collective = { time = [0.0, 0.0105, 0.0106], value = [8.0, 8.0, 40.0] }\n"
      "flap_mean = { time = [0.0, 0.0105, 0.0106], value = [2.0, 2.0, 60.0] }\n");
  aero::UvlmProblem refined_problem = problem_of(text, aero::LinearSolveMethod::refined_lu);
  refined_problem.linear_solve.max_iterations = 15;
  aero::UvlmSolver refined(refined_problem, *backend);
  aero::UvlmSolver direct(problem_of(text, aero::LinearSolveMethod::direct), *backend);
  long factorisations_before_jump = 0;
  long factorisations_after_jump = 0;
  while (direct.steps_done() < 10) {
    if (direct.steps_done() == 5) {
      factorisations_before_jump = refined.linear_solve_statistics().factorisations;
    }
    refined.advance();
    direct.advance();
    if (direct.steps_done() == 6) {
      factorisations_after_jump = refined.linear_solve_statistics().factorisations;
    }
    EXPECT_LE(circulation_difference(refined, direct), kCirculationTolerance)
        << "step " << direct.steps_done();
  }
  EXPECT_EQ(factorisations_before_jump, 1) << "the steps before the jump should refine";
  EXPECT_EQ(factorisations_after_jump, factorisations_before_jump + 1);
}

TEST(UvlmStageTimes, StagesAreNonNegativeAndAddUpToAtMostTheWallTimeOfTheRun) {
  // A sanity check of the accounting, not a timing test.
  const auto backend = backends::make_backend(backends::BackendKind::cpu);
  const auto start = std::chrono::steady_clock::now();
  aero::UvlmSolver solver(
      problem_of(flapping_rotor_case(2, kSteadyControls), aero::LinearSolveMethod::refined_lu),
      *backend);
  while (solver.steps_done() < 8) {
    solver.advance();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const aero::UvlmStageTimes& times = solver.stage_times();
  double sum = 0.0;
  for (const auto& [stage, seconds] : times.named()) {
    EXPECT_GE(seconds, 0.0) << stage;
    sum += seconds;
  }
  EXPECT_DOUBLE_EQ(sum, times.total());
  EXPECT_GT(sum, 0.0);
  EXPECT_LE(sum, wall);
}

TEST(UvlmStageTimes, TheRunSummaryReportsEveryStageTheBiotSavartWorkAndTheLinearSolves) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::temp_directory_path() / "rotornoise_uvlm_stage_times_test";
  fs::remove_all(folder);
  io::RunOptions options;
  options.output_directory = folder;
  options.backend = backends::BackendKind::cpu;
  const io::RunSummary summary = io::run_uvlm_case(
      io::parse_case(flapping_rotor_case(2, kSteadyControls), "flapping.toml"), options);
  std::ifstream file(folder / "summary.json");
  const nlohmann::json json = nlohmann::json::parse(file);
  const nlohmann::json& stages = json.at("run").at("stage_wall_time_s");
  double sum = 0.0;
  for (const auto& [stage, seconds] : aero::UvlmStageTimes{}.named()) {
    ASSERT_TRUE(stages.contains(std::string(stage))) << stage;
    EXPECT_GE(stages.at(std::string(stage)).get<double>(), 0.0) << stage;
    sum += stages.at(std::string(stage)).get<double>();
  }
  EXPECT_LE(sum, summary.wall_time);
  // The Biot–Savart work of the run and of its last step (BiotSavartWork).
  const nlohmann::json& biot_savart = json.at("run").at("biot_savart");
  for (const char* stage : {"wake_velocity", "wake_right_hand_side", "loads"}) {
    const long run = biot_savart.at("interactions").at(stage).get<long>();
    const long last = biot_savart.at("last_step_interactions").at(stage).get<long>();
    EXPECT_GT(last, 0) << stage;
    EXPECT_LT(last, run) << stage;
  }
  const nlohmann::json& solves = json.at("run").at("linear_solve");
  EXPECT_EQ(solves.at("method"), "refined_lu");
  EXPECT_GE(solves.at("factorisations").get<long>(), 1);
  EXPECT_LE(solves.at("largest_relative_residual").get<double>(), 1e-12);
  fs::remove_all(folder);
}
