#include "rotornoise/flight/trim.hpp"

#include <algorithm>
#include <cmath>

#include "flight/finite_difference_newton.hpp"
#include "rotornoise/core/constants.hpp"

namespace rotornoise::flight {

namespace {

Eigen::VectorXd to_vector(const TrimVariables& v) {
  Eigen::VectorXd x(6);
  x << v.main_collective, v.main_cyclic_cosine, v.main_cyclic_sine, v.tail_collective, v.pitch,
      v.roll;
  return x;
}

TrimVariables to_variables(const Eigen::VectorXd& x) {
  return {x[0], x[1], x[2], x[3], x[4], x[5]};
}

/// A first guess from hover momentum theory and the blade-element thrust of
/// an untwisted-equivalent blade: C_T = (sigma a / 2)(theta_75 / 3 - lambda / 2)
/// (Leishman 2006, ch. 3, twist referred to 0.75 R).
TrimVariables first_guess(const HelicopterDefinition& helicopter, double density) {
  const RotorDefinition& main = helicopter.main_rotor;
  const double tip = main.tip_speed();
  const double ct = helicopter.weight() / (density * main.disk_area() * tip * tip);
  const double lambda = std::sqrt(ct / 2.0);
  TrimVariables guess;
  guess.main_collective =
      3.0 * (2.0 * ct / (main.solidity() * main.lift_curve_slope) + 0.5 * lambda);
  // Tail rotor: thrust to balance the hover torque, same formula.
  const RotorDefinition& tail = helicopter.tail_rotor;
  const double torque = ct * (lambda * 1.15 + 0.01) * density * main.disk_area() * tip * tip *
                        main.radius;  // rough C_Q
  const double arm = std::max(
      std::abs(tail.hub_position_body.x - helicopter.center_of_gravity_body.x), 0.1 * main.radius);
  const double tail_tip = tail.tip_speed();
  const double ct_tail = torque / arm / (density * tail.disk_area() * tail_tip * tail_tip);
  guess.tail_collective = 3.0 * (2.0 * ct_tail / (tail.solidity() * tail.lift_curve_slope) +
                                 0.5 * std::sqrt(std::abs(ct_tail) / 2.0));
  return guess;
}

}  // namespace

TrimResult trim(const HelicopterDefinition& helicopter, const FlightCondition& condition,
                const TrimSettings& settings, const std::optional<TrimResult>& start,
                const ThrustCorrections& corrections) {
  helicopter.validate();
  TrimResult result;
  result.condition = condition;
  TrimVariables initial = start ? start->variables : first_guess(helicopter, condition.air_density);
  RotorStates states = start ? start->rotor_states : RotorStates{};
  const double force_scale = helicopter.weight();
  const double moment_scale = helicopter.weight() * helicopter.main_rotor.radius;
  // Residuals relative to their tolerances, so that one Newton tolerance (1) applies.
  const auto residual = [&](const Eigen::VectorXd& x) {
    const HelicopterLoads loads = evaluate_helicopter_loads(helicopter, condition, to_variables(x),
                                                            settings.rotor, states, corrections);
    Eigen::VectorXd r(6);
    r << loads.force_body.x, loads.force_body.y, loads.force_body.z, loads.moment_body.x,
        loads.moment_body.y, loads.moment_body.z;
    r.head<3>() /= force_scale * settings.force_tolerance;
    r.tail<3>() /= moment_scale * settings.moment_tolerance;
    return r;
  };
  detail::NewtonOptions options;
  options.tolerance = 1.0;
  options.max_iterations = settings.max_iterations;
  options.difference_steps = Eigen::VectorXd::Constant(6, 1e-6);  // rad
  options.max_step = degrees_to_radians(10.0);
  const detail::NewtonResult newton = detail::solve_newton(residual, to_vector(initial), options);

  result.variables = to_variables(newton.x);
  result.loads = evaluate_helicopter_loads(helicopter, condition, result.variables, settings.rotor,
                                           states, corrections);
  result.thrust_corrections = corrections;
  result.rotor_states = states;
  const Vec3& f = result.loads.force_body;
  const Vec3& m = result.loads.moment_body;
  result.residual = {f.x / force_scale,  f.y / force_scale,  f.z / force_scale,
                     m.x / moment_scale, m.y / moment_scale, m.z / moment_scale};
  result.force_residual = std::max(
      {std::abs(result.residual[0]), std::abs(result.residual[1]), std::abs(result.residual[2])});
  result.moment_residual = std::max(
      {std::abs(result.residual[3]), std::abs(result.residual[4]), std::abs(result.residual[5])});
  result.iterations = newton.iterations;
  result.converged = result.force_residual < settings.force_tolerance &&
                     result.moment_residual < settings.moment_tolerance &&
                     result.loads.main_rotor.converged && result.loads.tail_rotor.converged;
  return result;
}

}  // namespace rotornoise::flight
