#include "rotornoise/flight/flyability.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <utility>

#include "rotornoise/core/constants.hpp"

namespace rotornoise::flight {

namespace {

void check_range(std::vector<LimitViolation>& out, FlightLimit kind, const char* name, double value,
                 const ControlRange& range, double time, std::size_t index) {
  if (value >= range.min && value <= range.max) {
    return;
  }
  const double bound = value < range.min ? range.min : range.max;
  out.push_back({kind, name, "deg", radians_to_degrees(value), radians_to_degrees(bound),
                 radians_to_degrees(std::abs(value - bound)), time, index});
}

}  // namespace

std::string LimitViolation::describe() const {
  // ostringstream rather than string operator+: GCC 12 warns falsely (-Wrestrict) on the latter.
  std::ostringstream line;
  line << std::fixed << std::setprecision(2) << "t = " << time << " s (path point " << point_index
       << "): " << quantity;
  const std::string u = unit.empty() ? std::string() : std::string(" ").append(unit);
  switch (limit_kind) {
    case FlightLimit::engine_power:
      line << std::setprecision(1) << " " << value << u << " exceeds the available " << limit << u
           << " by " << excess << u << " (" << 100.0 * excess / limit << " %)";
      break;
    case FlightLimit::blade_loading:
      line << std::setprecision(4) << " C_T/sigma = " << value << " exceeds the limit " << limit
           << " by " << excess;
      break;
    case FlightLimit::trim_convergence:
      line << std::scientific << std::setprecision(2) << ": no converged trim (largest residual "
           << value << " of m g or m g R): the condition cannot be balanced";
      break;
    default:
      line << " " << value << u << " is beyond its " << (value < limit ? "minimum " : "maximum ")
           << limit << u << " by " << excess << u;
      break;
  }
  return line.str();
}

std::string FlyabilityReport::summary() const {
  if (flyable()) {
    return "flyable";
  }
  std::ostringstream text;
  for (std::size_t i = 0; i < violations.size(); ++i) {
    text << (i == 0 ? "" : "\n") << violations[i].describe();
  }
  return text.str();
}

std::vector<LimitViolation> check_limits(const HelicopterDefinition& helicopter,
                                         const TrimResult& trim, double time,
                                         std::size_t point_index) {
  std::vector<LimitViolation> out;
  if (!trim.converged) {
    // Without a trim the other numbers mean nothing: report only this.
    const double residual = std::max(trim.force_residual, trim.moment_residual);
    out.push_back(
        {FlightLimit::trim_convergence, "trim", "", residual, 0.0, residual, time, point_index});
    return out;
  }
  const double power = trim.loads.engine_power;
  if (power > helicopter.installed_power) {
    out.push_back({FlightLimit::engine_power, "engine power", "kW", power / 1e3,
                   helicopter.installed_power / 1e3, (power - helicopter.installed_power) / 1e3,
                   time, point_index});
  }
  const TrimVariables& v = trim.variables;
  const ControlLimits& limits = helicopter.limits;
  check_range(out, FlightLimit::main_collective, "main-rotor collective theta0", v.main_collective,
              limits.main_collective, time, point_index);
  check_range(out, FlightLimit::main_cyclic_cosine, "main-rotor lateral cyclic theta1c",
              v.main_cyclic_cosine, limits.main_lateral_cyclic, time, point_index);
  check_range(out, FlightLimit::main_cyclic_sine, "main-rotor longitudinal cyclic theta1s",
              v.main_cyclic_sine, limits.main_longitudinal_cyclic, time, point_index);
  check_range(out, FlightLimit::tail_collective, "tail-rotor collective", v.tail_collective,
              limits.tail_collective, time, point_index);
  if (helicopter.max_blade_loading > 0.0) {
    // The thrust the rotor carries: the fast model's with the free-wake
    // correction (thrust_corrections.hpp) it was trimmed with.
    const RotorDefinition& rotor = helicopter.main_rotor;
    const double carried = trim.loads.main_rotor.thrust + trim.thrust_corrections.main;
    const double tip_speed = rotor.tip_speed();
    const double loading =
        carried / (trim.condition.air_density * rotor.disk_area() * tip_speed * tip_speed) /
        rotor.solidity();
    if (loading > helicopter.max_blade_loading) {
      out.push_back({FlightLimit::blade_loading, "main-rotor blade loading", "", loading,
                     helicopter.max_blade_loading, loading - helicopter.max_blade_loading, time,
                     point_index});
    }
  }
  return out;
}

UnflyablePathError::UnflyablePathError(FlyabilityReport report)
    : SolverError(std::string("flight path not flyable:\n").append(report.summary())),
      report_(std::move(report)) {}

void require_flyable(const FlyabilityReport& report) {
  if (!report.flyable()) {
    throw UnflyablePathError(report);
  }
}

}  // namespace rotornoise::flight
