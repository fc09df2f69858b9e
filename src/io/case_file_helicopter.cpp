// The [helicopter] table of a case file (docs/case-format.md): what the trim
// needs besides the rotors' [[rotor]] tables and the [flight_path].
#include <cmath>
#include <string>

#include "io/case_file_sections.hpp"
#include "rotornoise/core/constants.hpp"

namespace rotornoise::io::detail {
namespace {

/// [min, max] in degrees -> radians; min < max.
flight::ControlRange read_range(const TableReader& table, std::string_view key,
                                flight::ControlRange fallback) {
  const auto values = table.numbers(key, "deg");
  if (!values) {
    return fallback;
  }
  if (values->size() != 2 || !((*values)[0] < (*values)[1])) {
    table.fail(key, "expected [min, max] in degrees with min < max");
  }
  return {degrees_to_radians((*values)[0]), degrees_to_radians((*values)[1])};
}

const RotorPlacement& named_rotor(const TableReader& table, std::string_view key,
                                  const std::vector<RotorPlacement>& rotors) {
  const std::string name = table.required(key, table.string(key));
  for (const RotorPlacement& rotor : rotors) {
    if (rotor.name == name) {
      if (rotor.motion.direction != kinematics::RotationDirection::counter_clockwise) {
        table.fail(key,
                   "expected a counter-clockwise rotor (about its hub z axis): the trim "
                   "model turns both rotors that way (a tail rotor with its hub z to "
                   "starboard then has its advancing side down)");
      }
      return rotor;
    }
  }
  table.fail(key, "expected the name of a [[rotor]] table, got \"" + name + "\"");
}

}  // namespace

std::optional<HelicopterSettings> read_helicopter(const TableReader& root,
                                                  const std::vector<RotorPlacement>& rotors) {
  const auto table = root.table("helicopter", {"main_rotor",
                                               "tail_rotor",
                                               "mass",
                                               "center_of_gravity",
                                               "drag_area",
                                               "side_drag_area",
                                               "vertical_drag_area",
                                               "installed_power",
                                               "transmission_efficiency",
                                               "max_blade_loading",
                                               "fin_area",
                                               "fin_position",
                                               "fin_incidence",
                                               "fin_lift_curve_slope",
                                               "fin_max_lift_coefficient",
                                               "lift_curve_slope",
                                               "profile_drag",
                                               "profile_drag_alpha2",
                                               "induced_power_factor",
                                               "main_lock_number",
                                               "tail_lock_number",
                                               "main_collective_limits",
                                               "main_lateral_cyclic_limits",
                                               "main_longitudinal_cyclic_limits",
                                               "tail_collective_limits",
                                               "trim_interval",
                                               "inflow",
                                               "free_wake_trim_iterations"});
  if (!table) {
    return std::nullopt;
  }
  HelicopterSettings settings;
  settings.main_rotor = named_rotor(*table, "main_rotor", rotors).name;
  settings.tail_rotor = named_rotor(*table, "tail_rotor", rotors).name;
  if (settings.main_rotor == settings.tail_rotor) {
    table->fail("tail_rotor", "expected a rotor other than the main rotor");
  }
  flight::HelicopterDefinition& helicopter = settings.parameters;
  helicopter.name = "case helicopter";
  helicopter.mass = table->required("mass", table->number("mass", "kg", Bound::positive));
  helicopter.center_of_gravity_body = table->vec3("center_of_gravity", "m").value_or(Vec3{});
  helicopter.drag_area_forward =
      table->required("drag_area", table->number("drag_area", "m^2", Bound::non_negative));
  helicopter.drag_area_side =
      table->number("side_drag_area", "m^2", Bound::non_negative).value_or(0.0);
  helicopter.drag_area_vertical =
      table->number("vertical_drag_area", "m^2", Bound::non_negative).value_or(0.0);
  helicopter.installed_power =
      table->required("installed_power", table->number("installed_power", "W", Bound::positive));
  helicopter.transmission_efficiency =
      table->number("transmission_efficiency", "", Bound::unit_interval).value_or(1.0);
  if (!(helicopter.transmission_efficiency > 0.0)) {
    table->fail("transmission_efficiency", "expected an efficiency in (0, 1]");
  }
  helicopter.max_blade_loading =
      table->number("max_blade_loading", "CT/sigma", Bound::non_negative).value_or(0.0);
  // The vertical fin (flight/vertical_fin.hpp): optional; its position is
  // required with an area, the other keys have the model's defaults.
  flight::VerticalFin& fin = helicopter.fin;
  fin.area = table->number("fin_area", "m^2", Bound::non_negative).value_or(0.0);
  if (fin.area > 0.0) {
    const auto position = table->vec3("fin_position", "m");
    if (!position) {
      table->fail("fin_position", "expected the fin's position [x, y, z] in m (body frame) with "
                                  "fin_area");
    }
    fin.position_body = *position;
  } else {
    // A fin key without an area would silently do nothing.
    for (const std::string_view key :
         {"fin_position", "fin_incidence", "fin_lift_curve_slope", "fin_max_lift_coefficient"}) {
      if (table->contains(key)) {
        table->fail(key, "expected fin_area > 0 with it (a fin without an area has no force)");
      }
    }
  }
  const double incidence = table->number("fin_incidence", "deg").value_or(0.0);
  if (!(std::abs(incidence) < 90.0)) {
    table->fail("fin_incidence", "expected an incidence in (-90, 90) degrees");
  }
  fin.incidence = degrees_to_radians(incidence);
  fin.lift_curve_slope = table->number("fin_lift_curve_slope", "1/rad", Bound::positive)
                             .value_or(fin.lift_curve_slope);
  fin.max_lift_coefficient = table->number("fin_max_lift_coefficient", "", Bound::positive)
                                 .value_or(fin.max_lift_coefficient);
  // Section aerodynamics of both rotors' blades (Leishman 2006 ch. 3; the
  // defaults are the flight module's example helicopter's).
  for (flight::RotorDefinition* rotor : {&helicopter.main_rotor, &helicopter.tail_rotor}) {
    rotor->lift_curve_slope =
        table->number("lift_curve_slope", "1/rad", Bound::positive).value_or(5.73);
    rotor->drag_coefficient_0 =
        table->number("profile_drag", "", Bound::non_negative).value_or(0.010);
    rotor->drag_coefficient_2 =
        table->number("profile_drag_alpha2", "1/rad^2", Bound::non_negative).value_or(0.3);
    rotor->induced_power_factor =
        table->number("induced_power_factor", "", Bound::positive).value_or(1.15);
  }
  settings.main_lock_number =
      table->number("main_lock_number", "", Bound::positive).value_or(settings.main_lock_number);
  settings.tail_lock_number =
      table->number("tail_lock_number", "", Bound::positive).value_or(settings.tail_lock_number);
  flight::ControlLimits& limits = helicopter.limits;
  limits.main_collective = read_range(*table, "main_collective_limits",
                                      {degrees_to_radians(0.0), degrees_to_radians(20.0)});
  limits.main_lateral_cyclic = read_range(*table, "main_lateral_cyclic_limits",
                                          {degrees_to_radians(-8.0), degrees_to_radians(8.0)});
  limits.main_longitudinal_cyclic =
      read_range(*table, "main_longitudinal_cyclic_limits",
                 {degrees_to_radians(-15.0), degrees_to_radians(10.0)});
  limits.tail_collective = read_range(*table, "tail_collective_limits",
                                      {degrees_to_radians(-10.0), degrees_to_radians(25.0)});
  settings.trim_interval =
      table->number("trim_interval", "s", Bound::positive).value_or(settings.trim_interval);
  settings.rotor_model.inflow =
      table
          ->choice<flight::InflowModel>("inflow",
                                        {{"uniform", flight::InflowModel::uniform},
                                         {"pitt-peters", flight::InflowModel::pitt_peters}})
          .value_or(flight::InflowModel::uniform);
  settings.free_wake_trim_iterations = table->integer("free_wake_trim_iterations", 0).value_or(0);
  return settings;
}

}  // namespace rotornoise::io::detail
