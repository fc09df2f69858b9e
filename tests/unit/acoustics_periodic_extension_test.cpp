// The paper's §5.3 extension of recorded sources (acoustics/periodic_extension):
// the last period of a rotor in steady straight flight repeated both ways,
// against the closed-form motion of the same rotor, and the periodicity
// mismatch against loads that are known not to be periodic.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rotornoise/acoustics/periodic_extension.hpp"
#include "rotornoise/core/constants.hpp"

using namespace rotornoise;
using namespace rotornoise::acoustics;

namespace {

constexpr double kOmega = 40.0;                // rad/s
constexpr double kPeriod = 2.0 * pi / kOmega;  // s
constexpr std::size_t kPeriodSteps = 16;
constexpr double kStep = kPeriod / kPeriodSteps;  // s
constexpr double kRadius = 2.0;                   // m
constexpr double kLoad = 50.0;                    // N
const Vec3 kVelocity{-30.0, 2.0, -3.0};           // m/s, inertial

// Two blade tips, half a turn apart, on a hub at kVelocity t, each pushing
// the fluid along its direction of motion plus a little downwards; the load
// grows as 1 + growth t (growth = 0: exactly periodic).
struct Rotor {
  double growth = 0.0;
  Vec3 position(double t, std::size_t blade) const {
    const double azimuth = kOmega * t + pi * static_cast<double>(blade);
    return t * kVelocity + Vec3{kRadius * std::cos(azimuth), kRadius * std::sin(azimuth), 0.0};
  }
  Vec3 load(double t, std::size_t blade) const {
    const double azimuth = kOmega * t + pi * static_cast<double>(blade);
    return (kLoad * (1.0 + growth * t)) * Vec3{-std::sin(azimuth), std::cos(azimuth), -0.1};
  }
};

CompactSourceHistory record(const Rotor& rotor, double first_time, std::size_t samples) {
  std::vector<double> times;
  for (std::size_t k = 0; k < samples; ++k) {
    times.push_back(first_time + static_cast<double>(k) * kStep);
  }
  CompactSourceHistory history(times, 2);
  for (std::size_t k = 0; k < samples; ++k) {
    for (std::size_t blade = 0; blade < 2; ++blade) {
      history.state(k, blade).position = rotor.position(times[k], blade);
      history.state(k, blade).load = rotor.load(times[k], blade);
      history.state(k, blade).volume = 1e-3 * static_cast<double>(blade + 1);
    }
  }
  return history;
}

}  // namespace

