// The p'(t) CSV reader and the `rotornoise metrics` results folder.
#include "rotornoise/metrics/metrics_run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/error.hpp"
#include "rotornoise/metrics/arp866a_absorption.hpp"
#include "rotornoise/metrics/pressure_csv.hpp"
#include "rotornoise/metrics/third_octave_bands.hpp"

using namespace rotornoise;
using namespace rotornoise::metrics;
namespace fs = std::filesystem;

namespace {

class MetricsRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("rotornoise-metrics-test-" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path write(const std::string& text) const {
    const fs::path path = folder_ / "p.csv";
    std::ofstream(path) << text;
    return path;
  }

  // Two observers, 1 s at 24 kHz: a 1 kHz tone of 1 Pa rms and one of 0.1 Pa rms.
  fs::path write_tones() const {
    std::ostringstream text;
    text.precision(10);  // as io::CsvWriter writes
    text << "# test signal\ntime [s],near [Pa],far.away [Pa]\n";
    const double fs = 24000.0;
    for (int n = 0; n < 24000; ++n) {
      const double t = n / fs;
      const double p = std::sqrt(2.0) * std::sin(2.0 * pi * 1000.0 * t);
      text << t << ',' << p << ',' << 0.1 * p << '\n';
    }
    return write(text.str());
  }

  std::string error_of(const std::string& text) const {
    try {
      read_pressure_csv(write(text));
    } catch (const InputError& error) {
      return error.what();
    }
    return "no error";
  }

  fs::path folder_;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The numbers that follow `"key": ` in `json`, in order.
std::vector<double> json_numbers(const std::string& json, const std::string& key) {
  std::vector<double> numbers;
  const std::string opening = "\"" + key + "\": ";
  for (std::size_t at = json.find(opening); at != std::string::npos;
       at = json.find(opening, at + 1)) {
    numbers.push_back(std::stod(json.substr(at + opening.size())));
  }
  return numbers;
}

}  // namespace

TEST_F(MetricsRunTest, ReadsObserversAndSampleRate) {
  const PressureRecord record =
      read_pressure_csv(write("# c\n\ntime [s], a [Pa],b [Pa]\n0,1,2\n0.5,3,4\n1.0,5,6\n"));
  ASSERT_EQ(record.observers, (std::vector<std::string>{"a", "b"}));
  EXPECT_DOUBLE_EQ(record.sample_rate, 2.0);
  EXPECT_EQ(record.pressure[1], (std::vector<double>{2.0, 4.0, 6.0}));
}

TEST_F(MetricsRunTest, BadInputNamesFileLineAndColumn) {
  const std::string path = (folder_ / "p.csv").string();
  EXPECT_EQ(error_of("time [s],a [Pa]\n0,1\n0.1,x\n"),
            path + ":3:5: key 'a [Pa]': expected a finite number, got 'x'");
  EXPECT_EQ(error_of("t,a [Pa]\n"),
            path + ":1:1: expected a header 'time [s],<observer> [Pa],...'");
  EXPECT_EQ(error_of("time [s],a [m]\n"),
            path + ":1:10: key 'a [m]': expected a column header '<observer> [Pa]'");
  EXPECT_EQ(error_of("time [s],a [Pa]\n0,1\n0.1,1,2\n"),
            path + ":3:1: expected 2 values as in the header, got 3");
  EXPECT_EQ(error_of("time [s],a [Pa]\n0,1\n0.1,1\n0.1,1\n"),
            path + ":4:1: key 'time [s]': expected increasing times");
  EXPECT_EQ(error_of("time [s],a [Pa]\n0,1\n0.1,1\n0.25,1\n0.3,1\n"),
            path + ":4:1: key 'time [s]': expected uniformly spaced times");
  EXPECT_EQ(error_of("time [s],a [Pa]\n0,1\n"),
            path + ":1: expected at least two samples after the header");
}

TEST_F(MetricsRunTest, WritesTheResultsFolder) {
  MetricsRunOptions options;
  options.input = write_tones();
  options.output_directory = folder_ / "out";
  const MetricsRunSummary summary = run_metrics(options);
  EXPECT_EQ(summary.observers, 2u);
  EXPECT_EQ(summary.records, 2u);
  EXPECT_NEAR(summary.sample_rate, 24000.0, 1e-6);
  for (const char* file : {"metrics.csv", "spectrum.csv", "bands.csv", "summary.json"}) {
    EXPECT_TRUE(fs::exists(folder_ / "out" / file)) << file;
  }
  const std::string history = read_text(folder_ / "out" / "metrics.csv");
  EXPECT_NE(history.find("time [s],near OASPL [dB],near OASPL_A [dBA],near PNL [PNdB],near "
                         "PNLT [PNdB],far.away OASPL [dB]"),
            std::string::npos);
  // 1 Pa rms: 93.98 dB; 0.1 Pa: 73.98 dB (as in MetricsLevelHistory, 0.002 dB).
  const std::string summary_text = read_text(folder_ / "out" / "summary.json");
  EXPECT_NE(summary_text.find("\"far_away\""), std::string::npos);
  const std::vector<double> la_max = json_numbers(summary_text, "LAmax_dBA");
  ASSERT_EQ(la_max.size(), 2u);
  EXPECT_NEAR(la_max[0], 93.9794, 0.002);
  EXPECT_NEAR(la_max[1], 73.9794, 0.002);
  // A lone 1 kHz band: n = 2^((L - 40) / 10) with M(b) = log10(2) / 10, so PNL = L; the
  // neighbouring bands hold only Hann side-lobe leakage (> 90 dB down), so F >= 20 and
  // C = 6 2/3 dB (Table A36-2). 0.01 dB allows for the leakage's noy.
  const std::vector<double> pnltm = json_numbers(summary_text, "PNLTM_PNdB");
  ASSERT_EQ(pnltm.size(), 2u);
  EXPECT_NEAR(pnltm[0], 93.9794 + 20.0 / 3.0, 0.01);
  EXPECT_NEAR(pnltm[1], 73.9794 + 20.0 / 3.0, 0.01);
  EXPECT_EQ(json_numbers(summary_text, "EPNL_EPNdB").size(), 2u);
  // Steady tones stay at their maximum to both ends of the record: every
  // 10 dB-down interval is cut short, and the summary says so.
  std::size_t cut = 0;
  for (std::size_t at = summary_text.find("_interval_complete\": false"); at != std::string::npos;
       at = summary_text.find("_interval_complete\": false", at + 1)) {
    ++cut;
  }
  EXPECT_EQ(cut, 4u);  // SEL and EPNL of each observer
}

TEST_F(MetricsRunTest, SettingsThatDoNotFitAreInputErrors) {
  MetricsRunOptions options;
  options.input = write_tones();
  options.output_directory = folder_ / "out";
  options.settings.history.window_duration = 5.0;
  try {
    run_metrics(options);
    ADD_FAILURE() << "a 5 s window on a 1 s record was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "--window");
  }
  EXPECT_FALSE(fs::exists(folder_ / "out"));
}

TEST_F(MetricsRunTest, WritesBvisplOfHarmonicsSixToForty) {
  // 1 s at 24 kHz, blade-passage frequency 100 Hz: 1 Pa rms tones at the 2nd, 10th and 50th
  // harmonics; only the 10th lies in 5.5-40.5 BPF, so BVISPL = 93.9794 dB. The tones are on
  // the 2 Hz bins of the 0.5 s Hann segments, whose leakage stops one bin away, so the band
  // edges cut nothing; 1e-6 dB covers the 10 significant digits of the CSV.
  std::ostringstream text;
  text.precision(10);
  text << "time [s],mic [Pa]\n";
  const double fs = 24000.0;
  for (int n = 0; n < 24000; ++n) {
    const double t = n / fs;
    double p = 0.0;
    for (const double f : {200.0, 1000.0, 5000.0}) {
      p += std::sqrt(2.0) * std::sin(2.0 * pi * f * t);
    }
    text << t << ',' << p << '\n';
  }
  MetricsRunOptions options;
  options.input = write(text.str());
  options.output_directory = folder_ / "out";
  options.blade_passage_frequency = 100.0;
  run_metrics(options);
  const std::string summary_text = read_text(folder_ / "out" / "summary.json");
  const std::vector<double> bvispl = json_numbers(summary_text, "BVISPL_dB");
  ASSERT_EQ(bvispl.size(), 1u);
  EXPECT_NEAR(bvispl[0], 93.9794, 1e-4);  // 20 log10(1 Pa / 20 µPa) printed to 4 decimals
  EXPECT_NEAR(bvispl[0], 20.0 * std::log10(1.0 / 20e-6), 1e-6);
  EXPECT_EQ(json_numbers(summary_text, "blade_passage_frequency_Hz"), (std::vector<double>{100.0}));
}

TEST_F(MetricsRunTest, BladePassageFrequencyAboveNyquistIsAnInputError) {
  MetricsRunOptions options;
  options.input = write_tones();
  options.output_directory = folder_ / "out";
  options.blade_passage_frequency = 400.0;  // 40.5 x 400 Hz = 16.2 kHz > 12 kHz
  try {
    run_metrics(options);
    ADD_FAILURE() << "a BVISPL band above Nyquist was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "--blade-passage-frequency");
  }
  EXPECT_FALSE(fs::exists(folder_ / "out"));
}

TEST_F(MetricsRunTest, WritesCertificationLimitAndMargin) {
  // 2000 kg, approach, 8.4.2: limit 109 - 3 log2(80000 / 2000) = 93.0342 EPNdB. The tones
  // give two records of PNLT = L + 20/3 (see WritesTheResultsFolder), D = 10 log10(2 x 0.5 s /
  // 10 s) = -10 dB and no band sharing, so EPNL = L - 3.3333 and the margin EPNL - limit.
  MetricsRunOptions options;
  options.input = write_tones();
  options.output_directory = folder_ / "out";
  options.certification = CertificationCheck{HelicopterLimitStandard::chapter_8_4_2,
                                             HelicopterProcedure::approach, 2000.0};
  run_metrics(options);
  const std::string summary_text = read_text(folder_ / "out" / "summary.json");
  const double limit = 109.0 - 3.0 * std::log2(80000.0 / 2000.0);
  const std::vector<double> limits = json_numbers(summary_text, "limit_EPNdB");
  ASSERT_EQ(limits.size(), 2u);
  // The limit is a closed form; 1e-9 EPNdB is round-off.
  EXPECT_NEAR(limits[0], limit, 1e-9);
  EXPECT_NEAR(limits[1], limit, 1e-9);
  const std::vector<double> margins = json_numbers(summary_text, "margin_EPNdB");
  ASSERT_EQ(margins.size(), 2u);
  // 0.01 dB: the PNLTM tolerance of WritesTheResultsFolder (side-lobe noy).
  EXPECT_NEAR(margins[0], 93.9794 - 10.0 / 3.0 - limit, 0.01);
  EXPECT_NEAR(margins[1], 73.9794 - 10.0 / 3.0 - limit, 0.01);
  EXPECT_NE(summary_text.find("\"procedure\": \"approach\""), std::string::npos);
  EXPECT_NE(summary_text.find("\"standard\": \"Annex 16 Vol. I 8.4.2\""), std::string::npos);
}

TEST_F(MetricsRunTest, WritesPnltmAdjustedToTheReferencePath) {
  // The tones of WritesTheResultsFolder heard over 300 m of the reference atmosphere itself,
  // referred to 150 m: every band gains a0 (300 m - 150 m) + 20 log10(2) (A36.9.3.2.1(b)
  // with a = a0). The 1 kHz band alone sets PNL (PNL = L there) and its neighbours keep
  // F >= 20 dB (C = 20/3), so delta1 is the 1 kHz band's gain; 0.01 dB for the side-lobe
  // noy, as in WritesTheResultsFolder.
  MetricsRunOptions options;
  options.input = write_tones();
  options.output_directory = folder_ / "out";
  ReferenceAdjustment adjustment;
  // SAE ARP 866A is the default (14 CFR 36 A36.7.2); this test takes the ISO 9613-1 option.
  EXPECT_EQ(adjustment.absorption, AbsorptionModel::arp866a);
  adjustment.absorption = AbsorptionModel::iso9613;
  adjustment.test = {certification_reference_atmosphere, 300.0};
  adjustment.reference.length = 150.0;
  options.reference_adjustment = adjustment;
  run_metrics(options);
  const std::string summary_text = read_text(folder_ / "out" / "summary.json");
  EXPECT_NE(summary_text.find("\"absorption\": \"iso9613\""), std::string::npos);
  const double gain = atmospheric_attenuation_coefficient(mid_band_frequency(0),
                                                          certification_reference_atmosphere) *
                          150.0 +
                      20.0 * std::log10(2.0);
  const std::vector<double> delta1 = json_numbers(summary_text, "delta1_dB");
  ASSERT_EQ(delta1.size(), 2u);
  EXPECT_NEAR(delta1[0], gain, 0.01);
  EXPECT_NEAR(delta1[1], gain, 0.01);
  const std::vector<double> pnltm = json_numbers(summary_text, "PNLTM_reference_PNdB");
  ASSERT_EQ(pnltm.size(), 2u);
  EXPECT_NEAR(pnltm[0], 93.9794 + 20.0 / 3.0 + gain, 0.01);
  EXPECT_EQ(json_numbers(summary_text, "reference_temperature_K"), (std::vector<double>{298.15}));
}

TEST_F(MetricsRunTest, WritesPnltmAdjustedWithArp866aAbsorption) {
  // As WritesPnltmAdjustedToTheReferencePath, with SAE ARP 866A selected: the
  // gain is a0 (300 m - 150 m) + 20 log10(2) with a0 the ARP 866A coefficient
  // of the 1 kHz band at 25 °C, 70 % (0.5833 dB/100 m, MetricsArp866a), and
  // summary.json names the model. 0.01 dB for the side-lobe noy, as there.
  MetricsRunOptions options;
  options.input = write_tones();
  options.output_directory = folder_ / "out";
  ReferenceAdjustment adjustment;
  adjustment.test = {certification_reference_atmosphere, 300.0};
  adjustment.reference.length = 150.0;
  adjustment.absorption = AbsorptionModel::arp866a;
  options.reference_adjustment = adjustment;
  run_metrics(options);
  const std::string summary_text = read_text(folder_ / "out" / "summary.json");
  const double gain =
      arp866a_attenuation_coefficient(0, certification_reference_atmosphere) * 150.0 +
      20.0 * std::log10(2.0);
  const std::vector<double> delta1 = json_numbers(summary_text, "delta1_dB");
  ASSERT_EQ(delta1.size(), 2u);
  EXPECT_NEAR(delta1[0], gain, 0.01);
  EXPECT_NEAR(delta1[1], gain, 0.01);
  EXPECT_NE(summary_text.find("\"absorption\": \"arp866a\""), std::string::npos);
}
