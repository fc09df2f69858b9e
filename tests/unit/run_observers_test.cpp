// The observer keys through a whole `rotornoise run`: an observer carried with
// the aircraft against the same observer given as a constant-velocity one,
// and a rigid ground that doubles p'(t) on the ground plane (observer sets
// and [acoustics] ground fed from the case file into the acoustics).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "unit/run_case_pressures.hpp"

using namespace rotornoise;

namespace {

const std::string kRotor = R"([case]
name = "noise"
[time]
end = 0.05
step = 0.0005
[wake]
model = "rigid"
[[rotor]]
name = "main"
blades = 2
radius = 1.0
rpm = 1200
collective = 8.0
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
)";

const std::string kTimes = "start = 0.05\nend = 0.07\nsamples = 64\n";

// p'(t) of every observer of the run of `text`: (observers, samples, 4).
io::NpyArray run_pressures(const std::string& text, const std::string& folder) {
  return test_support::run_case_pressures(text, folder).pressures;
}

// Column `column` (1 thickness, 2 loading, 3 total) of observer `o`.
std::vector<double> series(const io::NpyArray& p, std::size_t o, std::size_t column) {
  const std::size_t samples = p.shape[1];
  std::vector<double> values(samples);
  for (std::size_t i = 0; i < samples; ++i) {
    values[i] = p.values[(o * samples + i) * 4 + column];
  }
  return values;
}

double peak(const std::vector<double>& values) {
  double largest = 0.0;
  for (const double v : values) {
    largest = std::max(largest, std::abs(v));
  }
  return largest;
}

}  // namespace

// The rotor flies at 20 m/s along -x; a microphone 10 m ahead of the hub
// (body x is aft) and 2 m below it, carried with the body, is the observer at
// (-10, 0, -2) m moving at (-20, 0, 0) m/s: Newton's reception times must
// reproduce the closed-form ones.
TEST(RunObservers, CarriedObserverEqualsConstantVelocityObserver) {
  const std::string text = kRotor + "[motion]\nvelocity = [-20.0, 0.0, 0.0]\n" +
                           "[[observer]]\nname = \"carried\"\nframe = \"aircraft\"\n"
                           "position = [-10.0, 0.0, -2.0]\n" +
                           kTimes +
                           "[[observer]]\nname = \"straight\"\nposition = [-10.0, 0.0, -2.0]\n"
                           "velocity = [-20.0, 0.0, 0.0]\n" +
                           kTimes;
  const io::NpyArray p = run_pressures(text, "rotornoise_run_carried_observer");
  ASSERT_EQ(p.shape[0], 2u);
  for (std::size_t column = 1; column <= 2; ++column) {
    SCOPED_TRACE(column);
    const std::vector<double> carried = series(p, 0, column);
    const std::vector<double> straight = series(p, 1, column);
    ASSERT_GT(peak(straight), 0.0);
    // Newton stops at a step of 1e-13 (1 + t) s; the rotor's signal changes
    // by a fraction ~ 2 pi (blade passage frequency 40 Hz x harmonics) per
    // second of time error, so the pressures agree to far below 1e-9 of their
    // peak; a wrong body axis or sign moves the observer by metres.
    for (std::size_t i = 0; i < carried.size(); ++i) {
      EXPECT_NEAR(carried[i], straight[i], 1e-9 * peak(straight)) << "sample " << i;
    }
  }
}

// On the rigid plane z = z_g the image of every strip is as far away as the
// strip, with its load and velocity mirrored, so F.r_hat and M_r are equal:
// the image doubles p'(t) exactly (method of images, ground_reflection.hpp).
// Above the plane the image arrives later and weaker: no doubling.
TEST(RunObservers, RigidGroundDoublesThePressureOnTheGroundPlane) {
  const std::string observers =
      "[[observer]]\nname = \"above\"\nposition = [10.0, 0.0, 0.0]\n" + kTimes +
      "[[observer_grid]]\nname = \"ground\"\nx_min = 10.0\nx_max = 14.0\nx_count = 2\n"
      "y_min = 0.0\nheight = -5.0\n" +
      kTimes;
  const io::NpyArray free = run_pressures(kRotor + observers, "rotornoise_run_free_field");
  const io::NpyArray rigid =
      run_pressures(kRotor + observers + "[acoustics]\nground = \"rigid\"\nground_height = -5.0\n",
                    "rotornoise_run_rigid_ground");
  ASSERT_EQ(free.shape[0], 3u);
  for (std::size_t o = 1; o < 3; ++o) {
    SCOPED_TRACE(o);
    const std::vector<double> direct = series(free, o, 3);
    const std::vector<double> reflected = series(rigid, o, 3);
    ASSERT_GT(peak(direct), 0.0);
    // The image's distance equals the source's up to the rounding of
    // 2 z_g - z (1e-15 m on 10 m): 1e-12 of the peak is rounding.
    for (std::size_t i = 0; i < direct.size(); ++i) {
      EXPECT_NEAR(reflected[i], 2.0 * direct[i], 1e-12 * peak(direct)) << "sample " << i;
    }
  }
  // 5 m above the plane the image path is 2.3 m longer: the sum differs
  // from twice the direct field by a good fraction of its peak.
  const std::vector<double> direct = series(free, 0, 3);
  const std::vector<double> reflected = series(rigid, 0, 3);
  double largest = 0.0;
  for (std::size_t i = 0; i < direct.size(); ++i) {
    largest = std::max(largest, std::abs(reflected[i] - 2.0 * direct[i]));
  }
  EXPECT_GT(largest, 0.1 * peak(direct));
}
