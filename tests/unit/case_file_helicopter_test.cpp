// [helicopter], [metrics], the ICAO approach procedure and rotors that only
// enter the trim: what the parser accepts and the errors it names.
#include <gtest/gtest.h>

#include <cmath>

#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/error.hpp"
#include "rotornoise/io/case_file.hpp"
#include "unit/case_file_error.hpp"

using namespace rotornoise;

namespace {

std::string rotor(const std::string& name, const std::string& extra) {
  return "[[rotor]]\nname = \"" + name +
         "\"\nblades = 2\nradius = 5.0\nrpm = 300.0\nchordwise_panels = 1\n"
         "spanwise_panels = 2\n" +
         extra +
         "[[rotor.station]]\nr = 0.2\nchord = 0.1\n[[rotor.station]]\nr = 1.0\nchord = 0.1\n";
}

const std::string kHead = "[case]\nname = \"h\"\n[time]\nend = 1.0\nstep = 0.01\n";
const std::string kPath = "[flight_path]\nprocedure = \"icao-approach\"\nspeed = 30.0\n";
const std::string kHelicopter =
    "[helicopter]\nmain_rotor = \"main\"\ntail_rotor = \"tail\"\nmass = 2000.0\n"
    "drag_area = 1.0\ninstalled_power = 5.0e5\n";

InputError parse_error(const std::string& text) {
  return test_support::case_file_error(text, "h.toml");
}

}  // namespace

TEST(CaseFileHelicopter, IcaoApproachPassesOverheadAtTheGivenTime) {
  const io::CaseDefinition definition =
      io::parse_case(kHead + kPath + "overhead_time = 2.0\n" + rotor("main", ""), "h.toml");
  // 120 m above the centre microphone (1.2 m) at t = 2 s, on a 6 deg glide.
  const kinematics::BodyState overhead = definition.motion.state(2.0);
  EXPECT_NEAR(overhead.origin_inertial.z, 121.2, 1e-12);
  EXPECT_NEAR(overhead.origin_inertial.x, 0.0, 1e-12);
  const kinematics::BodyState earlier = definition.motion.state(0.0);
  EXPECT_NEAR(earlier.origin_inertial.z - 121.2, 60.0 * std::sin(degrees_to_radians(6.0)), 1e-9);
  EXPECT_NEAR(earlier.velocity_inertial.x, 30.0 * std::cos(degrees_to_radians(6.0)), 1e-12);
}

TEST(CaseFileHelicopter, ReadsTheTrimSettingsAndTheRotorsThatOnlyEnterTheTrim) {
  const io::CaseDefinition definition =
      io::parse_case(kHead + kPath + kHelicopter + "trim_interval = 0.5\n" +
                         "free_wake_trim_iterations = 3\n" + rotor("main", "") +
                         rotor("tail", "aerodynamics = false\n"),
                     "h.toml");
  ASSERT_TRUE(definition.helicopter.has_value());
  EXPECT_EQ(definition.helicopter->tail_rotor, "tail");
  EXPECT_EQ(definition.helicopter->parameters.mass, 2000.0);
  EXPECT_EQ(definition.helicopter->trim_interval, 0.5);
  EXPECT_EQ(definition.helicopter->free_wake_trim_iterations, 3);
  EXPECT_FALSE(definition.rotors[1].aerodynamics);
  // Without the key: the fast model's trims alone.
  EXPECT_EQ(io::parse_case(kHead + kPath + kHelicopter + rotor("main", "") + rotor("tail", ""),
                           "h.toml")
                .helicopter->free_wake_trim_iterations,
            0);
}

