#include "io/observer_metrics_stage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rotornoise/metrics/helicopter_noise_limits.hpp"

namespace rotornoise::io {

std::vector<ObserverNoiseResult> write_observer_metrics(
    const std::filesystem::path& staging, const metrics::MetricsRunOptions& options,
    const std::vector<acoustics::Observer>& observers,
    const std::vector<acoustics::ObserverPressure>& pressures, JsonSummary& json) {
  std::vector<ObserverNoiseResult> noise;
  for (std::size_t i = 0; i < observers.size(); ++i) {
    const acoustics::Observer& observer = observers[i];
    // Each observer has its own time grid: one record each.
    metrics::PressureRecord record;
    record.observers = {observer.name};
    for (std::size_t k = 0; k < observer.grid.count; ++k) {
      record.time.push_back(observer.grid.time(k));
    }
    record.pressure = {pressures[i].total};
    record.sample_rate = 1.0 / observer.grid.step;
    metrics::MetricsRunOptions observer_options = options;
    observer_options.input = "observer_" + observer.name + ".csv";
    const std::vector<metrics::ObserverMetrics> results =
        metrics::record_metrics(record, observer_options);
    const std::filesystem::path folder = staging / "metrics" / observer.name;
    std::filesystem::create_directories(folder);
    metrics::write_metrics_files(folder, observer_options, record, results);

    const metrics::ObserverMetrics& result = results.front();
    RunSummary::ObserverNoise entry;
    entry.name = observer.name;
    entry.oaspl_max = *std::max_element(result.history.oaspl.begin(), result.history.oaspl.end());
    entry.la_max = result.exposure.la_max;
    entry.sel = result.exposure.sel;
    entry.sel_interval_complete = result.exposure.range.complete();
    if (result.epnl) {
      entry.epnl = result.epnl->epnl;
      entry.epnl_interval_complete = result.epnl->range.complete();
    }
    if (const auto& check = options.certification) {
      entry.limit = metrics::helicopter_noise_limit(check->standard, check->procedure,
                                                    check->maximum_take_off_mass);
    }
    const std::string key = "results.noise." + observer.name + ".";
    const double missing = std::numeric_limits<double>::quiet_NaN();  // null in JSON
    json.set(key + "OASPL_max_dB", entry.oaspl_max);
    json.set(key + "LAmax_dBA", entry.la_max);
    json.set(key + "SEL_dBA", entry.sel);
    json.set(key + "EPNL_EPNdB", entry.epnl.value_or(missing));
    json.set(key + "SEL_interval_complete", entry.sel_interval_complete);
    if (entry.epnl) {
      json.set(key + "EPNL_interval_complete", entry.epnl_interval_complete);
    }
    if (entry.limit) {
      json.set(key + "limit_EPNdB", *entry.limit);
      json.set(key + "margin_EPNdB", entry.epnl ? *entry.epnl - *entry.limit : missing);
    }
    noise.push_back({entry, result.history});
  }
  return noise;
}

}  // namespace rotornoise::io
