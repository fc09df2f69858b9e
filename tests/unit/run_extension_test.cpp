// [acoustics] extension_start / extension_end through a whole `rotornoise run`
// (paper §5.3): a rotor in steady forward flight whose last revolution is
// repeated gives the p'(t) of the same rotor simulated all the way, and the
// keys' errors name the key and say what was expected.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "unit/case_file_error.hpp"
#include "unit/expect_mentions.hpp"
#include "unit/run_case_pressures.hpp"

using namespace rotornoise;

namespace {

// Two blades, R = 1 m, 1200 rpm (one revolution: 0.05 s = 50 steps of
// 7.2 deg), flying at 20 m/s along -x with a rigid wake, so that the wake of
// the start leaves the rotor and the loads settle within a few revolutions.
std::string rotor_case(double collective, double end_time) {
  std::ostringstream text;
  text << R"([case]
name = "extension"
[time]
end = )"
       << end_time << R"(
azimuth_step = 7.2
[wake]
model = "rigid"
[motion]
velocity = [-20.0, 0.0, 0.0]
[[rotor]]
name = "main"
blades = 2
radius = 1.0
rpm = 1200
collective = )"
       << collective << R"(
chordwise_panels = 1
spanwise_panels = 4
[[rotor.station]]
r = 0.2
chord = 0.08
airfoil = "NACA0012"
[[rotor.station]]
r = 1.0
chord = 0.08
airfoil = "NACA0012"
[output]
pressure_format = "npy"
sectional_loads = false
[[observer]]
name = "ahead"
position = [-30.0, 0.0, -5.0]
start = 0.25
end = 0.35
samples = 200
[[observer]]
name = "side"
position = [-5.0, 20.0, -5.0]
start = 0.25
end = 0.35
samples = 200
)";
  return text.str();
}

// Largest |a - b| over the largest |b| in column `column` (1 thickness,
// 2 loading) of every observer.
double relative_difference(const io::NpyArray& a, const io::NpyArray& b, std::size_t column) {
  double difference = 0.0;
  double peak = 0.0;
  for (std::size_t i = column; i < b.values.size(); i += 4) {
    difference = std::max(difference, std::abs(a.values[i] - b.values[i]));
    peak = std::max(peak, std::abs(b.values[i]));
  }
  return difference / peak;
}

// The recorded part: the fifth revolution (0.2 .. 0.25 s, 51 steps), repeated
// over the whole source window of the observers (emission from about 0.16 s).
const std::string kExtension =
    "[acoustics]\nsource_start = 0.1995\nextension_start = 0.0\nextension_end = 0.4\n";

InputError extension_error(const std::string& acoustics) {
  return test_support::case_file_error(rotor_case(8.0, 0.25) + acoustics, "extension.toml");
}

}  // namespace

TEST(RunExtension, RepeatedRevolutionGivesTheNoiseOfTheRotorSimulatedAllTheWay) {
  const test_support::RunPressures simulated = test_support::run_case_pressures(
      rotor_case(8.0, 0.4) + "[acoustics]\nsource_start = 0.0995\n",
      "rotornoise_extension_simulated");
  const test_support::RunPressures extended = test_support::run_case_pressures(
      rotor_case(8.0, 0.25) + kExtension, "rotornoise_extension_repeated");
  ASSERT_EQ(extended.pressures.shape, simulated.pressures.shape);
  // Thickness: the blade kinematics are periodic in the hub frame, so the
  // repeated positions equal the simulated ones to the rounding of 20 m/s
  // times t (measured 3.8e-12 of the peak). A wrong period, image or
  // velocity moves the sources by centimetres to metres: order-one errors.
  EXPECT_LT(relative_difference(extended.pressures, simulated.pressures, 1), 1e-10);
  // Loading: in revolution 5 the loads still drift as the start's wake
  // leaves (the run's load_periodicity_mismatch is 1.7e-3), and the
  // simulated run's emission window spans revolutions 4 to 6, so the two
  // differ by about that drift: 2.1e-3 of the peak measured. Repeating the
  // third revolution, where the mismatch is 0.16, gave 9.7e-2.
  EXPECT_LT(relative_difference(extended.pressures, simulated.pressures, 2), 5e-3);
  EXPECT_NE(extended.summary.find("\"load_periodicity_mismatch\""), std::string::npos);
  EXPECT_EQ(simulated.summary.find("\"load_periodicity_mismatch\""), std::string::npos);
}

TEST(RunExtension, KeysSayWhatTheyExpect) {
  using test_support::expect_mentions;
  const InputError alone = extension_error("[acoustics]\nextension_start = 0.0\n");
  EXPECT_EQ(alone.key(), "acoustics.extension_start");
  expect_mentions(alone.what(), {"extension.toml:", "extension_end", "together"});
  EXPECT_EQ(extension_error("[acoustics]\nextension_start = 1.0\nextension_end = 0.5\n").key(),
            "acoustics.extension_end");
  // Only 25 steps recorded: half a revolution.
  const InputError short_record = extension_error(
      "[acoustics]\nsource_start = 0.2255\nextension_start = 0.0\nextension_end = 0.4\n");
  EXPECT_EQ(short_record.key(), "acoustics.extension_start");
  expect_mentions(short_record.what(), {"one revolution plus one step", "51", "got 25"});
  // 7 deg steps: a revolution is 51.43 steps.
  std::string uneven = rotor_case(8.0, 0.25) + kExtension;
  uneven.replace(uneven.find("azimuth_step = 7.2"), 18, "azimuth_step = 7.0");
  const InputError not_whole = test_support::case_file_error(uneven, "extension.toml");
  EXPECT_EQ(not_whole.key(), "acoustics.extension_start");
  expect_mentions(not_whole.what(), {"whole number of time steps", "51.4", "azimuth_step"});
  const InputError surface = extension_error(kExtension + "thickness = \"surface\"\n");
  EXPECT_EQ(surface.key(), "acoustics.thickness");
  expect_mentions(surface.what(), {"\"compact\"", "extension_start"});
}
