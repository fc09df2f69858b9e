// Trim of the example helicopter: residuals below tolerance in hover, level
// flight at 40 and 70 m/s and a 6 deg descent; the balance re-checked
// independently; sanity of controls, attitude and the power curve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rotornoise/core/constants.hpp"
#include "rotornoise/flight/example_helicopter.hpp"
#include "rotornoise/flight/trim.hpp"

using namespace rotornoise;
using namespace rotornoise::flight;

namespace {

constexpr double kTolerance = 1e-6;  // TrimSettings default: forces / (m g), moments / (m g R)

void print(const char* label, const TrimResult& t) {
  const TrimVariables& v = t.variables;
  std::printf(
      "%-14s it %d |F|/mg %.1e |M|/mgR %.1e theta0 %.2f theta1c %.2f theta1s %.2f "
      "tail %.2f pitch %.2f roll %.2f deg, P %.0f kW, beta0 %.2f beta1c %.2f beta1s %.2f\n",
      label, t.iterations, t.force_residual, t.moment_residual,
      radians_to_degrees(v.main_collective), radians_to_degrees(v.main_cyclic_cosine),
      radians_to_degrees(v.main_cyclic_sine), radians_to_degrees(v.tail_collective),
      radians_to_degrees(v.pitch), radians_to_degrees(v.roll), t.loads.engine_power / 1e3,
      radians_to_degrees(t.loads.main_rotor.state.beta0),
      radians_to_degrees(t.loads.main_rotor.state.beta1c),
      radians_to_degrees(t.loads.main_rotor.state.beta1s));
}

// Trims, checks convergence and re-evaluates the loads at the returned trim
// from cold rotor states: the balance must hold independently of the solver.
TrimResult trimmed(const HelicopterDefinition& helicopter, const FlightCondition& condition,
                   const char* label, const TrimSettings& settings = {}) {
  const TrimResult result = trim(helicopter, condition, settings);
  print(label, result);
  EXPECT_TRUE(result.converged) << label;
  EXPECT_LT(result.force_residual, kTolerance) << label;
  EXPECT_LT(result.moment_residual, kTolerance) << label;
  RotorStates cold;
  const HelicopterLoads loads =
      evaluate_helicopter_loads(helicopter, condition, result.variables, settings.rotor, cold);
  const double force_scale = helicopter.weight();
  const double moment_scale = force_scale * helicopter.main_rotor.radius;
  // The rotor states are converged to 1e-12: the re-evaluation agrees far below the tolerance.
  EXPECT_LT(norm(loads.force_body) / force_scale, 2.0 * kTolerance) << label;
  EXPECT_LT(norm(loads.moment_body) / moment_scale, 2.0 * kTolerance) << label;
  return result;
}

}  // namespace

