// The whole chain of issue 7 on a small case: flight path -> trim -> free-wake
// aerodynamics -> acoustics -> metrics -> report, in one `rotornoise run`.
// Checks that the trim balances the helicopter and drives the run, that an
// unflyable path is refused before anything is written, and that the chain's
// metrics are those of the standalone `rotornoise metrics` on its own p'(t).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/error.hpp"
#include "rotornoise/io/case_file.hpp"
#include "rotornoise/io/trim_case.hpp"
#include "rotornoise/io/wopwop_patch.hpp"
#include "rotornoise/metrics/pressure_csv.hpp"
#include "small_helicopter_case.hpp"

using namespace rotornoise;
namespace fs = std::filesystem;

namespace {

// The reduced certification approach of the demo, shorter and coarser still:
// 0.6 s of a 6 deg glide at 30 m/s, main rotor of 2 x 4 panels per blade at
// 20 deg steps (the tail rotor enters the trim only), two microphones.
std::string approach_case(double mass) {
  return R"([case]
name = "chain"
[time]
start = -0.3
end = 0.3
azimuth_step = 20.0
[wake]
core_radius = 0.1
interaction_core_radius = 0.3
cutoff_revolutions = 1.0
[flight_path]
procedure = "icao-approach"
speed = 30.0
)" + test::small_helicopter_tables(mass, "trim_interval = 0.3\n") +
         R"([acoustics]
source_start = -0.2
[[observer]]
name = "centre"
position = [0.0, 0.0, 1.2]
start = 0.22
end = 0.52
samples = 7501
[[observer]]
name = "port"
position = [0.0, 150.0, 1.2]
start = 0.45
end = 0.75
samples = 7501
[metrics]
window = 0.1
segment = 0.1
procedure = "approach"
[output]
wopwop = true
)";
}

std::string read_text(const fs::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// The number after `"key": ` in a JSON text.
double json_number(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\"");
  EXPECT_NE(at, std::string::npos) << key;
  return std::stod(json.substr(json.find(':', at) + 1));
}

class ChainValidation : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("rotornoise-chain-" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path write_case(const std::string& text) {
    const fs::path path = folder_ / "approach.toml";
    std::ofstream(path) << text;
    return path;
  }
  fs::path folder_;
};

}  // namespace

TEST_F(ChainValidation, TrimBalancesTheHelicopterAndDrivesTheRun) {
  io::CaseDefinition definition = io::parse_case(approach_case(6500.0), "approach.toml");
  const flight::PathTrim trim = io::trim_case(definition);
  ASSERT_EQ(trim.points.size(), 3u);  // -0.3, 0, 0.3 s
  for (const flight::TrimResult& result : trim.trims) {
    // The trim's own convergence tolerances (flight/trim.hpp): forces within
    // 1e-6 m g and moments within 1e-6 m g R.
    EXPECT_TRUE(result.converged);
    EXPECT_LT(result.force_residual, 1e-6);
    EXPECT_LT(result.moment_residual, 1e-6);
  }
  // The tail rotor only enters the trim; the main rotor flies its controls,
  // the collective less the station twist at 0.75 R (-1.0 deg here).
  ASSERT_EQ(definition.rotors.size(), 1u);
  const kinematics::RotorMotionDefinition& main = definition.rotors[0].motion;
  const flight::TrimVariables& v = trim.trims[1].variables;
  EXPECT_NEAR(main.pitch.mean.value(0.0), v.main_collective + degrees_to_radians(1.0), 1e-12);
  EXPECT_NEAR(main.pitch.sine.value(0.0), v.main_cyclic_sine, 1e-12);
  EXPECT_NEAR(definition.motion.flight_path()->pitch.value(0.0), v.pitch, 1e-12);
  // A steady 6 deg glide at 30 m/s: a plausible trim (collective a few
  // degrees, nose within 5 deg of level, power well below hover's).
  EXPECT_GT(radians_to_degrees(v.main_collective), 2.0);
  EXPECT_LT(radians_to_degrees(v.main_collective), 12.0);
  EXPECT_LT(std::abs(radians_to_degrees(v.pitch)), 5.0);
}

