// The paper's case studies (examples/paper/*.toml) are too heavy for CI, so
// each runs here as a reduced variant (issue 3): the same file with 2 x 4
// panels per blade, 20 deg steps of the fastest rotor (40 deg of the tail
// rotor in mr-tr-descent), 1 revolution of free wake and about one second of
// flight from its start, its last revolution repeated (paper §5.3) to cover
// the microphones, through the trim, the acoustics and the metrics. What is
// checked: the run completes, the main rotor carries the helicopter's weight,
// the extension repeats one revolution, and every microphone gets finite,
// audible levels.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numeric>
#include <regex>
#include <string>
#include <vector>

#include "csv_column.hpp"
#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/text_file.hpp"
#include "rotornoise/io/case_file.hpp"
#include "rotornoise/io/uvlm_run.hpp"

using namespace rotornoise;
namespace fs = std::filesystem;

namespace {

const fs::path kPaper = fs::path(ROTORNOISE_SOURCE_DIR) / "examples" / "paper";

std::string replace_all(const std::string& text, const std::string& pattern,
                        const std::string& replacement) {
  return std::regex_replace(text, std::regex(pattern), replacement);
}

// The reduced variant of an example; `end` replaces [time] end, `azimuth_step`
// (deg, of the fastest rotor) the step.
std::string reduced(const std::string& text, const std::string& end,
                    const std::string& azimuth_step) {
  std::string variant = replace_all(text, R"(\nchordwise_panels = \d+)", "\nchordwise_panels = 2");
  variant = replace_all(variant, R"(\nspanwise_panels = \d+)", "\nspanwise_panels = 4");
  variant = replace_all(variant, R"(\nazimuth_step = [0-9.]+)", "\nazimuth_step = " + azimuth_step);
  variant = replace_all(variant, R"(\ncutoff_revolutions = [0-9.]+)", "\ncutoff_revolutions = 1.0");
  variant = replace_all(variant, R"(\nend = 11\.7)", "\nend = " + end);
  if (variant.find("extension_start") == std::string::npos) {
    // mr-descent and its baseline record to the end of the 23.4 s: repeat the
    // reduced run's last revolution instead.
    variant = replace_all(variant, R"(\nsource_start = -11\.2)",
                          "\nsource_start = -11.2\nextension_start = -11.0\nextension_end = 21.0");
  }
  return variant;
}

// Mean of column "CT [-]" of a rotor CSV over its last `rows` rows.
double mean_thrust_coefficient(const fs::path& csv, std::size_t rows) {
  const std::vector<double> values = test::csv_column(csv, "CT [-]");
  EXPECT_GE(values.size(), rows);
  return std::accumulate(values.end() - static_cast<long>(rows), values.end(), 0.0) /
         static_cast<double>(rows);
}

struct PaperCase {
  const char* file;
  const char* end;           ///< s: the reduced run's end time
  const char* azimuth_step;  ///< deg, of the fastest rotor
  int steps_per_revolution;  ///< of the main rotor
};

class PaperExampleReduced : public ::testing::TestWithParam<PaperCase> {};

}  // namespace

TEST_P(PaperExampleReduced, RunsTheChainAndCarriesTheWeight) {
  const PaperCase& paper = GetParam();
  const fs::path file = kPaper / paper.file;
  const std::string text = reduced(read_text_file(file, "example"), paper.end, paper.azimuth_step);
  const io::CaseDefinition definition = io::parse_case(text, file.string());
  ASSERT_TRUE(definition.acoustics.extension.has_value());
  EXPECT_EQ(definition.acoustics.extension->period_steps,
            static_cast<std::size_t>(paper.steps_per_revolution));
  io::RunOptions options;
  options.output_directory = fs::path(::testing::TempDir()) / ("paper_" + file.stem().string());
  options.force = true;
  options.backend = backends::BackendKind::cpu;
  options.show_progress = false;
  const io::RunSummary summary = io::run_uvlm_case(definition, options);

  // The trim balances the 6500 kg helicopter with a blade-element rotor, so
  // the lattice's main rotor, flown with those controls, carries about the
  // weight: CT_w = m g / (rho pi R^2 (Omega R)^2) = 0.00654. Measured on
  // these 2 x 4 lattices (last-revolution means): 0.0065-0.0075, up to 14 %
  // above (the 8 x 25 lattice gives 0.0063). 25 % holds that coarse-lattice
  // error and catches gross ones: no thrust, a wrong control sign, a factor
  // 2 in the dynamic pressure or in Omega.
  const double radius = 7.3;
  const double tip_speed = 285.17 * 2.0 * pi / 60.0 * radius;
  const double weight_ct =
      6500.0 * 9.80665 / (1.225 * pi * radius * radius * tip_speed * tip_speed);
  const double ct = mean_thrust_coefficient(summary.output_directory / "rotor_main.csv",
                                            static_cast<std::size_t>(paper.steps_per_revolution));
  EXPECT_NEAR(ct, weight_ct, 0.25 * weight_ct) << paper.file;
  ASSERT_EQ(summary.noise.size(), 3u);
  for (const io::RunSummary::ObserverNoise& microphone : summary.noise) {
    SCOPED_TRACE(microphone.name);
    // 120-150 m from a 6.5 t helicopter: tens of dB above silence, below
    // pain; the resolved case gives 86-96 EPNdB (docs/validation.md 10).
    ASSERT_TRUE(microphone.epnl.has_value());
    EXPECT_GT(*microphone.epnl, 50.0);
    EXPECT_LT(*microphone.epnl, 120.0);
    EXPECT_TRUE(std::isfinite(microphone.la_max));
  }
  fs::remove_all(summary.output_directory);
}

INSTANTIATE_TEST_SUITE_P(
    Paper, PaperExampleReduced,
    ::testing::Values(PaperCase{"mr-descent.toml", "-10.7", "20.0", 18},
                      PaperCase{"mr-descent-baseline.toml", "-10.7", "20.0", 18},
                      PaperCase{"mr-optimised-approach.toml", "-10.7", "20.0", 18},
                      PaperCase{"mr-certification-approach.toml", "0.0", "20.0", 18},
                      // the tail rotor's 40 deg: 8 deg of the main rotor
                      PaperCase{"mr-tr-descent.toml", "-10.7", "40.0", 45},
                      PaperCase{"mr-tr-certification-approach.toml", "0.0", "40.0", 45}),
    [](const ::testing::TestParamInfo<PaperCase>& parameter) {
      std::string name = fs::path(parameter.param.file).stem().string();
      for (char& c : name) {
        c = c == '-' ? '_' : c;
      }
      return name;
    });
