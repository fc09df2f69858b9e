#include "rotornoise/io/trim_case.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/error.hpp"
#include "rotornoise/io/csv_writer.hpp"

namespace rotornoise::io {
namespace {

const RotorPlacement& rotor_named(const CaseDefinition& definition, const std::string& name) {
  for (const RotorPlacement& rotor : definition.rotors) {
    if (rotor.name == name) {
      return rotor;
    }
  }
  throw std::logic_error("trim_case: no rotor named " + name);  // the parser checked
}

/// Station twist at r/R, linear between stations (as the blade mesh is built).
double twist_at(const geometry::BladeDefinition& blade, double r_over_radius) {
  const auto& stations = blade.stations;
  if (r_over_radius <= stations.front().r_over_radius) {
    return stations.front().twist;
  }
  for (std::size_t k = 1; k < stations.size(); ++k) {
    if (r_over_radius <= stations[k].r_over_radius) {
      const double weight = (r_over_radius - stations[k - 1].r_over_radius) /
                            (stations[k].r_over_radius - stations[k - 1].r_over_radius);
      return stations[k - 1].twist + weight * (stations[k].twist - stations[k - 1].twist);
    }
  }
  return stations.back().twist;
}

/// Blade-element geometry of a [[rotor]] for the trim model. Chord: thrust
/// weighted, c_T = integral c r^2 dr / integral r^2 dr over the blade
/// (Leishman 2006 §3.x, the chord of equal thrust at uniform inflow); twist:
/// the least-squares line through the stations' twist against r/R.
void fill_rotor(const RotorPlacement& placement, double start_time, double lock_number,
                flight::RotorDefinition& rotor) {
  const geometry::BladeDefinition& blade = placement.blade;
  const auto& stations = blade.stations;
  rotor.blade_count = placement.motion.blade_count;
  rotor.radius = blade.radius;
  rotor.root_cutout = stations.front().r_over_radius * blade.radius;
  rotor.angular_speed = placement.motion.angular_speed.value(start_time);
  rotor.hinge_offset = placement.motion.hinge_offset;
  rotor.hub_position_body = placement.motion.hub_offset_body;
  rotor.hub_to_body = placement.motion.hub_to_body;
  // Piecewise-linear chord times r^2, integrated exactly per interval by
  // Simpson's rule (the integrand is a cubic).
  double chord_moment = 0.0;
  double r2_integral = 0.0;
  for (std::size_t k = 1; k < stations.size(); ++k) {
    const double a = stations[k - 1].r_over_radius;
    const double b = stations[k].r_over_radius;
    const double ca = stations[k - 1].chord_over_radius;
    const double cb = stations[k].chord_over_radius;
    const double m = 0.5 * (a + b);
    chord_moment += (b - a) / 6.0 * (ca * a * a + 4.0 * 0.5 * (ca + cb) * m * m + cb * b * b);
    r2_integral += (b * b * b - a * a * a) / 3.0;
  }
  rotor.chord = chord_moment / r2_integral * blade.radius;
  double mean_r = 0.0;
  double mean_twist = 0.0;
  for (const geometry::BladeStation& station : stations) {
    mean_r += station.r_over_radius / static_cast<double>(stations.size());
    mean_twist += station.twist / static_cast<double>(stations.size());
  }
  double covariance = 0.0;
  double variance = 0.0;
  for (const geometry::BladeStation& station : stations) {
    covariance += (station.r_over_radius - mean_r) * (station.twist - mean_twist);
    variance += (station.r_over_radius - mean_r) * (station.r_over_radius - mean_r);
  }
  rotor.twist_rate = covariance / variance;
  // Lock number gamma = rho a c R^4 / I_beta (Leishman 2006 ch. 4), sea level.
  rotor.flap_inertia = flight::sea_level_density * rotor.lift_curve_slope * rotor.chord *
                       std::pow(rotor.radius, 4) / lock_number;
}

}  // namespace

flight::HelicopterDefinition trim_helicopter(const CaseDefinition& definition) {
  const HelicopterSettings& settings = definition.helicopter.value();
  flight::HelicopterDefinition helicopter = settings.parameters;
  fill_rotor(rotor_named(definition, settings.main_rotor), definition.time.start_time,
             settings.main_lock_number, helicopter.main_rotor);
  fill_rotor(rotor_named(definition, settings.tail_rotor), definition.time.start_time,
             settings.tail_lock_number, helicopter.tail_rotor);
  helicopter.validate();
  return helicopter;
}

std::vector<flight::FlightPathPoint> trim_points(const CaseDefinition& definition) {
  const kinematics::FlightPath& path = *definition.motion.flight_path()->path;
  const double start = definition.time.start_time;
  const double end = definition.time.end_time;
  const double interval = definition.helicopter.value().trim_interval;
  const auto count = static_cast<long>(std::ceil((end - start) / interval - 1e-9));
  std::vector<flight::FlightPathPoint> points;
  for (long k = 0; k <= count; ++k) {
    const double time = std::min(start + static_cast<double>(k) * interval, end);
    // The air velocity of the body is the path velocity less the wind.
    const Vec3 air_velocity = path.velocity(time) - definition.fluid.freestream_inertial;
    const double speed = norm(air_velocity);
    flight::FlightPathPoint point;
    point.time = time;
    point.speed = speed;
    point.flight_path_angle =
        speed > 0.0 ? std::asin(std::clamp(air_velocity.z / speed, -1.0, 1.0)) : 0.0;
    point.acceleration = speed > 0.0 ? dot(path.acceleration(time), air_velocity) / speed : 0.0;
    point.air_density = definition.fluid.density;
    if (points.empty() || time > points.back().time) {
      points.push_back(point);
    }
  }
  return points;
}

flight::PathTrim trim_flight_path(const CaseDefinition& definition,
                                  std::span<const flight::ThrustCorrections> corrections) {
  const flight::HelicopterDefinition helicopter = trim_helicopter(definition);
  flight::TrimSettings trim_settings;
  trim_settings.rotor = definition.helicopter.value().rotor_model;
  flight::PathTrim trim =
      flight::trim_path(helicopter, trim_points(definition), trim_settings, corrections);
  if (!trim.flyability.flyable()) {
    throw InputError(
        {definition.source_file.string(), 0, 0}, "flight_path",
        "a path this helicopter can fly; the trim finds:\n" + trim.flyability.summary());
  }
  return trim;
}

flight::PathTrim trim_case(CaseDefinition& definition) {
  flight::PathTrim trim = trim_flight_path(definition);
  apply_trim(definition, trim);
  return trim;
}

void apply_trim(CaseDefinition& definition, const flight::PathTrim& trim) {
  const HelicopterSettings& settings = definition.helicopter.value();
  const flight::TrimHistories histories = flight::trim_histories(trim);
  for (RotorPlacement& rotor : definition.rotors) {
    const bool main = rotor.name == settings.main_rotor;
    if (!main && rotor.name != settings.tail_rotor) {
      continue;
    }
    // Trim theta0 is the pitch at 0.75 R; the UVLM adds the station twist.
    const kinematics::HarmonicControl& pitch = main ? histories.main_pitch : histories.tail_pitch;
    rotor.motion.pitch = pitch;
    rotor.motion.pitch.mean = pitch.mean.shifted(-twist_at(rotor.blade, 0.75));
    rotor.motion.flap = main ? histories.main_flap : histories.tail_flap;
  }
  // Rotors that only enter the trim leave the case here.
  std::erase_if(definition.rotors, [](const RotorPlacement& rotor) { return !rotor.aerodynamics; });
  kinematics::FlightPathMotion motion = *definition.motion.flight_path();
  motion.pitch = histories.fuselage_pitch;
  motion.roll = histories.fuselage_roll;
  definition.motion = motion;
}

void write_trim_csv(const std::filesystem::path& path, const flight::PathTrim& trim) {
  CsvWriter csv(path,
                {{"time", "s"},
                 {"speed", "m/s"},
                 {"flight_path_angle", "deg"},
                 {"acceleration", "m/s^2"},
                 {"main_collective", "deg"},
                 {"main_cyclic_cos", "deg"},
                 {"main_cyclic_sin", "deg"},
                 {"tail_collective", "deg"},
                 {"pitch", "deg"},
                 {"roll", "deg"},
                 {"main_flap_mean", "deg"},
                 {"main_flap_cos", "deg"},
                 {"main_flap_sin", "deg"},
                 {"engine_power", "kW"},
                 {"force_residual", "m g"},
                 {"moment_residual", "m g R"},
                 {"iterations", "-"},
                 {"main_thrust_fast_model", "N"},
                 {"main_thrust_correction", "N"},
                 {"tail_thrust_fast_model", "N"},
                 {"tail_thrust_correction", "N"},
                 {"fin_side_force", "N"}},
                std::vector<std::string>{
                    "quasi-steady trims along the flight path (flight/trim.hpp), interpolated "
                    "linearly in time for the run",
                    "controls: blade pitch at 0.75 R; attitude relative to the level track "
                    "frame (pitch nose up, roll about body x aft)",
                    "thrust corrections: the free wake's revolution-mean thrust less the fast "
                    "model's, added in the trim's balance (io/free_wake_trim.hpp; 0 without "
                    "free_wake_trim_iterations)",
                    "fin side force: along body y, positive to starboard (flight/vertical_fin.hpp; "
                    "0 without fin_area)"});
  for (std::size_t k = 0; k < trim.points.size(); ++k) {
    const flight::FlightPathPoint& point = trim.points[k];
    const flight::TrimResult& result = trim.trims[k];
    const flight::TrimVariables& v = result.variables;
    const auto& flap = result.loads.main_rotor.state;
    const std::array<double, 22> row{point.time,
                                     point.speed,
                                     radians_to_degrees(point.flight_path_angle),
                                     point.acceleration,
                                     radians_to_degrees(v.main_collective),
                                     radians_to_degrees(v.main_cyclic_cosine),
                                     radians_to_degrees(v.main_cyclic_sine),
                                     radians_to_degrees(v.tail_collective),
                                     radians_to_degrees(v.pitch),
                                     radians_to_degrees(v.roll),
                                     radians_to_degrees(flap.beta0),
                                     radians_to_degrees(flap.beta1c),
                                     radians_to_degrees(flap.beta1s),
                                     1e-3 * result.loads.engine_power,
                                     result.force_residual,
                                     result.moment_residual,
                                     static_cast<double>(result.iterations),
                                     result.loads.main_rotor.thrust,
                                     result.thrust_corrections.main,
                                     result.loads.tail_rotor.thrust,
                                     result.thrust_corrections.tail,
                                     result.loads.fin_force_body.y};
    csv.write_row(row);
  }
  csv.close();
}

}  // namespace rotornoise::io