TEST_F(ChainValidation, UnflyablePathIsRefusedAndNothingIsWritten) {
  // 30 t on a rotor designed for 6.5 t (CT/sigma = 0.3): even the 6 deg
  // glide needs more than the 2 MW installed.
  const fs::path case_file = write_case(approach_case(30000.0));
  const fs::path out = folder_ / "results";
  const test_support::CommandResult result =
      test_support::run_cli("run " + case_file.string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("flight_path"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("engine power"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(std::distance(fs::directory_iterator(folder_), fs::directory_iterator{}), 1);
}

TEST_F(ChainValidation, OneRunWritesNoiseMetricsAndAReportThatMatchTheStandaloneCommands) {
  const fs::path case_file = write_case(approach_case(6500.0));
  const fs::path out = folder_ / "results";
  const test_support::CommandResult run = test_support::run_cli(
      "run " + case_file.string() + " --out " + out.string() + " --backend cpu");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* file : {"trim.csv", "observer_centre.csv", "observer_port.csv", "report.html",
                           "pressure_centre.png", "oaspl_port.png", "trim_controls.png",
                           "metrics/centre/summary.json", "rotor_main.csv"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  EXPECT_NE(run.output.find("observer centre"), std::string::npos) << run.output;
  // The blades' compact sources as PSU-WOPWOP files: one zone per blade.
  EXPECT_EQ(io::read_wopwop_patch(out / "compact_patch.dat").zones.size(), 5u);
  // p'(t) is finite and not silent.
  const metrics::PressureRecord record = metrics::read_pressure_csv(out / "observer_centre.csv");
  double largest = 0.0;
  for (const auto& series : record.pressure) {
    for (const double value : series) {
      ASSERT_TRUE(std::isfinite(value));
      largest = std::max(largest, std::abs(value));
    }
  }
  EXPECT_GT(largest, 1e-3);
  // The chain's metrics equal the standalone command's on the chain's own
  // p'(t) (the total column): the CSV's 10 significant digits move a level
  // by about 1e-9 dB; 1e-6 dB leaves margin.
  const test_support::CommandResult metrics =
      test_support::run_cli("metrics " + (out / "observer_centre.csv").string() + " --out " +
                            (folder_ / "metrics").string() + " --window 0.1 --segment 0.1");
  ASSERT_EQ(metrics.exit_code, 0) << metrics.output;
  const std::string chain = read_text(out / "summary.json");
  const std::string standalone = read_text(folder_ / "metrics" / "summary.json");
  // The standalone summary has one entry per CSV column: take "total"'s.
  const std::string standalone_total = standalone.substr(standalone.find("\"total\": {"));
  for (const char* key : {"LAmax_dBA", "SEL_dBA", "OASPL_max_dB", "EPNL_EPNdB"}) {
    EXPECT_NEAR(json_number(chain, key), json_number(standalone_total, key), 1e-6) << key;
  }
  // The terminal warns of an observer whose record cuts its 10 dB-down
  // interval short exactly when the summary says so.
  const nlohmann::json noise = nlohmann::json::parse(chain).at("results").at("noise");
  for (const auto& [observer, levels] : noise.items()) {
    const bool complete = levels.at("SEL_interval_complete").get<bool>() &&
                          levels.value("EPNL_interval_complete", true);
    EXPECT_EQ(run.output.find("warning: observer " + observer + ":") == std::string::npos, complete)
        << observer << "\n"
        << run.output;
  }
  // The report opens offline: no reference to anything outside the file.
  const std::string report = read_text(out / "report.html");
  EXPECT_EQ(report.find("http://"), std::string::npos);
  EXPECT_EQ(report.find("https://"), std::string::npos);
  EXPECT_NE(report.find("<svg"), std::string::npos);
  EXPECT_NE(report.find("EPNL"), std::string::npos);
}
