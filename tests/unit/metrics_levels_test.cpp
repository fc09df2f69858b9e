// Level histories, the 10 dB-down interval and SEL / LAmax (issue 5).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rotornoise/core/constants.hpp"
#include "rotornoise/metrics/decibels.hpp"
#include "rotornoise/metrics/frequency_weighting.hpp"
#include "rotornoise/metrics/level_history.hpp"
#include "rotornoise/metrics/sound_exposure.hpp"
#include "rotornoise/metrics/ten_db_down.hpp"

using namespace rotornoise;
using namespace rotornoise::metrics;

namespace {

std::vector<double> sine(std::size_t samples, double sample_rate, double frequency,
                         double amplitude) {
  std::vector<double> signal(samples);
  for (std::size_t n = 0; n < samples; ++n) {
    signal[n] = amplitude * std::sin(2.0 * pi * frequency * static_cast<double>(n) / sample_rate);
  }
  return signal;
}

}  // namespace

TEST(MetricsLevelHistory, SineOfOnePascalRmsIs94Decibels) {
  // 1 Pa rms: 20 log10(1 / 20e-6) = 93.9794 dB. Each 0.5 s Hann record holds
  // 500 periods of the 1 kHz tone, so the window-weighted mean square equals
  // the true one to ~1e-6 (the weighted cos(2wt) term averages out); 0.001 dB
  // covers it. OASPL(A) = OASPL + A(1 kHz), and A(1 kHz) is within 0.001 dB of 0.
  const double fs = 24000.0;
  const std::vector<double> p =
      sine(static_cast<std::size_t>(3.0 * fs), fs, 1000.0, std::sqrt(2.0));
  const LevelHistory history = level_history(p, fs, {});
  ASSERT_EQ(history.time.size(), 6u);
  EXPECT_NEAR(history.record_step, 0.5, 1e-12);
  EXPECT_NEAR(history.time[0], 0.25 - 0.5 / fs, 1e-12);
  EXPECT_EQ(history.last_band, 10);  // 12.5 kHz's upper edge is above 12 kHz
  for (std::size_t i = 0; i < history.time.size(); ++i) {
    EXPECT_NEAR(history.oaspl[i], 93.9794, 0.001);
    EXPECT_NEAR(history.oaspl_a[i], 93.9794, 0.002);
    EXPECT_NEAR(history.band_levels[i][static_cast<std::size_t>(0 - history.first_band)], 93.9794,
                0.001);
  }
}

TEST(MetricsLevelHistory, AWeightingOfALowTone) {
  // A 100 Hz tone of 1 Pa rms (50 periods per record): OASPL(A) is 94 dB
  // plus A(100 Hz) = -19.1 dB; same 0.002 dB as above.
  const double fs = 8000.0;
  const std::vector<double> p = sine(static_cast<std::size_t>(2.0 * fs), fs, 100.0, std::sqrt(2.0));
  const LevelHistory history = level_history(p, fs, {0.5, 0.25, WindowKind::hann, -20, 13});
  ASSERT_EQ(history.time.size(), 7u);
  for (const double level : history.oaspl_a) {
    EXPECT_NEAR(level, 93.9794 + a_weighting_db(100.0), 0.002);
  }
}

TEST(MetricsLevelHistory, RejectsTooShortRecords) {
  const std::vector<double> p(100, 0.0);
  EXPECT_THROW(level_history(p, 1000.0, {}), std::invalid_argument);
}

TEST(MetricsTenDbDown, PicksRecordsClosestToTheThreshold) {
  // Max 90 at index 3, threshold 80: 79.9 (index 1) is closer than 83 (index 2),
  // 78 (index 6) is farther than 81 (index 5).
  const std::vector<double> levels{60.0, 79.9, 83.0, 90.0, 85.0, 81.0, 78.0, 50.0};
  const RecordRange range = ten_db_down_range(levels);
  EXPECT_EQ(range.maximum, 3u);
  EXPECT_EQ(range.first, 1u);
  EXPECT_EQ(range.last, 5u);
}

TEST(MetricsTenDbDown, SaysWhenTheRecordCutsTheEventShort) {
  // Inside: both neighbours of the interval are below 80 dB, even when the
  // closest-record rule moves an end onto the record's first or last record.
  const std::vector<double> inside{79.0, 83.0, 90.0, 85.0, 79.5};
  const RecordRange closed = ten_db_down_range(inside);
  EXPECT_EQ(closed.first, 0u);  // 79 is closer to 80 than 83
  EXPECT_EQ(closed.last, 4u);
  EXPECT_TRUE(closed.complete());
  // The first record is at 82 >= 80: the event began before the record.
  const RecordRange early = ten_db_down_range(std::vector<double>{82.0, 90.0, 85.0, 60.0});
  EXPECT_TRUE(early.cut_at_start);
  EXPECT_FALSE(early.cut_at_end);
  EXPECT_FALSE(early.complete());
  // The last record is still at 88: the event goes on after it.
  const RecordRange late = ten_db_down_range(std::vector<double>{60.0, 90.0, 88.0});
  EXPECT_FALSE(late.cut_at_start);
  EXPECT_TRUE(late.cut_at_end);
  // A record wholly within 10 dB of its maximum is cut at both ends.
  const RecordRange flat = ten_db_down_range(std::vector<double>(5, 72.5));
  EXPECT_TRUE(flat.cut_at_start && flat.cut_at_end);
}

TEST(MetricsTenDbDown, KeepsDipsBetweenTheCrossings) {
  // The interval runs from the first crossing to the last, dips included.
  const std::vector<double> levels{50.0, 85.0, 70.0, 90.0, 50.0, 82.0, 40.0};
  const RecordRange range = ten_db_down_range(levels);
  EXPECT_EQ(range.first, 1u);
  EXPECT_EQ(range.last, 5u);
}

TEST(MetricsSoundExposure, ConstantLevelOverKnownDuration) {
  // SEL of a constant L over T = n dt is L + 10 log10(T / 1 s) exactly
  // (every record is at the maximum, so all are inside); 1e-12 is round-off.
  const std::vector<double> levels(37, 72.5);
  const SoundExposure exposure = sound_exposure(levels, 0.5);
  EXPECT_NEAR(exposure.sel, 72.5 + 10.0 * std::log10(18.5), 1e-12);
  EXPECT_DOUBLE_EQ(exposure.la_max, 72.5);
  EXPECT_EQ(exposure.range.first, 0u);
  EXPECT_EQ(exposure.range.last, 36u);
}

TEST(MetricsSoundExposure, IgnoresRecordsOutsideTheTenDbDownPoints) {
  // Records 20 dB below the maximum are outside; SEL = 10 log10((10^8 + 2 * 10^7.5) * 0.5).
  const std::vector<double> levels{60.0, 75.0, 80.0, 75.0, 60.0};
  const SoundExposure exposure = sound_exposure(levels, 0.5);
  EXPECT_NEAR(exposure.sel, 10.0 * std::log10((1e8 + 2.0 * std::pow(10.0, 7.5)) * 0.5), 1e-12);
}
