// Trim along a flight path: quasi-steady trims interpolated linearly in time
// (paper §5.3), the histories handed to the rotor kinematics, and unflyable
// paths rejected with a message naming time, quantity, value and limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "rotornoise/core/constants.hpp"
#include "rotornoise/flight/example_helicopter.hpp"
#include "rotornoise/flight/path_trim.hpp"

using namespace rotornoise;
using namespace rotornoise::flight;

namespace {

// A decelerating approach in the spirit of the paper's low-noise path.
std::vector<FlightPathPoint> approach() {
  return {{0.0, 60.0, degrees_to_radians(-6.0), -0.5},
          {10.0, 50.0, degrees_to_radians(-6.0), -1.0},
          {20.0, 35.0, degrees_to_radians(-9.0), -1.0},
          {30.0, 25.0, degrees_to_radians(-6.0), -0.5}};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(FlightPathTrim, TrimsEveryPointAndInterpolatesLinearlyBetweenThem) {
  const HelicopterDefinition helicopter = example_helicopter();
  const PathTrim path = trim_flyable_path(helicopter, approach());
  ASSERT_EQ(path.trims.size(), 4u);
  for (const TrimResult& t : path.trims) {
    EXPECT_TRUE(t.converged);
    EXPECT_LT(t.force_residual, 1e-6);
    EXPECT_LT(t.moment_residual, 1e-6);
    std::printf("V %.0f m/s: theta0 %.2f theta1s %.2f deg pitch %.2f deg, %d iterations\n",
                t.condition.speed, radians_to_degrees(t.variables.main_collective),
                radians_to_degrees(t.variables.main_cyclic_sine),
                radians_to_degrees(t.variables.pitch), t.iterations);
  }
  const TrimHistories histories = trim_histories(path);
  const TrimResult& a = path.trims[1];
  const TrimResult& b = path.trims[2];
  // At the points the histories are the trims; halfway, the mean (linear).
  constexpr double kRoundOff = 1e-14;
  EXPECT_NEAR(histories.main_pitch.mean.value(10.0), a.variables.main_collective, kRoundOff);
  EXPECT_NEAR(histories.main_pitch.mean.value(15.0),
              0.5 * (a.variables.main_collective + b.variables.main_collective), kRoundOff);
  EXPECT_NEAR(histories.fuselage_pitch.value(15.0), 0.5 * (a.variables.pitch + b.variables.pitch),
              kRoundOff);
  EXPECT_NEAR(histories.main_flap.cosine.value(20.0), b.loads.main_rotor.state.beta1c, kRoundOff);
  EXPECT_NEAR(
      histories.tail_pitch.mean.value(25.0),
      0.5 * (path.trims[2].variables.tail_collective + path.trims[3].variables.tail_collective),
      kRoundOff);
  // theta(t, psi) = theta0 + theta1c cos psi + theta1s sin psi, as in the kinematics.
  const double psi = 0.7;
  EXPECT_NEAR(histories.main_pitch.value(10.0, psi),
              a.variables.main_collective + a.variables.main_cyclic_cosine * std::cos(psi) +
                  a.variables.main_cyclic_sine * std::sin(psi),
              kRoundOff);
  // The rotor motion for the blade kinematics carries the rotor's data.
  const kinematics::RotorMotionDefinition main =
      rotor_motion(helicopter.main_rotor, histories.main_pitch, histories.main_flap);
  EXPECT_EQ(main.blade_count, 5);
  EXPECT_NEAR(main.angular_speed.value(3.0), helicopter.main_rotor.angular_speed, kRoundOff);
  EXPECT_NEAR(main.hinge_offset, helicopter.main_rotor.hinge_offset, kRoundOff);
  EXPECT_NEAR(main.flap.value(20.0, 0.0),
              b.loads.main_rotor.state.beta0 + b.loads.main_rotor.state.beta1c, kRoundOff);
}

// A steep climb at high speed needs more than the installed 2 MW: the path is
// rejected at the offending points with power value, limit and excess.
TEST(FlightPathTrim, SteepFastClimbIsRejectedForPower) {
  const HelicopterDefinition helicopter = example_helicopter();
  const std::vector<FlightPathPoint> climb = {{0.0, 70.0, 0.0, 0.0},
                                              {10.0, 70.0, degrees_to_radians(15.0), 0.0}};
  const PathTrim path = trim_path(helicopter, climb);
  ASSERT_FALSE(path.flyability.flyable());
  ASSERT_EQ(path.flyability.violations.size(), 1u);
  const LimitViolation& violation = path.flyability.violations.front();
  EXPECT_EQ(violation.limit_kind, FlightLimit::engine_power);
  EXPECT_EQ(violation.point_index, 1u);
  EXPECT_DOUBLE_EQ(violation.time, 10.0);
  EXPECT_DOUBLE_EQ(violation.limit, helicopter.installed_power / 1e3);
  EXPECT_NEAR(violation.value, path.trims[1].loads.engine_power / 1e3, 1e-9);
  EXPECT_GT(violation.excess, 0.0);
  try {
    trim_flyable_path(helicopter, climb);
    FAIL() << "an unflyable path was accepted";
  } catch (const UnflyablePathError& error) {
    const std::string message = error.what();
    std::printf("%s\n", message.c_str());
    EXPECT_TRUE(contains(message, "t = 10.00 s (path point 1)"));
    EXPECT_TRUE(contains(message, "engine power"));
    EXPECT_TRUE(contains(message, "exceeds the available 2000.0 kW"));
    EXPECT_EQ(error.report().violations.size(), 1u);
  }
}

// Too heavy to hover: the power limit is named (and only limits that are crossed).
TEST(FlightPathTrim, OverweightHoverIsRejected) {
  HelicopterDefinition helicopter = example_helicopter();
  helicopter.mass = 11000.0;
  const PathTrim path = trim_path(helicopter, {{0.0, 0.0, 0.0, 0.0}});
  std::printf("%s\n", path.flyability.summary().c_str());
  bool power = false;
  for (const LimitViolation& v : path.flyability.violations) {
    power = power || v.limit_kind == FlightLimit::engine_power;
  }
  EXPECT_TRUE(power);
  EXPECT_THROW(require_flyable(path.flyability), UnflyablePathError);
}

// A control at its stop: with the collective limited to 5 deg, hovering
// (about 8.9 deg) is beyond the maximum; the message gives degrees.
TEST(FlightPathTrim, ControlBeyondItsRangeIsNamedInDegrees) {
  HelicopterDefinition helicopter = example_helicopter();
  helicopter.limits.main_collective.max = degrees_to_radians(5.0);
  const PathTrim path = trim_path(helicopter, {{2.0, 0.0, 0.0, 0.0}});
  ASSERT_EQ(path.flyability.violations.size(), 1u);
  const LimitViolation& v = path.flyability.violations.front();
  EXPECT_EQ(v.limit_kind, FlightLimit::main_collective);
  EXPECT_EQ(v.unit, "deg");
  EXPECT_NEAR(v.limit, 5.0, 1e-12);
  EXPECT_NEAR(v.excess, v.value - 5.0, 1e-12);
  const std::string line = v.describe();
  std::printf("%s\n", line.c_str());
  EXPECT_TRUE(contains(line, "t = 2.00 s"));
  EXPECT_TRUE(contains(line, "main-rotor collective"));
  EXPECT_TRUE(contains(line, "is beyond its maximum 5.00 deg"));
}

// A trim that cannot converge (no iterations allowed) is reported as such.
TEST(FlightPathTrim, NonConvergedTrimIsReported) {
  const HelicopterDefinition helicopter = example_helicopter();
  TrimSettings settings;
  settings.max_iterations = 0;
  const PathTrim path = trim_path(helicopter, {{0.0, 40.0, 0.0, 0.0}}, settings);
  ASSERT_EQ(path.flyability.violations.size(), 1u);
  EXPECT_EQ(path.flyability.violations.front().limit_kind, FlightLimit::trim_convergence);
  EXPECT_TRUE(contains(path.flyability.summary(), "no converged trim"));
  EXPECT_THROW(trim_path(helicopter, {{1.0, 0.0, 0.0, 0.0}, {1.0, 10.0, 0.0, 0.0}}),
               std::invalid_argument);
}

TEST(FlightPathTrim, BladeLoadingIsTheThrustTheRotorCarries) {
  // C_T / sigma against max_blade_loading, from the thrust the main rotor
  // carries: with a free-wake thrust correction (thrust_corrections.hpp) the
  // fast model's share falls, the rotor's does not. A limit 1 % under the
  // hover loading is crossed with and without a +10 % W correction.
  HelicopterDefinition helicopter = example_helicopter();
  const TrimResult plain = trim(helicopter, {0.0, 0.0, 0.0});
  const RotorDefinition& rotor = helicopter.main_rotor;
  const double loading = plain.loads.main_rotor.thrust_coefficient / rotor.solidity();
  helicopter.max_blade_loading = 0.99 * loading;
  const auto blade_loading = [&](const TrimResult& result) {
    for (const LimitViolation& v : check_limits(helicopter, result, 0.0, 0)) {
      if (v.limit_kind == FlightLimit::blade_loading) {
        return v.value;
      }
    }
    return 0.0;  // not crossed
  };
  // The definition: C_T / sigma of the fast model's thrust (1e-12: round-off).
  EXPECT_NEAR(blade_loading(plain), loading, 1e-12 * loading);
  const TrimResult corrected =
      trim(helicopter, {0.0, 0.0, 0.0}, {}, std::nullopt, {0.1 * helicopter.weight(), 0.0});
  ASSERT_TRUE(corrected.converged);
  // The fast model now makes about 10 % less, the rotor still carries the
  // weight: the loading is within 1 % of the plain one (shaft tilt, torque).
  EXPECT_LT(corrected.loads.main_rotor.thrust_coefficient / rotor.solidity(), 0.95 * loading);
  EXPECT_NEAR(blade_loading(corrected), loading, 0.01 * loading);
}
