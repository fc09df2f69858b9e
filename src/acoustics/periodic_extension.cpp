#include "rotornoise/acoustics/periodic_extension.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotornoise::acoustics {
namespace {

// The uniform step of the recorded times, after the preconditions.
double checked_step(const CompactSourceHistory& recorded, const PeriodicExtension& extension) {
  const std::vector<double>& times = recorded.source_times();
  const std::size_t n = times.size();
  if (extension.period_steps == 0) {
    throw std::invalid_argument("periodic extension: the period must be at least one step");
  }
  if (n < extension.period_steps + 1) {
    throw std::invalid_argument("periodic extension: " + std::to_string(n) +
                                " recorded steps, expected at least one period plus one (" +
                                std::to_string(extension.period_steps + 1) + ")");
  }
  const double step = (times.back() - times.front()) / static_cast<double>(n - 1);
  for (std::size_t k = 1; k < n; ++k) {
    if (std::abs(times[k] - times[k - 1] - step) > 1e-9 * step) {
      throw std::invalid_argument("periodic extension: the recorded times are not uniform");
    }
  }
  return step;
}

// Whole steps needed to reach `distance` (s) from a recorded end; the 1e-9
// step slack keeps a bound that is a whole number of steps away from adding
// a step for round-off.
std::size_t steps_to_cover(double distance, double step) {
  return distance > 0.0 ? static_cast<std::size_t>(std::ceil(distance / step - 1e-9)) : 0;
}

}  // namespace

CompactSourceHistory extend_by_last_period(const CompactSourceHistory& recorded,
                                           const PeriodicExtension& extension) {
  const double step = checked_step(recorded, extension);
  const std::vector<double>& times = recorded.source_times();
  const auto n = static_cast<long>(times.size());
  const auto period = static_cast<long>(extension.period_steps);
  const auto before = static_cast<long>(steps_to_cover(times.front() - extension.start, step));
  const auto after = static_cast<long>(steps_to_cover(extension.end - times.back(), step));

  std::vector<double> extended_times;
  extended_times.reserve(static_cast<std::size_t>(before + n + after));
  for (long j = before; j >= 1; --j) {
    extended_times.push_back(times.front() - static_cast<double>(j) * step);
  }
  extended_times.insert(extended_times.end(), times.begin(), times.end());
  for (long j = 1; j <= after; ++j) {
    extended_times.push_back(times.back() + static_cast<double>(j) * step);
  }
  std::vector<std::string> names;
  for (std::size_t e = 0; e < recorded.element_count(); ++e) {
    names.push_back(recorded.element_name(e));
  }
  CompactSourceHistory extended(std::move(extended_times), recorded.element_count(),
                                std::move(names));
  for (long r = -before; r < n + after; ++r) {
    // The recorded sample r maps to: itself, or its image in the last period.
    long periods = 0;
    if (r >= n) {
      periods = -((r - (n - 1) + period - 1) / period);
    } else if (r < 0) {
      periods = (n - period - r + period - 1) / period;
    }
    const long source = r + periods * period;
    const Vec3 shift =
        (-static_cast<double>(periods * period) * step) * extension.velocity_inertial;
    for (std::size_t e = 0; e < recorded.element_count(); ++e) {
      const CompactSourceState& from = recorded.state(static_cast<std::size_t>(source), e);
      CompactSourceState& to = extended.state(static_cast<std::size_t>(r + before), e);
      to.position = from.position + shift;
      to.volume = from.volume;
      to.load = from.load;
    }
  }
  return extended;
}

PeriodicityMismatch periodicity_mismatch(const CompactSourceHistory& recorded,
                                         const PeriodicExtension& extension) {
  const double step = checked_step(recorded, extension);
  const std::size_t last = recorded.time_count() - 1;
  const std::size_t earlier = last - extension.period_steps;
  const Vec3 shift =
      (static_cast<double>(extension.period_steps) * step) * extension.velocity_inertial;
  PeriodicityMismatch mismatch;
  double largest_load = 0.0;
  for (std::size_t k = earlier + 1; k <= last; ++k) {
    for (std::size_t e = 0; e < recorded.element_count(); ++e) {
      largest_load = std::max(largest_load, norm(recorded.state(k, e).load));
    }
  }
  double change_squared = 0.0;
  double load_squared = 0.0;
  Vec3 total_now;
  Vec3 total_before;
  for (std::size_t e = 0; e < recorded.element_count(); ++e) {
    const CompactSourceState& now = recorded.state(last, e);
    const CompactSourceState& before = recorded.state(earlier, e);
    mismatch.load = std::max(mismatch.load, norm(now.load - before.load));
    mismatch.position = std::max(mismatch.position, norm(now.position - before.position - shift));
    change_squared += dot(now.load - before.load, now.load - before.load);
    load_squared += dot(now.load, now.load);
    total_now += now.load;
    total_before += before.load;
  }
  mismatch.load = largest_load > 0.0 ? mismatch.load / largest_load : 0.0;
  mismatch.load_rms = load_squared > 0.0 ? std::sqrt(change_squared / load_squared) : 0.0;
  mismatch.total_load =
      norm(total_now) > 0.0 ? norm(total_now - total_before) / norm(total_now) : 0.0;
  return mismatch;
}

}  // namespace rotornoise::acoustics
