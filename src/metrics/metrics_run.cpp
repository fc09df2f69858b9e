#include "rotornoise/metrics/metrics_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rotornoise/core/error.hpp"
#include "rotornoise/core/version.hpp"
#include "rotornoise/io/csv_writer.hpp"
#include "rotornoise/io/output_directory.hpp"
#include "rotornoise/io/summary_json.hpp"
#include "rotornoise/metrics/blade_vortex_interaction.hpp"
#include "rotornoise/metrics/frequency_weighting.hpp"
#include "rotornoise/metrics/perceived_noise.hpp"
#include "rotornoise/metrics/pressure_csv.hpp"
#include "rotornoise/metrics/third_octave_bands.hpp"

namespace rotornoise::metrics {
namespace {

constexpr double not_available = std::numeric_limits<double>::quiet_NaN();  // null in JSON

void check_settings(const MetricsRunOptions& options, const PressureRecord& record) {
  const MetricsSettings& settings = options.settings;
  const double duration = static_cast<double>(record.time.size()) / record.sample_rate;
  const double sample = 1.0 / record.sample_rate;
  const auto check = [&](bool ok, const char* key, const std::string& expected) {
    if (!ok) {
      throw InputError({}, key, expected);
    }
  };
  const std::string range = " between " + std::to_string(2.0 * sample) + " s and the record's " +
                            std::to_string(duration) + " s";
  check(settings.history.window_duration >= 2.0 * sample &&
            settings.history.window_duration <= duration,
        "--window", "expected a window duration" + range);
  check(settings.history.hop >= sample, "--hop",
        "expected a hop of at least one sample (" + std::to_string(sample) + " s)");
  check(settings.segment_duration >= 2.0 * sample && settings.segment_duration <= duration,
        "--segment", "expected a Welch segment duration" + range);
  check(settings.overlap >= 0.0 && settings.overlap < 1.0, "--overlap",
        "expected an overlap fraction in [0, 1)");
  if (options.blade_passage_frequency) {
    // BVISPL integrates up to 40.5 BPF (blade_vortex_interaction.hpp), which must not pass the
    // last bin of the Welch spectrum, (N / 2) fs / N for segments of N samples.
    const auto segment = std::lround(settings.segment_duration * record.sample_rate);
    const double last_bin =
        static_cast<double>(segment / 2) * record.sample_rate / static_cast<double>(segment);
    const double highest = last_bin / (bvispl_last_harmonic + 0.5);
    check(*options.blade_passage_frequency > 0.0 && *options.blade_passage_frequency <= highest,
          "--blade-passage-frequency",
          "expected a frequency above 0 Hz whose 40.5th multiple is below the Nyquist "
          "frequency, at most " +
              std::to_string(highest) + " Hz");
  }
  if (options.certification) {
    check(options.certification->maximum_take_off_mass > 0.0, "--mass",
          "expected a positive maximum take-off mass in kg");
  }
  if (const auto& adjustment = options.reference_adjustment) {
    const Atmosphere& air = adjustment->test.air;
    check(air.temperature > 0.0, "--test-temperature", "expected a temperature above 0 K");
    check(air.relative_humidity >= 0.0 && air.relative_humidity <= 100.0, "--test-humidity",
          "expected a relative humidity in 0..100 %");
    check(air.pressure > 0.0, "--test-pressure", "expected a pressure above 0 Pa");
    check(adjustment->test.length > 0.0, "--test-path", "expected a path length above 0 m");
    check(adjustment->reference.length > 0.0, "--reference-path",
          "expected a path length above 0 m");
  }
}

std::string_view procedure_name(HelicopterProcedure procedure) {
  switch (procedure) {
    case HelicopterProcedure::take_off:
      return "takeoff";
    case HelicopterProcedure::overflight:
      return "overflight";
    case HelicopterProcedure::approach:
      return "approach";
  }
  return "";
}

/// A summary key part for an observer: its name with '.' (the key separator) replaced.
std::string key_part(std::string name) {
  std::replace(name.begin(), name.end(), '.', '_');
  return name;
}

void write_history(const std::filesystem::path& path, const PressureRecord& record,
                   const std::vector<ObserverMetrics>& results) {
  const bool has_pnl = !results.front().perceived.empty();
  std::vector<io::CsvColumn> columns{{"time", "s"}};
  for (const std::string& name : record.observers) {
    columns.push_back({name + " OASPL", "dB"});
    columns.push_back({name + " OASPL_A", "dBA"});
    if (has_pnl) {
      columns.push_back({name + " PNL", "PNdB"});
      columns.push_back({name + " PNLT", "PNdB"});
    }
  }
  const std::vector<std::string> comments{
      "rotornoise metrics: level history; levels re 20 uPa, records of the window length",
      "time is the centre of each record from the first sample of " + record.observers.front()};
  io::CsvWriter csv(path, columns, comments);
  const LevelHistory& first = results.front().history;
  std::vector<double> row;
  for (std::size_t k = 0; k < first.time.size(); ++k) {
    row.assign({record.time.front() + first.time[k]});
    for (const ObserverMetrics& result : results) {
      row.push_back(result.history.oaspl[k]);
      row.push_back(result.history.oaspl_a[k]);
      if (has_pnl) {
        row.push_back(result.perceived[k].pnl);
        row.push_back(result.perceived[k].pnlt);
      }
    }
    csv.write_row(row);
  }
  csv.close();
}

void write_spectrum(const std::filesystem::path& path, const PressureRecord& record,
                    const std::vector<ObserverMetrics>& results) {
  std::vector<io::CsvColumn> columns{{"frequency", "Hz"}};
  for (const std::string& name : record.observers) {
    columns.push_back({name + " PSD", "Pa^2/Hz"});
    columns.push_back({name + " SPL", "dB"});
  }
  const std::vector<std::string> comments{
      "rotornoise metrics: Welch narrowband spectrum, one-sided; SPL is the power per bin re "
      "20 uPa"};
  io::CsvWriter csv(path, columns, comments);
  std::vector<std::vector<double>> bin_levels;
  for (const ObserverMetrics& result : results) {
    bin_levels.push_back(result.spectrum.bin_levels());
  }
  std::vector<double> row;
  const NarrowbandSpectrum& first = results.front().spectrum;
  for (std::size_t k = 0; k < first.density.size(); ++k) {
    row.assign({first.frequency(k)});
    for (std::size_t i = 0; i < results.size(); ++i) {
      row.push_back(results[i].spectrum.density[k]);
      row.push_back(bin_levels[i][k]);
    }
    csv.write_row(row);
  }
  csv.close();
}

void write_bands(const std::filesystem::path& path, const PressureRecord& record,
                 const std::vector<ObserverMetrics>& results) {
  std::vector<io::CsvColumn> columns{
      {"band", "-"}, {"frequency", "Hz"}, {"nominal_frequency", "Hz"}};
  for (const std::string& name : record.observers) {
    columns.push_back({name + " SPL", "dB"});
    columns.push_back({name + " SPL_A", "dBA"});
  }
  const std::vector<std::string> comments{
      "rotornoise metrics: one-third-octave bands (IEC 61260-1 base 10) of the whole record",
      "band k has the exact mid-band frequency 1000 Hz * 10^(k/10)"};
  io::CsvWriter csv(path, columns, comments);
  const LevelHistory& history = results.front().history;
  std::vector<double> row;
  for (int band = history.first_band; band <= history.last_band; ++band) {
    const double f = mid_band_frequency(band);
    row.assign({static_cast<double>(band), f, nominal_mid_band_frequency(band)});
    for (const ObserverMetrics& result : results) {
      const double level = result.band_levels[static_cast<std::size_t>(band - history.first_band)];
      row.push_back(level);
      row.push_back(level + a_weighting_db(f));
    }
    csv.write_row(row);
  }
  csv.close();
}

void write_summary(const std::filesystem::path& path, const MetricsRunOptions& options,
                   const PressureRecord& record, const std::vector<ObserverMetrics>& results) {
  io::JsonSummary json;
  json.set("rotornoise.version", version_string);
  json.set("input.file", options.input.string());
  json.set("input.sample_rate_Hz", record.sample_rate);
  json.set("input.samples", record.time.size());
  const MetricsSettings& s = options.settings;
  json.set("settings.window_s", s.history.window_duration);
  json.set("settings.hop_s", results.front().history.record_step);
  json.set("settings.history_window", std::string(window_name(s.history.window)));
  json.set("settings.segment_s", s.segment_duration);
  json.set("settings.overlap", s.overlap);
  json.set("settings.spectrum_window", std::string(window_name(s.spectrum_window)));
  json.set("settings.tone_correction_from", s.tone_start == ToneCorrectionStart::band_50_hz
                                                ? "50 Hz (helicopter)"
                                                : "80 Hz (aeroplane)");
  if (options.blade_passage_frequency) {
    json.set("settings.blade_passage_frequency_Hz", *options.blade_passage_frequency);
  }
  if (const auto& check = options.certification) {
    json.set("certification.standard", check->standard == HelicopterLimitStandard::chapter_8_4_1
                                           ? "Annex 16 Vol. I 8.4.1"
                                           : "Annex 16 Vol. I 8.4.2");
    json.set("certification.procedure", procedure_name(check->procedure));
    json.set("certification.maximum_take_off_mass_kg", check->maximum_take_off_mass);
  }
  if (const auto& adjustment = options.reference_adjustment) {
    const auto set_path = [&](const std::string& key, const PropagationPath& propagation) {
      json.set(key + "temperature_K", propagation.air.temperature);
      json.set(key + "relative_humidity_percent", propagation.air.relative_humidity);
      json.set(key + "pressure_Pa", propagation.air.pressure);
      json.set(key + "path_m", propagation.length);
    };
    set_path("reference_adjustment.test_", adjustment->test);
    set_path("reference_adjustment.reference_", adjustment->reference);
    json.set("reference_adjustment.absorption", absorption_model_name(adjustment->absorption));
  }
  for (std::size_t i = 0; i < results.size(); ++i) {
    const ObserverMetrics& result = results[i];
    const std::string key = "observers." + key_part(record.observers[i]) + ".";
    const auto time_of = [&](std::size_t k) {
      return record.time.front() + result.history.time[k];
    };
    json.set(key + "name", record.observers[i]);
    json.set(key + "OASPL_max_dB",
             *std::max_element(result.history.oaspl.begin(), result.history.oaspl.end()));
    json.set(key + "LAmax_dBA", result.exposure.la_max);
    json.set(key + "LAmax_time_s", time_of(result.exposure.range.maximum));
    json.set(key + "SEL_dBA", result.exposure.sel);
    json.set(key + "SEL_from_s", time_of(result.exposure.range.first));
    json.set(key + "SEL_to_s", time_of(result.exposure.range.last));
    // False: the record cuts the 10 dB-down interval short (RecordRange), so
    // the level summed over it is a lower bound.
    json.set(key + "SEL_interval_complete", result.exposure.range.complete());
    const bool has_epnl = result.epnl.has_value();
    const EffectivePerceivedNoise e = has_epnl ? *result.epnl : EffectivePerceivedNoise{};
    const auto value = [&](double v) { return has_epnl ? v : not_available; };
    json.set(key + "PNLTM_PNdB", value(e.pnltm));
    json.set(key + "PNLTM_time_s", has_epnl ? time_of(e.range.maximum) : not_available);
    json.set(key + "tone_correction_at_PNLTM_dB",
             has_epnl ? result.perceived[e.range.maximum].tone_correction : not_available);
    json.set(key + "band_sharing_adjustment_dB", value(e.band_sharing_adjustment));
    json.set(key + "duration_correction_dB", value(e.duration_correction));
    json.set(key + "EPNL_EPNdB", value(e.epnl));
    if (has_epnl) {
      json.set(key + "EPNL_interval_complete", e.range.complete());
    }
    if (options.blade_passage_frequency) {
      json.set(key + "BVISPL_dB",
               bvi_sound_pressure_level(result.spectrum, *options.blade_passage_frequency));
    }
    if (const auto& check = options.certification) {
      const double limit =
          helicopter_noise_limit(check->standard, check->procedure, check->maximum_take_off_mass);
      json.set(key + "limit_EPNdB", limit);
      json.set(key + "margin_EPNdB", value(e.epnl - limit));
    }
    if (const auto& adjustment = options.reference_adjustment) {
      ReferencePnltm adjusted;
      if (has_epnl) {
        const auto offset =
            static_cast<std::size_t>(epnl_first_band_index - result.history.first_band);
        const std::vector<double>& bands = result.history.band_levels[e.range.maximum];
        adjusted = reference_pnltm(std::span<const double>(bands.data() + offset, epnl_band_count),
                                   e.pnltm, adjustment->test, adjustment->reference, s.tone_start,
                                   adjustment->absorption);
      }
      json.set(key + "PNLTM_reference_PNdB", value(adjusted.record.pnlt));
      json.set(key + "delta1_dB", value(adjusted.delta1));
    }
  }
  json.write(path);
}

}  // namespace

std::vector<ObserverMetrics> record_metrics(const PressureRecord& record,
                                            const MetricsRunOptions& options) {
  check_settings(options, record);
  std::vector<ObserverMetrics> results;
  for (const std::vector<double>& pressure : record.pressure) {
    results.push_back(observer_metrics(pressure, record.sample_rate, options.settings));
  }
  return results;
}

void write_metrics_files(const std::filesystem::path& directory, const MetricsRunOptions& options,
                         const PressureRecord& record,
                         const std::vector<ObserverMetrics>& results) {
  write_history(directory / "metrics.csv", record, results);
  write_spectrum(directory / "spectrum.csv", record, results);
  write_bands(directory / "bands.csv", record, results);
  write_summary(directory / "summary.json", options, record, results);
}

MetricsRunSummary run_metrics(const MetricsRunOptions& options) {
  const PressureRecord record = read_pressure_csv(options.input);
  const std::vector<ObserverMetrics> results = record_metrics(record, options);
  io::OutputDirectory output(options.output_directory, options.force);
  write_metrics_files(output.staging_path(), options, record, results);
  output.commit();

  MetricsRunSummary summary;
  summary.output_directory = std::filesystem::absolute(output.final_path());
  summary.observers = record.observers.size();
  summary.records = results.front().history.time.size();
  summary.sample_rate = record.sample_rate;
  return summary;
}

}  // namespace rotornoise::metrics
