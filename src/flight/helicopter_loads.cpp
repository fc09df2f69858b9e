#include "rotornoise/flight/helicopter_loads.hpp"

#include <cmath>

namespace rotornoise::flight {

namespace {

struct RotorLoads {
  RotorSolution solution;
  Vec3 force_body;
  Vec3 moment_about_cg_body;
};

RotorLoads rotor_loads(const RotorDefinition& rotor, const Vec3& air_velocity_body,
                       const Vec3& center_of_gravity_body, double density, double collective,
                       double cyclic_cosine, double cyclic_sine, const RotorModelSettings& settings,
                       double thrust_correction, RotorState& state) {
  const Rotation body_to_hub = rotor.hub_to_body.inverse();
  RotorOperatingPoint point;
  point.air_velocity_hub = body_to_hub.apply(air_velocity_body);
  point.air_density = density;
  point.collective = collective;
  point.cyclic_cosine = cyclic_cosine;
  point.cyclic_sine = cyclic_sine;
  RotorLoads loads;
  loads.solution = solve_rotor(rotor, point, settings, state);
  state = loads.solution.state;
  loads.force_body =
      rotor.hub_to_body.apply(loads.solution.force_hub + Vec3{0.0, 0.0, thrust_correction});
  loads.moment_about_cg_body =
      rotor.hub_to_body.apply(loads.solution.moment_hub) +
      cross(rotor.hub_position_body - center_of_gravity_body, loads.force_body);
  return loads;
}

}  // namespace

HelicopterLoads evaluate_helicopter_loads(const HelicopterDefinition& helicopter,
                                          const FlightCondition& condition,
                                          const TrimVariables& variables,
                                          const RotorModelSettings& settings, RotorStates& states,
                                          const ThrustCorrections& corrections) {
  HelicopterLoads loads;
  loads.body_to_heading = Rotation::about_y(variables.pitch) * Rotation::about_x(variables.roll);
  const Rotation heading_to_body = loads.body_to_heading.inverse();
  const double gamma = condition.flight_path_angle;
  const Vec3 path_direction_heading{-std::cos(gamma), 0.0, std::sin(gamma)};
  const Vec3 velocity_body = heading_to_body.apply(condition.speed * path_direction_heading);
  // No angular rates: every point of the body, rotor hubs included, moves with
  // the cg; the air seen by the rotors is -velocity.
  const Vec3 air_velocity_body = -velocity_body;
  const Vec3& cg = helicopter.center_of_gravity_body;
  const double rho = condition.air_density;

  const RotorLoads main =
      rotor_loads(helicopter.main_rotor, air_velocity_body, cg, rho, variables.main_collective,
                  variables.main_cyclic_cosine, variables.main_cyclic_sine, settings,
                  corrections.main, states.main);
  const RotorLoads tail =
      rotor_loads(helicopter.tail_rotor, air_velocity_body, cg, rho, variables.tail_collective, 0.0,
                  0.0, settings, corrections.tail, states.tail);
  loads.main_rotor = main.solution;
  loads.tail_rotor = tail.solution;
  loads.main_rotor_force_body = main.force_body;
  loads.tail_rotor_force_body = tail.force_body;

  // Fuselage drag per body axis on the cross-flow principle,
  // D_i = -(1/2) rho f_i |v_i| v_i: purely axial flow gives (1/2) rho V^2 f.
  const auto drag = [&](double area, double v) { return -0.5 * rho * area * std::abs(v) * v; };
  loads.fuselage_drag_body = {drag(helicopter.drag_area_forward, velocity_body.x),
                              drag(helicopter.drag_area_side, velocity_body.y),
                              drag(helicopter.drag_area_vertical, velocity_body.z)};
  loads.fin_force_body = fin_side_force(helicopter.fin, air_velocity_body, rho);
  loads.weight_body = heading_to_body.apply({0.0, 0.0, -helicopter.weight()});
  loads.inertial_force_body =
      heading_to_body.apply(-helicopter.mass * condition.acceleration * path_direction_heading);

  loads.force_body = loads.main_rotor_force_body + loads.tail_rotor_force_body +
                     loads.fin_force_body + loads.fuselage_drag_body + loads.weight_body +
                     loads.inertial_force_body;
  loads.moment_body = main.moment_about_cg_body + tail.moment_about_cg_body +
                      cross(helicopter.fin.position_body - cg, loads.fin_force_body);
  loads.rotor_power = main.solution.power + tail.solution.power;
  loads.engine_power = loads.rotor_power / helicopter.transmission_efficiency;
  return loads;
}

}  // namespace rotornoise::flight
