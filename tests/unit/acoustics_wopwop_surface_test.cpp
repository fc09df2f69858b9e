// Surface (non-compact) patches of PSU-WOPWOP files run through the surface
// F1A pipeline (acoustics/wopwop_surface_sources.hpp): a rotating blade
// surface encoded as aperiodic and as periodic files against the direct
// surface-panel computation on the same surface with exact kinematics, the
// `rotornoise acoustics` case on the files, and the errors for what is not
// supported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "observer_pressure_difference.hpp"
#include "rotornoise/acoustics/acoustics_case.hpp"
#include "rotornoise/acoustics/acoustics_run.hpp"
#include "rotornoise/acoustics/source_time_dominant.hpp"
#include "rotornoise/acoustics/wopwop_surface_sources.hpp"
#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/error.hpp"
#include "rotornoise/io/wopwop_functional.hpp"
#include "rotornoise/io/wopwop_patch.hpp"
#include "unit/acoustics_case_observer.hpp"
#include "unit/expect_mentions.hpp"
#include "wopwop_rotating_blade.hpp"

using namespace rotornoise;
using namespace rotornoise::acoustics;
using test_support::difference;
using test_support::expect_mentions;
using test_support::peak;
using namespace rotornoise::test_support::rotating_blade;

namespace {

const Medium air{1.226, 340.0};

TEST(AcousticsWopwopSurface, RotatingBladeFilesMatchTheDirectSurfaceRun) {
  const std::vector<Observer> mics = observers();
  for (const bool periodic : {false, true}) {
    // Aperiodic: 1.5 revolutions (the observer window needs tau up to 0.09 s);
    // periodic: one revolution, repeated.
    const std::size_t count = periodic ? steps_per_revolution : 3 * steps_per_revolution / 2 + 1;
    io::WopwopPatchFile patch;
    io::WopwopFunctionalFile loading;
    blade_files(count, periodic, patch, loading);
    round_trip(patch, loading);
    const WopwopSurfaceSources sources =
        surface_sources_from_wopwop(patch, &loading, air, "blade_patch.dat");
    EXPECT_EQ(sources.history.element_count(), chord_nodes * span_nodes);
    EXPECT_EQ(sources.history.time_count(), count);
    EXPECT_EQ(sources.period, periodic ? period : 0.0);
    EXPECT_EQ(sources.history.element_name(30), "blade node 31");
    SourceTimeDominantOptions options;
    options.periodic_period = sources.period;
    const auto p_files = source_time_dominant_pressure(sources.history, mics, air, options);
    const auto p_direct = source_time_dominant_pressure(direct_history(count), mics, air, options);
    const double thickness = difference(p_files, p_direct, &ObserverPressure::thickness);
    const double loading_error = difference(p_files, p_direct, &ObserverPressure::loading);
    const double total = difference(p_files, p_direct, &ObserverPressure::total);
    std::printf(
        "%s blade files vs direct surface run, / peak: thickness %.2e (peak %.3g Pa), loading "
        "%.2e (peak %.3g Pa), total %.2e\n",
        periodic ? "periodic" : "aperiodic", thickness,
        peak(p_direct, &ObserverPressure::thickness), loading_error,
        peak(p_direct, &ObserverPressure::loading), total);
    // Two error sources at omega h = 2 pi / 256 = 0.0245: the second-order
    // differences of y, n and L (truncation ~ (omega h)^2 / 6 = 1.0e-4 of v
    // and dn/dtau), and the float32 rounding of y (6e-8 m at r = 1 m)
    // amplified by the second difference into dv/dtau (~ 4 x 6e-8 / h^2 =
    // 4 m/s^2, 4e-4 of omega^2 r). Thickness noise is a small residue of
    // cancelling panel contributions, so both are amplified there. Measured
    // (thickness, loading): 1.6e-3, 2.0e-4 at 128 steps per revolution
    // (truncation: x4 per halving of h for the loading), 6.0e-4, 5.1e-5 at
    // 256, 1.85e-3, 1.7e-5 at 512 (rounding: x4 per halving of h for the
    // thickness); 256 is near the optimum. Bounds: 1.5x the measured values.
    EXPECT_LT(thickness, 9e-4);
    EXPECT_LT(loading_error, 8e-5);
    EXPECT_LT(total, 4e-4);
  }
}

TEST(AcousticsWopwopSurface, FaceCentredAndUnstructuredZones) {
  const std::vector<Observer> mics = observers();
  const std::size_t count = steps_per_revolution;
  SourceTimeDominantOptions options;
  options.periodic_period = period;
  // Face-centred: one panel per cell, at the mean of its nodes.
  io::WopwopPatchFile patch;
  io::WopwopFunctionalFile loading;
  blade_files(count, true, patch, loading, io::WopwopCentering::face);
  round_trip(patch, loading);
  const WopwopSurfaceSources faces =
      surface_sources_from_wopwop(patch, &loading, air, "blade_patch.dat");
  EXPECT_EQ(faces.history.element_count(), (chord_nodes - 1) * (span_nodes - 1));
  EXPECT_EQ(faces.history.element_name(0), "blade face 1");
  const auto p_faces = source_time_dominant_pressure(faces.history, mics, air, options);
  const auto p_direct = source_time_dominant_pressure(
      direct_history(count, io::WopwopCentering::face), mics, air, options);
  const double face_error = difference(p_faces, p_direct, &ObserverPressure::total);
  std::printf("face-centred blade files vs direct surface run: total %.2e of the peak\n",
              face_error);
  // The same error sources as the node-centred files (previous test, total
  // 2.4e-4 measured); the centroids are means of float32 nodes, rounded
  // alike. Bound: that test's.
  EXPECT_LT(face_error, 4e-4);

  // Unstructured: the same nodes and quadrilaterals, node-centred: the same
  // panels, so the same p'(t) to the last bit.
  blade_files(count, true, patch, loading);
  io::WopwopPatchFile unstructured = patch;
  unstructured.structured = false;
  io::WopwopPatchZone& zone = unstructured.zones[0];
  zone.node_count = zone.i_max * zone.j_max;
  for (std::int32_t j = 0; j + 1 < zone.j_max; ++j) {
    for (std::int32_t i = 0; i + 1 < zone.i_max; ++i) {
      const std::int32_t n = 1 + i + j * zone.i_max;  // 1-based
      zone.faces.push_back({n, n + 1, n + 1 + zone.i_max, n + zone.i_max});
    }
  }
  zone.i_max = 0;
  zone.j_max = 0;
  io::WopwopFunctionalFile unstructured_loading = loading;
  unstructured_loading.structured = false;
  unstructured_loading.zones[0].point_count = zone.node_count;
  unstructured_loading.zones[0].i_max = 0;
  unstructured_loading.zones[0].j_max = 0;
  round_trip(patch, loading);
  round_trip(unstructured, unstructured_loading);
  const auto p_structured = source_time_dominant_pressure(
      surface_sources_from_wopwop(patch, &loading, air, "s").history, mics, air, options);
  const auto p_unstructured = source_time_dominant_pressure(
      surface_sources_from_wopwop(unstructured, &unstructured_loading, air, "u").history, mics, air,
      options);
  for (std::size_t o = 0; o < mics.size(); ++o) {
    EXPECT_EQ(p_unstructured[o].total, p_structured[o].total);
  }
}

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("rotornoise_wopwop_surface_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(AcousticsWopwopSurface, AcousticsCaseRunsSurfaceFiles) {
  io::WopwopPatchFile patch;
  io::WopwopFunctionalFile loading;
  blade_files(steps_per_revolution, true, patch, loading);
  const std::filesystem::path dir = scratch("case");
  io::write_wopwop_patch(dir / "blade_patch.dat", patch);
  io::write_wopwop_functional(dir / "blade_loading.dat", loading);
  const std::vector<Observer> mics = observers();
  {
    std::ofstream out(dir / "case.toml");
    out << "[case]\nname = \"blade-surface\"\n[medium]\ndensity = 1.226\nspeed_of_sound = 340.0\n"
        << "[sources]\npatch = \"blade_patch.dat\"\nfunctional = \"blade_loading.dat\"\n"
        << test_support::observer_table(mics[0]);
  }
  AcousticsRunOptions options;
  options.output_directory = dir / "out";
  const AcousticsRunSummary summary =
      run_acoustics_case(load_acoustics_case(dir / "case.toml"), options);
  EXPECT_EQ(summary.elements, chord_nodes * span_nodes);
  EXPECT_EQ(summary.source_times, steps_per_revolution);
  // The case runs the same history as the library call (same files, same
  // periodic extension): equal to the CSV's printed precision.
  round_trip(patch, loading);
  const WopwopSurfaceSources sources = surface_sources_from_wopwop(patch, &loading, air, "memory");
  SourceTimeDominantOptions settings;
  settings.periodic_period = sources.period;
  const auto expected =
      source_time_dominant_pressure(sources.history, std::span(mics).first(1), air, settings);
  test_support::expect_csv_holds(dir / "out/observer_in_plane.csv", expected[0],
                                 {&ObserverPressure::total}, 1e-9);
  // Surface patches take their thickness from the surface: no volumes file.
  {
    std::ofstream out(dir / "case_volumes.toml");
    out << "[case]\nname = \"v\"\n[sources]\npatch = \"blade_patch.dat\"\nvolumes = \"v.csv\"\n"
        << "[[observer]]\nname = \"a\"\nposition = [5.0, 0.0, 0.0]\nstart = 0.03\nend = 0.04\n"
        << "samples = 4\n";
  }
  options.output_directory = dir / "out_volumes";
  try {
    run_acoustics_case(load_acoustics_case(dir / "case_volumes.toml"), options);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "sources.volumes");
  }
  std::filesystem::remove_all(dir);
}

