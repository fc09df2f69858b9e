#include "rotornoise/io/free_wake_trim.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "io/rotor_hub_loads.hpp"
#include "rotornoise/aero/uvlm_solver.hpp"
#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/error.hpp"
#include "rotornoise/core/progress_line.hpp"
#include "rotornoise/io/trim_case.hpp"
#include "rotornoise/io/uvlm_run.hpp"

namespace rotornoise::io {
namespace {

/// One rotor's thrust at every step of a pass.
struct ThrustRecord {
  std::string name;
  double revolution = 0.0;  ///< s, at the start time
  std::vector<double> time;
  std::vector<double> thrust;

  /// Mean over the revolution centred on `time`, moved inside [from, to]
  /// (to: the last step's time; check_free_wake_trim makes the revolution
  /// hold at least 4 steps and end - from at least a revolution).
  double revolution_mean(double centre, double from, double to, double time_step) const {
    const double begin = std::clamp(centre - 0.5 * revolution, from, to - revolution);
    const double end = begin + revolution;
    double sum = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < time.size(); ++k) {
      // Half-open, so that a revolution of whole steps counts each azimuth
      // once; the half step keeps a step time that rounds onto `begin` out.
      if (time[k] > begin + 0.5 * time_step && time[k] <= end + 0.5 * time_step) {
        sum += thrust[k];
        ++count;
      }
    }
    return sum / static_cast<double>(count);
  }
};

/// Runs `definition` (trimmed) through and records the thrust of its rotors
/// (those with aerodynamics), with a progress line on `progress` if not null.
std::vector<ThrustRecord> free_wake_thrust(const CaseDefinition& definition,
                                           const backends::Backend& backend,
                                           const std::string& label, std::ostream* progress) {
  aero::UvlmSolver solver(make_uvlm_problem(definition), backend);
  ProgressLine line(label, solver.total_steps(), progress != nullptr ? *progress : std::cout,
                    progress != nullptr);
  std::vector<RotorHubLoads> meters;
  std::vector<ThrustRecord> records;
  for (std::size_t r = 0, first = definition.surfaces.size(); r < definition.rotors.size(); ++r) {
    const RotorPlacement& rotor = definition.rotors[r];
    meters.emplace_back(definition, r, first);
    ThrustRecord record;
    record.name = rotor.name;
    record.revolution = 2.0 * pi / rotor.motion.angular_speed.value(definition.time.start_time);
    records.push_back(record);
    first += static_cast<std::size_t>(rotor.motion.blade_count);
  }
  while (solver.steps_done() < solver.total_steps()) {
    solver.advance();
    for (std::size_t r = 0; r < meters.size(); ++r) {
      records[r].time.push_back(solver.time());
      records[r].thrust.push_back(meters[r].at(solver).force_hub.z);
    }
    line.update(solver.steps_done());
  }
  line.finish();
  return records;
}

const ThrustRecord* record_named(const std::vector<ThrustRecord>& records,
                                 const std::string& name) {
  for (const ThrustRecord& record : records) {
    if (record.name == name) {
      return &record;
    }
  }
  return nullptr;  // the rotor only enters the trim
}

/// The longest revolution of the rotors with aerodynamics, at the start.
double longest_revolution(const CaseDefinition& definition) {
  double longest = 0.0;
  for (const RotorPlacement& rotor : definition.rotors) {
    if (rotor.aerodynamics) {
      longest = std::max(longest,
                         2.0 * pi / rotor.motion.angular_speed.value(definition.time.start_time));
    }
  }
  return longest;
}

/// When the free wake's thrust can be read: once every rotor's wake is cut,
/// at the age the solver cuts it (make_uvlm_problem: the smaller of [wake]
/// cutoff_age and cutoff_revolutions revolutions at t = 0). Infinite for a
/// wake that is never cut.
double settled_time(const CaseDefinition& definition) {
  double age = 0.0;
  for (const RotorPlacement& rotor : definition.rotors) {
    if (rotor.aerodynamics) {
      age = std::max(
          age, std::min(definition.wake.cutoff_age, definition.wake.cutoff_revolutions * 2.0 * pi /
                                                        rotor.motion.angular_speed.value(0.0)));
    }
  }
  return definition.time.start_time + age;
}

}  // namespace

