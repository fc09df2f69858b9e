// The trims refined with the free wake (io/free_wake_trim.hpp): after the
// passes, the free-wake main rotor carries the thrust that its trim balances
// (the fast model's plus the correction), which the fast model's trim alone
// does not; and the refinement refuses cases it cannot read, before anything
// is written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "csv_column.hpp"
#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/error.hpp"
#include "rotornoise/io/case_file.hpp"
#include "rotornoise/io/free_wake_trim.hpp"
#include "rotornoise/io/uvlm_run.hpp"
#include "small_helicopter_case.hpp"

using namespace rotornoise;
namespace fs = std::filesystem;

namespace {

constexpr int kStepsPerRevolution = 18;  // 20 deg steps
constexpr double kWeight = 6500.0 * 9.80665;

// A steady 6 deg approach at 30 m/s: the main rotor of the chain test (2 x 4
// panels a blade, 20 deg steps, 1-revolution wake), 4 revolutions (72 steps;
// one revolution is 60 / 285.17 = 0.2104 s), trimmed at -0.3, 0.121 and the
// end. The tail rotor enters the trim only.
std::string steady_approach(int passes, const std::string& wake = "cutoff_revolutions = 1.0",
                            double end = 0.5416) {
  return R"([case]
name = "free-wake-trim"
[time]
start = -0.3
end = )" +
         std::to_string(end) +
         R"(
azimuth_step = 20.0
[wake]
core_radius = 0.1
interaction_core_radius = 0.3
)" + wake +
         R"(
[flight_path]
procedure = "icao-approach"
speed = 30.0
)" +
         test::small_helicopter_tables(
             6500.0,
             "trim_interval = 0.421\nfree_wake_trim_iterations = " + std::to_string(passes) + "\n");
}

struct Balance {
  double free_wake_thrust = 0.0;  ///< N, mean over the last revolution
  double balanced_thrust = 0.0;   ///< N, fast model + correction at the end point
  double correction = 0.0;        ///< N
};

Balance run_and_read(int passes, const fs::path& out) {
  const io::CaseDefinition definition = io::parse_case(steady_approach(passes), "steady.toml");
  io::RunOptions options;
  options.output_directory = out;
  options.force = true;
  options.backend = backends::BackendKind::cpu;
  io::run_uvlm_case(definition, options);
  const std::vector<double> thrust = test::csv_column(out / "rotor_main.csv", "thrust [N]");
  Balance balance;
  for (std::size_t k = thrust.size() - kStepsPerRevolution; k < thrust.size(); ++k) {
    balance.free_wake_thrust += thrust[k] / kStepsPerRevolution;
  }
  const fs::path trim = out / "trim.csv";
  balance.correction = test::csv_column(trim, "main_thrust_correction [N]").back();
  balance.balanced_thrust =
      test::csv_column(trim, "main_thrust_fast_model [N]").back() + balance.correction;
  return balance;
}

}  // namespace

TEST(FreeWakeTrimValidation, FreeWakeCarriesTheThrustItsTrimBalances) {
  const fs::path folder = fs::path(::testing::TempDir()) / "free_wake_trim";
  const Balance fast = run_and_read(0, folder / "fast");
  const Balance refined = run_and_read(2, folder / "refined");
  const double fast_mismatch = std::abs(fast.free_wake_thrust - fast.balanced_thrust) / kWeight;
  const double refined_mismatch =
      std::abs(refined.free_wake_thrust - refined.balanced_thrust) / kWeight;
  std::cout << "[ measured ] free-wake thrust less the balanced one, of the weight: fast trim "
            << fast_mismatch << ", after 2 passes " << refined_mismatch << " (correction "
            << refined.correction << " N)\n";
  EXPECT_EQ(fast.correction, 0.0);
  // The fast model's trim leaves the free-wake rotor off the thrust it needs
  // (measured below); the test is meaningless if it did not.
  EXPECT_GT(fast_mismatch, 0.02);
  // Measured: 0.0039 against 0.136, a ratio of 0.03. A quarter allows for
  // the chaotic free wake's run-to-run change (docs/performance.md
  // 2026-12-14: a few per cent of CT between runs of the same controls)
  // and catches a correction of the wrong sign or left out.
  EXPECT_LT(refined_mismatch, 0.25 * fast_mismatch);

  nlohmann::json summary;
  std::ifstream(folder / "refined" / "summary.json") >> summary;
  EXPECT_EQ(summary["trim"]["free_wake"]["passes"], 2);
  const auto& mismatch = summary["trim"]["free_wake"]["largest_thrust_mismatch_of_weight"];
  ASSERT_EQ(mismatch.size(), 2u);
  // Pass 1 ran the fast trim, so it saw at least the end point's mismatch.
  EXPECT_GE(mismatch[0].get<double>(), fast_mismatch - 1e-9);
  EXPECT_LT(mismatch[1].get<double>(), mismatch[0].get<double>());
}

TEST(FreeWakeTrimValidation, RefusesWakesWithoutCutOffAndShortRunsBeforeWriting) {
  const fs::path out = fs::path(::testing::TempDir()) / "free_wake_trim_refused";
  fs::remove_all(out);
  io::RunOptions options;
  options.output_directory = out;
  options.backend = backends::BackendKind::cpu;
  std::string coarse = steady_approach(1);
  coarse.replace(coarse.find("azimuth_step = 20.0"), 19, "azimuth_step = 120.0");
  for (const auto& [text, expected] :
       {std::pair{steady_approach(1, ""), std::string("cutoff_revolutions or cutoff_age")},
        std::pair{steady_approach(1, "cutoff_revolutions = 1.0", 0.0),
                  std::string("cut-off plus one revolution")},
        std::pair{coarse, std::string("at least 4 time steps a revolution")}}) {
    try {
      io::run_uvlm_case(io::parse_case(text, "steady.toml"), options);
      ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("free_wake_trim_iterations"), std::string::npos)
          << error.what();
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
    }
    EXPECT_FALSE(fs::exists(out));
  }
  // A wake cut by age alone is cut too (the solver takes the smaller cut-off).
  EXPECT_NO_THROW(io::check_free_wake_trim(
      io::parse_case(steady_approach(1, "cutoff_age = 0.21"), "steady.toml")));
}
