#pragma once
// Peak and largest difference of observer pressures, relative to the peak,
// for the tests that compare two runs of the same sources (the PSU-WOPWOP
// compact, surface, mixed-zone and namelist tests), and the check that a
// `rotornoise acoustics` case wrote what the library call computes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <vector>

#include "rotornoise/acoustics/source_time_dominant.hpp"
#include "rotornoise/metrics/pressure_csv.hpp"

namespace rotornoise::test_support {

using PressurePart = std::vector<double> acoustics::ObserverPressure::*;

/// max |p| of one part (thickness, loading or total) over every observer and time.
inline double peak(const std::vector<acoustics::ObserverPressure>& p, PressurePart part) {
  double value = 0.0;
  for (const acoustics::ObserverPressure& o : p) {
    for (const double x : o.*part) {
      value = std::max(value, std::abs(x));
    }
  }
  return value;
}

/// max |a - b| / max |b| of one part over every observer and time.
inline double difference(const std::vector<acoustics::ObserverPressure>& a,
                         const std::vector<acoustics::ObserverPressure>& b, PressurePart part) {
  double error = 0.0;
  for (std::size_t o = 0; o < a.size(); ++o) {
    for (std::size_t i = 0; i < (a[o].*part).size(); ++i) {
      error = std::max(error, std::abs((a[o].*part)[i] - (b[o].*part)[i]));
    }
  }
  return error / peak(b, part);
}

/// Expects the observer CSV `csv_path` (columns thickness, loading, total)
/// to hold `expected`'s `parts`, each sample within `relative` of the peak of
/// its total.
inline void expect_csv_holds(const std::filesystem::path& csv_path,
                             const acoustics::ObserverPressure& expected,
                             std::initializer_list<PressurePart> parts, double relative) {
  const metrics::PressureRecord csv = metrics::read_pressure_csv(csv_path);
  ASSERT_EQ(csv.time.size(), expected.total.size());
  const double scale = peak({expected}, &acoustics::ObserverPressure::total);
  for (const PressurePart part : parts) {
    const std::size_t column = part == &acoustics::ObserverPressure::thickness ? 0
                               : part == &acoustics::ObserverPressure::loading ? 1
                                                                               : 2;
    for (std::size_t i = 0; i < csv.time.size(); ++i) {
      EXPECT_NEAR(csv.pressure[column][i], (expected.*part)[i], relative * scale)
          << "column " << column << ", sample " << i;
    }
  }
}

}  // namespace rotornoise::test_support
