#include "rotornoise/flight/path_trim.hpp"

#include <stdexcept>
#include <string>

namespace rotornoise::flight {

namespace {

FlightCondition condition_at(const FlightPathPoint& point) {
  return {point.speed, point.flight_path_angle, point.acceleration, point.air_density};
}

}  // namespace

PathTrim trim_path(const HelicopterDefinition& helicopter,
                   const std::vector<FlightPathPoint>& points, const TrimSettings& settings,
                   std::span<const ThrustCorrections> corrections) {
  if (points.empty()) {
    throw std::invalid_argument("trim_path: the flight path has no points");
  }
  if (!corrections.empty() && corrections.size() != points.size()) {
    throw std::invalid_argument("trim_path: " + std::to_string(corrections.size()) +
                                " thrust corrections for " + std::to_string(points.size()) +
                                " points");
  }
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!(points[i].time > points[i - 1].time)) {
      throw std::invalid_argument("trim_path: times must increase strictly (point " +
                                  std::to_string(i) + ")");
    }
  }
  PathTrim path;
  path.points = points;
  path.trims.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const FlightCondition condition = condition_at(points[i]);
    const ThrustCorrections correction = corrections.empty() ? ThrustCorrections{} : corrections[i];
    TrimResult result =
        trim(helicopter, condition, settings,
             i == 0 || !path.trims.back().converged ? std::nullopt
                                                    : std::optional<TrimResult>(path.trims.back()),
             correction);
    if (!result.converged && i > 0) {
      // Retry from the hover-like guess.
      result = trim(helicopter, condition, settings, std::nullopt, correction);
    }
    for (LimitViolation& violation : check_limits(helicopter, result, points[i].time, i)) {
      path.flyability.violations.push_back(std::move(violation));
    }
    path.trims.push_back(std::move(result));
  }
  return path;
}

PathTrim trim_flyable_path(const HelicopterDefinition& helicopter,
                           const std::vector<FlightPathPoint>& points,
                           const TrimSettings& settings) {
  PathTrim path = trim_path(helicopter, points, settings);
  require_flyable(path.flyability);
  return path;
}

TrimHistories trim_histories(const PathTrim& path) {
  std::vector<double> times;
  for (const FlightPathPoint& point : path.points) {
    times.push_back(point.time);
  }
  const auto history = [&](auto value_of) {
    std::vector<double> values;
    for (const TrimResult& trim : path.trims) {
      values.push_back(value_of(trim));
    }
    return kinematics::TimeHistory(times, values);
  };
  TrimHistories h;
  h.main_pitch.mean = history([](const TrimResult& t) { return t.variables.main_collective; });
  h.main_pitch.cosine = history([](const TrimResult& t) { return t.variables.main_cyclic_cosine; });
  h.main_pitch.sine = history([](const TrimResult& t) { return t.variables.main_cyclic_sine; });
  h.main_flap.mean = history([](const TrimResult& t) { return t.loads.main_rotor.state.beta0; });
  h.main_flap.cosine = history([](const TrimResult& t) { return t.loads.main_rotor.state.beta1c; });
  h.main_flap.sine = history([](const TrimResult& t) { return t.loads.main_rotor.state.beta1s; });
  h.tail_pitch.mean = history([](const TrimResult& t) { return t.variables.tail_collective; });
  h.tail_flap.mean = history([](const TrimResult& t) { return t.loads.tail_rotor.state.beta0; });
  h.tail_flap.cosine = history([](const TrimResult& t) { return t.loads.tail_rotor.state.beta1c; });
  h.tail_flap.sine = history([](const TrimResult& t) { return t.loads.tail_rotor.state.beta1s; });
  h.fuselage_pitch = history([](const TrimResult& t) { return t.variables.pitch; });
  h.fuselage_roll = history([](const TrimResult& t) { return t.variables.roll; });
  h.engine_power = history([](const TrimResult& t) { return t.loads.engine_power; });
  return h;
}

kinematics::RotorMotionDefinition rotor_motion(const RotorDefinition& rotor,
                                               const kinematics::HarmonicControl& pitch,
                                               const kinematics::HarmonicControl& flap) {
  kinematics::RotorMotionDefinition motion;
  motion.blade_count = rotor.blade_count;
  motion.direction = kinematics::RotationDirection::counter_clockwise;  // about hub z
  motion.angular_speed = kinematics::TimeHistory(rotor.angular_speed);
  motion.hub_offset_body = rotor.hub_position_body;
  motion.hub_to_body = rotor.hub_to_body;
  motion.hinge_offset = rotor.hinge_offset;
  motion.pitch = pitch;
  motion.flap = flap;
  return motion;
}

}  // namespace rotornoise::flight