TEST(FlightTrim, ExampleHelicopterTrimsInHoverLevelFlightAndDescent) {
  const HelicopterDefinition helicopter = example_helicopter();
  const TrimResult hover = trimmed(helicopter, {0.0, 0.0, 0.0}, "hover");
  const TrimResult cruise40 = trimmed(helicopter, {40.0, 0.0, 0.0}, "40 m/s");
  const TrimResult cruise70 = trimmed(helicopter, {70.0, 0.0, 0.0}, "70 m/s");
  const TrimResult descent =
      trimmed(helicopter, {40.0, degrees_to_radians(-6.0), 0.0}, "40 m/s -6 deg");

  // Collective in the range of a medium helicopter (the example's limits are 0..20 deg).
  for (const TrimResult* t : {&hover, &cruise40, &cruise70, &descent}) {
    EXPECT_GT(t->variables.main_collective, degrees_to_radians(2.0));
    EXPECT_LT(t->variables.main_collective, degrees_to_radians(15.0));
    EXPECT_GT(t->variables.tail_collective, 0.0);  // thrust to starboard against the torque
  }
  // Power bucket: 40 m/s needs less than hover, 70 m/s more than 40 m/s; the
  // descent less than level flight at the same speed.
  EXPECT_LT(cruise40.loads.engine_power, hover.loads.engine_power);
  EXPECT_GT(cruise70.loads.engine_power, cruise40.loads.engine_power);
  EXPECT_LT(descent.loads.engine_power, cruise40.loads.engine_power);
  // Forward flight: nose down and forward cyclic grow with speed.
  EXPECT_LT(cruise70.variables.pitch, cruise40.variables.pitch);
  EXPECT_LT(cruise70.variables.main_cyclic_sine, hover.variables.main_cyclic_sine);
  // Hover: the main-rotor thrust carries the weight but for the canted tail
  // rotor's lift (sin 15 deg of a thrust of ~8 % of W: ~2 %): within 4 %.
  EXPECT_NEAR(hover.loads.main_rotor.thrust, helicopter.weight(), 0.04 * helicopter.weight());
  // Hover induced velocity: momentum theory's times kappa (solver tolerance 1e-12).
  const double ideal =
      std::sqrt(hover.loads.main_rotor.thrust / (2.0 * 1.225 * helicopter.main_rotor.disk_area()));
  EXPECT_NEAR(hover.loads.main_rotor.lambda_total * helicopter.main_rotor.tip_speed(),
              helicopter.main_rotor.induced_power_factor * ideal, 1e-6 * ideal);
}

// Energy balance (Leishman 2006, ch. 5, climb performance): climbing at V sin gamma costs about
// W V sin gamma more shaft power than level flight at the same speed; the
// induced and fuselage-drag changes of the climb keep within 10 %.
TEST(FlightTrim, ClimbPowerIncrementIsThePotentialEnergyRate) {
  const HelicopterDefinition helicopter = example_helicopter();
  const double speed = 60.0;
  const double gamma = degrees_to_radians(5.0);
  const TrimResult level = trimmed(helicopter, {speed, 0.0, 0.0}, "60 m/s");
  const TrimResult climb = trimmed(helicopter, {speed, gamma, 0.0}, "60 m/s +5 deg");
  const double increment = climb.loads.rotor_power - level.loads.rotor_power;
  const double potential = helicopter.weight() * speed * std::sin(gamma);
  std::printf("climb power increment %.1f kW, W V sin(gamma) %.1f kW\n", increment / 1e3,
              potential / 1e3);
  EXPECT_NEAR(increment, potential, 0.10 * potential);
}

// Along-path acceleration: the rotor force tilts forward by about atan(a / g)
// (m a as inertial force), carried by the fuselage pitch within 1.5 deg (the
// disc's tilt relative to the shaft changes a little with the larger thrust).
TEST(FlightTrim, AccelerationPitchesTheNoseDownByAtanAOverG) {
  const HelicopterDefinition helicopter = example_helicopter();
  const double acceleration = 1.5;
  const TrimResult steady = trimmed(helicopter, {40.0, 0.0, 0.0}, "40 m/s");
  const TrimResult accelerating = trimmed(helicopter, {40.0, 0.0, acceleration}, "40 m/s +1.5");
  const double expected = -std::atan(acceleration / standard_gravity);
  EXPECT_NEAR(accelerating.variables.pitch - steady.variables.pitch, expected,
              degrees_to_radians(1.5));
}