// Runs the adapter and returns the message of its InputError ("" if none).
std::string error_of(const io::WopwopPatchFile& patch, const io::WopwopFunctionalFile* loading) {
  try {
    surface_sources_from_wopwop(patch, loading, air, "blade_patch.dat");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(AcousticsWopwopSurface, UnsupportedCombinationsNameTheZoneAndField) {
  io::WopwopPatchFile patch;
  io::WopwopFunctionalFile loading;
  blade_files(8, false, patch, loading);
  EXPECT_EQ(error_of(patch, &loading), "");

  io::WopwopFunctionalFile rotating = loading;  // loading vectors in the rotating frame
  rotating.data = io::WopwopFunctionalData::loading_vector;
  for (io::WopwopFunctionalStep& step : rotating.zones[0].steps) {
    step.values.resize(3 * step.values.size());
  }
  rotating.frame = io::WopwopReferenceFrame::rotating_ground_fixed;
  expect_mentions(error_of(patch, &rotating), {"blade_patch.dat (functional)", "reference frame"});

  io::WopwopFunctionalFile periodic = loading;  // periodic data on aperiodic geometry
  periodic.time_type = io::WopwopTimeType::periodic;
  expect_mentions(error_of(patch, &periodic), {"(functional)", "time type", "aperiodic"});

  io::WopwopFunctionalFile late = loading;  // a time that differs from the patch's
  late.zones[0].steps[3].time += 1e-3f;
  expect_mentions(error_of(patch, &late), {"(functional)", "zone 'blade'", "time of step 4"});

  io::WopwopFunctionalFile face = loading;  // centring that differs from the patch's
  face.centering = io::WopwopCentering::face;
  expect_mentions(error_of(patch, &face), {"(functional)", "centering", "node-centred"});

  io::WopwopFunctionalFile coarse = loading;  // fewer points than the zone
  coarse.zones[0].i_max -= 1;
  for (io::WopwopFunctionalStep& step : coarse.zones[0].steps) {
    step.values.resize(static_cast<std::size_t>(coarse.zones[0].i_max) * span_nodes);
  }
  expect_mentions(error_of(patch, &coarse), {"zone 'blade' points", "300 data points"});

  io::WopwopPatchFile no_normals = patch;  // unit-less zero normals
  for (io::WopwopGeometryStep& step : no_normals.zones[0].steps) {
    std::fill(step.normals.begin(), step.normals.end(), std::array<float, 3>{});
  }
  expect_mentions(error_of(no_normals, &loading), {"zone 'blade' normals", "area"});

  io::WopwopPatchFile lines = patch;  // a lifting line only: no surface to run
  lines.zones[0].name = "line";
  lines.zones[0].i_max = 1;
  for (io::WopwopGeometryStep& step : lines.zones[0].steps) {
    step.positions.resize(span_nodes);
    step.normals.resize(span_nodes);
  }
  expect_mentions(error_of(lines, nullptr), {"blade_patch.dat", "zones", "surface zone"});

  io::WopwopPatchFile still = patch;  // constant geometry and constant data
  still.time_type = io::WopwopTimeType::constant;
  still.zones[0].steps.resize(1);
  io::WopwopFunctionalFile steady = loading;
  steady.time_type = io::WopwopTimeType::constant;
  steady.zones[0].steps.resize(1);
  expect_mentions(error_of(still, &steady), {"time type", "constant"});

  io::WopwopPatchFile short_patch = patch;  // too few steps
  short_patch.zones[0].steps.resize(4);
  expect_mentions(error_of(short_patch, nullptr), {"steps", "5"});

  io::WopwopPatchFile uneven = patch;  // non-uniform times
  uneven.zones[0].steps[5].time += 1e-4f;
  expect_mentions(error_of(uneven, nullptr), {"time of step 6", "uniform"});

  io::WopwopPatchFile periodic_patch = patch;  // periods that differ between the files
  periodic_patch.time_type = io::WopwopTimeType::periodic;
  periodic_patch.zones[0].steps.resize(8);
  for (std::size_t k = 0; k < 8; ++k) {
    periodic_patch.zones[0].steps[k].time =
        static_cast<float>(period * static_cast<double>(k) / 8.0);
  }
  periodic_patch.zones[0].period = static_cast<float>(period);
  io::WopwopFunctionalFile other_period = loading;
  other_period.time_type = io::WopwopTimeType::periodic;
  for (std::size_t k = 0; k < 8; ++k) {
    other_period.zones[0].steps[k].time = periodic_patch.zones[0].steps[k].time;
  }
  other_period.zones[0].period = 2.0f * static_cast<float>(period);
  expect_mentions(error_of(periodic_patch, &other_period), {"zone 'blade' period"});

  io::WopwopFunctionalFile flow = loading;  // flow parameters with a zero density
  flow.data = io::WopwopFunctionalData::flow_parameters;
  for (io::WopwopFunctionalStep& step : flow.zones[0].steps) {
    step.values.assign(5 * chord_nodes * span_nodes, 0.0f);
  }
  expect_mentions(error_of(patch, &flow), {"zone 'blade' density of point 1", "positive"});
}

}  // namespace
