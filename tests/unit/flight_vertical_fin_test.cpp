// The vertical fin (flight/vertical_fin.hpp): its side force against the
// closed form, its signs, its stall limit, and its share of the trim's yaw
// balance (the tail rotor unloaded by the fin's moment).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "rotornoise/core/constants.hpp"
#include "rotornoise/flight/example_helicopter.hpp"
#include "rotornoise/flight/trim.hpp"
#include "rotornoise/flight/vertical_fin.hpp"

using namespace rotornoise;
using namespace rotornoise::flight;

namespace {

VerticalFin example_fin() {
  VerticalFin fin;
  fin.area = 2.0;
  fin.position_body = {8.0, 0.0, 1.5};
  fin.lift_curve_slope = 2.5;
  fin.incidence = degrees_to_radians(5.0);
  fin.max_lift_coefficient = 1.0;
  return fin;
}

}  // namespace

TEST(VerticalFin, SideForceIsDynamicPressureTimesAreaTimesLiftCoefficient) {
  const VerticalFin fin = example_fin();
  const double density = 1.225;
  // Forward flight: the air flows aft (+x body) at 40 m/s; Y = q S a i.
  const Vec3 forward = fin_side_force(fin, {40.0, 0.0, 0.0}, density);
  const double expected = 0.5 * density * 1600.0 * fin.area * fin.lift_curve_slope * fin.incidence;
  EXPECT_NEAR(forward.y, expected, 1e-12 * expected);  // the same arithmetic: rounding only
  EXPECT_GT(forward.y, 0.0);                           // leading edge to starboard: to starboard
  EXPECT_EQ(forward.x, 0.0);
  EXPECT_EQ(forward.z, 0.0);
  // Air from starboard (u_y < 0, the body slipping to starboard) pushes the
  // fin to port: with no incidence, Y = q S a atan2(u_y, u_x), q of the
  // horizontal speed; the vertical component does not enter.
  VerticalFin plain = fin;
  plain.incidence = 0.0;
  const Vec3 slip = fin_side_force(plain, {40.0, -4.0, -3.0}, density);
  const double slip_expected =
      0.5 * density * (1600.0 + 16.0) * fin.area * fin.lift_curve_slope * std::atan2(-4.0, 40.0);
  EXPECT_NEAR(slip.y, slip_expected, 1e-12 * std::abs(slip_expected));
  EXPECT_LT(slip.y, 0.0);
  // Rearward flight: the flow meets the fin from behind, so the incidence
  // pushes it to port, with the same magnitude.
  EXPECT_EQ(fin_side_force(fin, {-40.0, 0.0, 0.0}, density).y, -forward.y);
}

TEST(VerticalFin, StallLimitsTheLiftCoefficientAndNoAirNoArea) {
  VerticalFin fin = example_fin();
  fin.incidence = degrees_to_radians(40.0);  // a 40 deg: C_L = 1.75 unclamped
  const double q = 0.5 * 1.225 * 900.0;
  EXPECT_NEAR(fin_side_force(fin, {30.0, 0.0, 0.0}, 1.225).y, q * fin.area * 1.0, 1e-12 * q);
  fin.incidence = -fin.incidence;
  EXPECT_NEAR(fin_side_force(fin, {30.0, 0.0, 0.0}, 1.225).y, -q * fin.area * 1.0, 1e-12 * q);
  // Hover (no horizontal air speed at the fin in this model) and no fin.
  EXPECT_EQ(norm(fin_side_force(fin, {0.0, 0.0, -10.0}, 1.225)), 0.0);
  VerticalFin none;
  EXPECT_EQ(norm(fin_side_force(none, {40.0, 0.0, 0.0}, 1.225)), 0.0);
  // Bad fields are named.
  fin.max_lift_coefficient = 0.0;
  try {
    fin.validate();
    ADD_FAILURE() << "no error for max_lift_coefficient = 0";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("max_lift_coefficient"), std::string::npos);
  }
}

// The fin's yaw moment r_x,fin Y replaces tail-rotor thrust: the tail rotor's
// thrust along hub z = (0, cos c, sin c) has the yaw arm r_x,TR cos c about
// the cg, so the fin should take Delta T = r_x,fin Y / (r_x,TR cos c) off it
// if nothing else in the yaw balance changed. Other terms change a little
// with the re-trim: the main rotor's torque (the fin's side force and roll
// moment change its cyclics and the fuselage roll), and the tail rotor's own
// torque reaction (its yaw share -Q_TR sin c) and in-plane force, which fall
// with its thrust: together 0.4 % of Delta T at 40 m/s, held to 2 %.
TEST(VerticalFin, TrimUnloadsTheTailRotorByTheFinsYawMoment) {
  HelicopterDefinition without = example_helicopter();
  HelicopterDefinition with = without;
  with.fin = example_fin();
  const FlightCondition cruise{40.0, 0.0, 0.0};
  const TrimResult plain = trim(without, cruise);
  const TrimResult finned = trim(with, cruise);
  ASSERT_TRUE(plain.converged);
  ASSERT_TRUE(finned.converged);
  EXPECT_LT(finned.force_residual, 1e-6);
  EXPECT_LT(finned.moment_residual, 1e-6);
  const double side_force = finned.loads.fin_force_body.y;
  const RotorDefinition& tail = with.tail_rotor;
  const Vec3 tail_thrust_direction = tail.hub_to_body.apply({0.0, 0.0, 1.0});
  const double tail_arm = tail.hub_position_body.x - with.center_of_gravity_body.x;
  const double fin_arm = with.fin.position_body.x - with.center_of_gravity_body.x;
  const double expected = fin_arm * side_force / (tail_arm * tail_thrust_direction.y);
  const double unloaded = plain.loads.tail_rotor.thrust - finned.loads.tail_rotor.thrust;
  std::printf(
      "fin side force %.1f N, tail thrust %.1f -> %.1f N, unloaded %.1f N, expected %.1f N\n",
      side_force, plain.loads.tail_rotor.thrust, finned.loads.tail_rotor.thrust, unloaded,
      expected);
  EXPECT_GT(side_force, 0.0);
  EXPECT_NEAR(unloaded, expected, 0.02 * expected);
  EXPECT_LT(finned.variables.tail_collective, plain.variables.tail_collective);
  // The balance holds with the fin re-evaluated independently (cold states).
  RotorStates cold;
  const HelicopterLoads loads = evaluate_helicopter_loads(with, cruise, finned.variables, {}, cold);
  EXPECT_LT(norm(loads.force_body) / with.weight(), 2e-6);
  EXPECT_LT(norm(loads.moment_body) / (with.weight() * with.main_rotor.radius), 2e-6);
  // In hover the fin has no air speed, so no force: the same trim.
  const TrimResult hover_plain = trim(without, {0.0, 0.0, 0.0});
  const TrimResult hover_finned = trim(with, {0.0, 0.0, 0.0});
  EXPECT_EQ(hover_finned.variables.tail_collective, hover_plain.variables.tail_collective);
}