void check_free_wake_trim(const CaseDefinition& definition) {
  if (!definition.helicopter || definition.helicopter->free_wake_trim_iterations == 0) {
    return;
  }
  const SourceLocation where{definition.source_file.string(), 0, 0};
  const char* key = "helicopter.free_wake_trim_iterations";
  const double settled = settled_time(definition);
  if (!std::isfinite(settled)) {
    throw InputError(where, key,
                     "a [wake] cutoff_revolutions or cutoff_age: the free wake's thrust is read "
                     "once its oldest rows are cut off, and this wake is never cut");
  }
  const double revolution = longest_revolution(definition);
  char text[256];
  if (definition.time.end_time - settled < revolution) {
    std::snprintf(text, sizeof text,
                  "a run of at least the wake cut-off plus one revolution (%.6g s from the "
                  "start), got %.6g s",
                  settled - definition.time.start_time + revolution,
                  definition.time.end_time - definition.time.start_time);
    throw InputError(where, key, text);
  }
  for (const RotorPlacement& rotor : definition.rotors) {
    // The thrust is averaged over a revolution's steps: some must fall in it.
    const double steps = 2.0 * pi / rotor.motion.angular_speed.value(definition.time.start_time) /
                         definition.time.time_step;
    if (rotor.aerodynamics && steps < 4.0) {
      std::snprintf(text, sizeof text,
                    "at least 4 time steps a revolution of each rotor to average its thrust "
                    "over, got %.3g for rotor '%s'",
                    steps, rotor.name.c_str());
      throw InputError(where, key, text);
    }
  }
}

FreeWakeTrim refine_trim_with_free_wake(const CaseDefinition& untrimmed, flight::PathTrim trim,
                                        const backends::Backend& backend, int passes,
                                        std::ostream* progress) {
  check_free_wake_trim(untrimmed);
  const HelicopterSettings& settings = untrimmed.helicopter.value();
  const aero::TimeStepping& time = untrimmed.time;
  const double settled = settled_time(untrimmed);
  const double weight = trim_helicopter(untrimmed).weight();

  FreeWakeTrim result;
  for (int pass = 0; pass < passes; ++pass) {
    const auto start = std::chrono::steady_clock::now();
    CaseDefinition trimmed = untrimmed;
    apply_trim(trimmed, trim);
    const std::vector<ThrustRecord> records = free_wake_thrust(
        trimmed, backend,
        "free-wake trim pass " + std::to_string(pass + 1) + " of " + std::to_string(passes),
        progress);
    const ThrustRecord* main = record_named(records, settings.main_rotor);
    const ThrustRecord* tail = record_named(records, settings.tail_rotor);
    FreeWakeTrimPass report;
    std::vector<flight::ThrustCorrections> corrections(trim.points.size());
    for (std::size_t k = 0; k < trim.points.size(); ++k) {
      const flight::TrimResult& old = trim.trims[k];
      // T_free_wake - T_fast at the controls of this pass.
      const auto correction = [&](const ThrustRecord* record, double fast, double balanced) {
        const double free_wake = record->revolution_mean(trim.points[k].time, settled,
                                                         record->time.back(), time.time_step);
        report.largest_thrust_mismatch = std::max(report.largest_thrust_mismatch,
                                                  std::abs(free_wake - fast - balanced) / weight);
        return free_wake - fast;
      };
      if (main != nullptr) {
        corrections[k].main =
            correction(main, old.loads.main_rotor.thrust, old.thrust_corrections.main);
      }
      if (tail != nullptr) {
        corrections[k].tail =
            correction(tail, old.loads.tail_rotor.thrust, old.thrust_corrections.tail);
      }
    }
    trim = trim_flight_path(untrimmed, corrections);
    report.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.passes.push_back(report);
    if (progress != nullptr) {
      char line[160];
      std::snprintf(line, sizeof line,
                    "free-wake trim pass %d of %d: largest thrust mismatch %.4g of the weight "
                    "(%.1f s)\n",
                    pass + 1, passes, report.largest_thrust_mismatch, report.wall_time_s);
      *progress << line << std::flush;
    }
  }
  result.trim = std::move(trim);
  return result;
}

}  // namespace rotornoise::io