TEST(CaseFileHelicopter, ReadsTheVerticalFin) {
  const io::CaseDefinition definition =
      io::parse_case(kHead + kPath + kHelicopter +
                         "fin_area = 1.5\nfin_position = [7.5, 0.1, 1.0]\nfin_incidence = 4.0\n"
                         "fin_lift_curve_slope = 3.0\nfin_max_lift_coefficient = 1.2\n" +
                         rotor("main", "") + rotor("tail", ""),
                     "h.toml");
  const flight::VerticalFin& fin = definition.helicopter->parameters.fin;
  EXPECT_EQ(fin.area, 1.5);
  EXPECT_EQ(fin.position_body.x, 7.5);
  EXPECT_EQ(fin.position_body.z, 1.0);
  EXPECT_NEAR(fin.incidence, degrees_to_radians(4.0), 1e-15);  // degrees at the boundary
  EXPECT_EQ(fin.lift_curve_slope, 3.0);
  EXPECT_EQ(fin.max_lift_coefficient, 1.2);
  // Without fin keys: no fin.
  EXPECT_EQ(
      io::parse_case(kHead + kPath + kHelicopter + rotor("main", "") + rotor("tail", ""), "h.toml")
          .helicopter->parameters.fin.area,
      0.0);
  // An area needs a position; a fin key without an area is an error, not ignored.
  EXPECT_EQ(parse_error(kHead + kPath + kHelicopter + "fin_area = 1.5\n" + rotor("main", "") +
                        rotor("tail", ""))
                .key(),
            "helicopter.fin_position");
  EXPECT_EQ(parse_error(kHead + kPath + kHelicopter + "fin_incidence = 4.0\n" + rotor("main", "") +
                        rotor("tail", ""))
                .key(),
            "helicopter.fin_incidence");
  EXPECT_EQ(parse_error(kHead + kPath + kHelicopter +
                        "fin_area = 1.5\nfin_position = [7.5, 0.0, 1.0]\nfin_incidence = 95.0\n" +
                        rotor("main", "") + rotor("tail", ""))
                .key(),
            "helicopter.fin_incidence");
}

TEST(CaseFileHelicopter, ErrorsNameTheKey) {
  EXPECT_EQ(parse_error(kHead + kPath +
                        "[helicopter]\nmain_rotor = \"main\"\ntail_rotor = \"rear\"\nmass = 1.0\n" +
                        rotor("main", ""))
                .key(),
            "helicopter.tail_rotor");
  EXPECT_EQ(parse_error(kHead + kHelicopter + rotor("main", "") + rotor("tail", "")).key(),
            "helicopter");  // no [flight_path]
  EXPECT_EQ(parse_error(kHead + kPath + kHelicopter + "free_wake_trim_iterations = -1\n" +
                        rotor("main", "") + rotor("tail", ""))
                .key(),
            "helicopter.free_wake_trim_iterations");
  EXPECT_EQ(parse_error(kHead + kPath + rotor("main", "") + rotor("tail", "aerodynamics = false\n"))
                .key(),
            "rotor");
  EXPECT_EQ(parse_error(kHead + kPath + kHelicopter + rotor("main", "") +
                        rotor("tail", "direction = \"clockwise\"\n"))
                .key(),
            "helicopter.tail_rotor");
  EXPECT_EQ(parse_error(kHead + kPath + kHelicopter + "[flight_path.pitch]\n" + rotor("main", "") +
                        rotor("tail", ""))
                .key(),
            "flight_path.pitch");
  EXPECT_EQ(parse_error(kHead + "[flight_path]\nspeed = 30.0\n" + rotor("main", "")).key(),
            "flight_path.speed");
  EXPECT_EQ(parse_error(kHead + kPath + rotor("main", "") + "[metrics]\nwindow = 0.5\n").key(),
            "metrics");
  EXPECT_EQ(parse_error(kHead + kPath + rotor("main", "") +
                        "[[observer]]\nname = \"m\"\nposition = [0, 0, 1]\nstart = 0.5\n"
                        "end = 1.0\nsamples = 10\n[metrics]\nprocedure = \"approach\"\n")
                .key(),
            "metrics.maximum_take_off_mass");
  EXPECT_EQ(parse_error(kHead + kPath + rotor("main", "") +
                        "[[observer]]\nname = \"m\"\nposition = [0, 0, 1]\nstart = 0.5\n"
                        "end = 1.0\nsamples = 10\n[metrics]\nwindow = 2.0\n")
                .key(),
            "metrics.window");  // longer than the 0.5 s record
}