TEST(FlightTrim, PittPetersInflowTrimsToo) {
  const HelicopterDefinition helicopter = example_helicopter();
  TrimSettings settings;
  settings.rotor.inflow = InflowModel::pitt_peters;
  const TrimResult hover = trimmed(helicopter, {0.0, 0.0, 0.0}, "PP hover", settings);
  const TrimResult cruise = trimmed(helicopter, {70.0, 0.0, 0.0}, "PP 70 m/s", settings);
  // Forward flight: more inflow over the tail (lambda_1c > 0, Coleman/Pitt–Peters).
  EXPECT_GT(cruise.loads.main_rotor.state.lambda1c, 0.0);
  // The linear inflow changes power by a few per cent at most against uniform.
  const TrimResult uniform = trim(helicopter, {70.0, 0.0, 0.0});
  EXPECT_NEAR(cruise.loads.engine_power, uniform.loads.engine_power,
              0.05 * uniform.loads.engine_power);
  // Hover: only the hub moments drive the first harmonics, power within 1 % of uniform.
  const TrimResult uniform_hover = trim(helicopter, {0.0, 0.0, 0.0});
  EXPECT_NEAR(hover.loads.engine_power, uniform_hover.loads.engine_power,
              0.01 * uniform_hover.loads.engine_power);
}

TEST(FlightTrim, ThrustCorrectionsTakeTheirShareOfTheBalance) {
  // A thrust correction is a force along the hub z axis that the trim
  // balances with the fast model's rotor: +10 % of the weight on the main
  // rotor in hover must leave the fast model's thrust about 10 % lower, and
  // the balance, correction included, converged. In hover the shaft is
  // nearly vertical and the tail rotor's thrust is horizontal, so the fast
  // thrust falls by the correction to within the shaft's tilt and the
  // changed torque's share: 1 % of the weight here.
  const HelicopterDefinition helicopter = example_helicopter();
  const TrimResult plain = trim(helicopter, {0.0, 0.0, 0.0});
  const ThrustCorrections corrections{0.1 * helicopter.weight(), 0.0};
  const TrimResult corrected = trim(helicopter, {0.0, 0.0, 0.0}, {}, std::nullopt, corrections);
  ASSERT_TRUE(corrected.converged);
  EXPECT_LT(corrected.force_residual, kTolerance);
  EXPECT_LT(corrected.moment_residual, kTolerance);
  EXPECT_EQ(corrected.thrust_corrections.main, corrections.main);
  EXPECT_NEAR(plain.loads.main_rotor.thrust - corrected.loads.main_rotor.thrust, corrections.main,
              0.01 * helicopter.weight());
  EXPECT_LT(corrected.variables.main_collective, plain.variables.main_collective);
  // The balance includes the correction: re-evaluated with it, it holds; without, it does not.
  RotorStates cold;
  const HelicopterLoads with = evaluate_helicopter_loads(
      helicopter, {0.0, 0.0, 0.0}, corrected.variables, {}, cold, corrections);
  EXPECT_LT(norm(with.force_body) / helicopter.weight(), 2.0 * kTolerance);
  const HelicopterLoads without =
      evaluate_helicopter_loads(helicopter, {0.0, 0.0, 0.0}, corrected.variables, {}, cold);
  EXPECT_NEAR(norm(without.force_body), corrections.main, 1e-6 * helicopter.weight());
  // The correction acts at the hub, along its z axis: its moment about the cg.
  const RotorDefinition& main = helicopter.main_rotor;
  const Vec3 arm = main.hub_position_body - helicopter.center_of_gravity_body;
  const Vec3 moment = cross(arm, main.hub_to_body.apply({0.0, 0.0, corrections.main}));
  EXPECT_LT(norm(with.moment_body - without.moment_body - moment),
            1e-9 * helicopter.weight() * main.radius);
  // A tail-rotor correction: the fast tail thrust falls by it (the tail's
  // thrust balances the torque alone, so exactly but for the changed
  // torque's share: 1 % of the correction).
  const ThrustCorrections tail{0.0, 0.1 * plain.loads.tail_rotor.thrust};
  const TrimResult tail_corrected = trim(helicopter, {0.0, 0.0, 0.0}, {}, std::nullopt, tail);
  ASSERT_TRUE(tail_corrected.converged);
  EXPECT_NEAR(plain.loads.tail_rotor.thrust - tail_corrected.loads.tail_rotor.thrust, tail.tail,
              0.01 * std::abs(tail.tail));
}