TEST(AcousticsPeriodicExtension, RepeatsTheLastPeriodOfASteadyRotorAsItsExactMotion) {
  const Rotor rotor;
  const double first_time = 0.3;
  const std::size_t recorded_samples = kPeriodSteps + 5;  // the last period and a bit more
  const CompactSourceHistory recorded = record(rotor, first_time, recorded_samples);
  const double last_time = recorded.source_times().back();
  // Bounds that are not whole steps away: the extension rounds outwards.
  const PeriodicExtension extension{kPeriodSteps, kVelocity, first_time - 2.3 * kPeriod,
                                    last_time + 1.7 * kPeriod};
  const CompactSourceHistory extended = extend_by_last_period(recorded, extension);

  const auto before = static_cast<std::size_t>(std::ceil(2.3 * kPeriodSteps));
  const auto after = static_cast<std::size_t>(std::ceil(1.7 * kPeriodSteps));
  ASSERT_EQ(extended.time_count(), before + recorded_samples + after);
  EXPECT_LE(extended.source_times().front(), extension.start);
  EXPECT_GE(extended.source_times().back(), extension.end);
  for (std::size_t k = 0; k < extended.time_count(); ++k) {
    const double t = extended.source_times()[k];
    // Uniform to round-off of the times (a few ulps of t / step).
    EXPECT_NEAR(t, first_time + (static_cast<double>(k) - static_cast<double>(before)) * kStep,
                1e-12);
    for (std::size_t blade = 0; blade < 2; ++blade) {
      SCOPED_TRACE(::testing::Message() << "sample " << k << " blade " << blade);
      const CompactSourceState& state = extended.state(k, blade);
      // The recorded and the closed-form motion differ only by the rounding
      // of the sample times and of the translation (|v| t ~ 30 m): 1e-12 m
      // is a few hundred ulps of 30 m. A wrong period or velocity is off by
      // metres; a wrong image by a chord of the circle (0.8 m per step).
      const Vec3 position_error = state.position - rotor.position(t, blade);
      EXPECT_LT(norm(position_error), 1e-12);
      EXPECT_LT(norm(state.load - rotor.load(t, blade)), 1e-11 * kLoad);
      EXPECT_EQ(state.volume, 1e-3 * static_cast<double>(blade + 1));
    }
  }
  // The recorded samples are kept bit for bit.
  for (std::size_t k = 0; k < recorded_samples; ++k) {
    EXPECT_EQ(extended.state(before + k, 1).position.x, recorded.state(k, 1).position.x);
    EXPECT_EQ(extended.state(before + k, 1).load.y, recorded.state(k, 1).load.y);
  }
  const PeriodicityMismatch mismatch = periodicity_mismatch(recorded, extension);
  EXPECT_LT(mismatch.load, 1e-13);
  EXPECT_LT(mismatch.load_rms, 1e-13);
  EXPECT_LT(mismatch.total_load, 1e-13);
  EXPECT_LT(mismatch.position, 1e-12);
}

// A load growing as 1 + a t differs from itself one period earlier by
// a T kLoad; the largest load of the last period is kLoad (1 + a t_last):
// the mismatch is a T / (1 + a t_last). A velocity off by dv leaves the
// positions |dv| T apart.
TEST(AcousticsPeriodicExtension, MismatchMeasuresGrowingLoadsAndAWrongVelocity) {
  Rotor rotor;
  rotor.growth = 0.5;  // 1/s
  const CompactSourceHistory recorded = record(rotor, 1.0, kPeriodSteps + 1);
  const double last_time = recorded.source_times().back();
  const Vec3 velocity_error{0.0, 0.0, 0.25};
  const PeriodicExtension extension{kPeriodSteps, kVelocity + velocity_error, 0.0, 2.0};
  const PeriodicityMismatch mismatch = periodicity_mismatch(recorded, extension);
  const double expected = rotor.growth * kPeriod / (1.0 + rotor.growth * last_time);
  EXPECT_NEAR(mismatch.load, expected, 1e-12);
  // Every element grows alike, so the rms and the total change by as much.
  EXPECT_NEAR(mismatch.load_rms, expected, 1e-12);
  EXPECT_NEAR(mismatch.total_load, expected, 1e-12);
  EXPECT_NEAR(mismatch.position, norm(velocity_error) * kPeriod, 1e-12);
}

TEST(AcousticsPeriodicExtension, RefusesAShortRecordingAZeroPeriodAndUnevenTimes) {
  const Rotor rotor;
  const CompactSourceHistory one_period = record(rotor, 0.0, kPeriodSteps);
  const PeriodicExtension extension{kPeriodSteps, kVelocity, -1.0, 1.0};
  EXPECT_THROW(extend_by_last_period(one_period, extension), std::invalid_argument);
  EXPECT_THROW(periodicity_mismatch(one_period, extension), std::invalid_argument);
  const CompactSourceHistory enough = record(rotor, 0.0, kPeriodSteps + 1);
  EXPECT_THROW(extend_by_last_period(enough, {0, kVelocity, -1.0, 1.0}), std::invalid_argument);
  std::vector<double> uneven;
  for (std::size_t k = 0; k <= kPeriodSteps; ++k) {
    uneven.push_back(static_cast<double>(k) * kStep * (k == 3 ? 1.01 : 1.0));
  }
  EXPECT_THROW(extend_by_last_period(CompactSourceHistory(uneven, 1), extension),
               std::invalid_argument);
}
