// A PSU-WOPWOP patch file with a surface zone and a compact zone (the blade
// surface and its lifting line, as VSP2WOPWOP writes them) run from one file
// set (acoustics/wopwop_stored_sources.hpp): the compact zones through the
// compact F1A, the surface zones through the surface F1A, the two p'(t)
// added; against the compact-only and surface-only files run apart, and the
// `rotornoise acoustics` case on the files with its summary.json.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "observer_pressure_difference.hpp"
#include "rotornoise/acoustics/acoustics_case.hpp"
#include "rotornoise/acoustics/acoustics_run.hpp"
#include "rotornoise/acoustics/source_time_dominant.hpp"
#include "rotornoise/acoustics/wopwop_stored_sources.hpp"
#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/error.hpp"
#include "rotornoise/io/wopwop_functional.hpp"
#include "rotornoise/io/wopwop_patch.hpp"
#include "rotornoise/metrics/pressure_csv.hpp"
#include "unit/acoustics_case_observer.hpp"

using namespace rotornoise;
using namespace rotornoise::acoustics;
using test_support::peak;

namespace {

const Medium air{1.226, 340.0};
// One revolution T = 2^-5 s in 64 steps (exact float32 times k T / 64).
constexpr double period = 0.03125;
constexpr std::size_t steps = 64;
const double omega = 2.0 * pi / period;  // 201 rad/s: tip Mach 0.59 at r = 1 m
constexpr std::size_t chord_nodes = 17;  // i: closed loop, the last node is the first
constexpr std::size_t span_nodes = 8;    // j; also the lifting line's nodes

// The blade in its frame: an elliptic section (chord 0.12 m, thickness
// 0.03 m) from r = 0.3 m to 1 m along x, moving towards +y.
Vec3 body_node(std::size_t i, std::size_t j) {
  const double theta = 2.0 * pi * static_cast<double>(i) / static_cast<double>(chord_nodes - 1);
  const double r = 0.3 + 0.7 * static_cast<double>(j) / static_cast<double>(span_nodes - 1);
  return {r, 0.06 * std::cos(theta), 0.015 * std::sin(theta)};
}

// Area vector of each node: a quarter of the vector area of every adjacent cell.
std::vector<Vec3> node_areas() {
  std::vector<Vec3> areas(chord_nodes * span_nodes);
  for (std::size_t j = 0; j + 1 < span_nodes; ++j) {
    for (std::size_t i = 0; i + 1 < chord_nodes; ++i) {
      const Vec3 cell = cross(body_node(i + 1, j + 1) - body_node(i, j),
                              body_node(i, j + 1) - body_node(i + 1, j)) *
                        0.5;
      for (const std::size_t node : {i + j * chord_nodes, i + 1 + j * chord_nodes,
                                     i + 1 + (j + 1) * chord_nodes, i + (j + 1) * chord_nodes}) {
        areas[node] += cell * 0.25;
      }
    }
  }
  return areas;
}

Vec3 rotate(const Vec3& v, double psi) {
  return {std::cos(psi) * v.x - std::sin(psi) * v.y, std::sin(psi) * v.x + std::cos(psi) * v.y,
          v.z};
}

std::array<float, 3> to_float(const Vec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

// The blade surface zone: nodes and area vectors at every step, one period.
io::WopwopPatchZone blade_zone() {
  const std::vector<Vec3> areas = node_areas();
  io::WopwopPatchZone zone;
  zone.name = "blade";
  zone.i_max = chord_nodes;
  zone.j_max = span_nodes;
  zone.period = static_cast<float>(period);
  for (std::size_t k = 0; k < steps; ++k) {
    const double t = period * static_cast<double>(k) / static_cast<double>(steps);
    io::WopwopGeometryStep g;
    g.time = static_cast<float>(t);
    for (std::size_t j = 0; j < span_nodes; ++j) {
      for (std::size_t i = 0; i < chord_nodes; ++i) {
        g.positions.push_back(to_float(rotate(body_node(i, j), omega * t)));
        g.normals.push_back(to_float(rotate(areas[i + j * chord_nodes], omega * t)));
      }
    }
    zone.steps.push_back(std::move(g));
  }
  return zone;
}

// The lifting line: 1 x span_nodes nodes on the blade axis.
io::WopwopPatchZone line_zone() {
  io::WopwopPatchZone zone;
  zone.name = "line";
  zone.i_max = 1;
  zone.j_max = span_nodes;
  zone.period = static_cast<float>(period);
  for (std::size_t k = 0; k < steps; ++k) {
    const double t = period * static_cast<double>(k) / static_cast<double>(steps);
    io::WopwopGeometryStep g;
    g.time = static_cast<float>(t);
    for (std::size_t j = 0; j < span_nodes; ++j) {
      g.positions.push_back(to_float(rotate({body_node(0, j).x, 0.0, 0.0}, omega * t)));
      g.normals.push_back({0.0f, 0.0f, 1.0f});
    }
    zone.steps.push_back(std::move(g));
  }
  return zone;
}

io::WopwopPatchFile patch_of(std::vector<io::WopwopPatchZone> zones) {
  io::WopwopPatchFile patch;
  patch.units = "Pa";
  patch.time_type = io::WopwopTimeType::periodic;
  patch.zones = std::move(zones);
  return io::decode_wopwop_patch(io::encode_wopwop_patch(patch), "patch.dat");
}

// Loading vectors of zone `number` (negative: no thickness) rotating with the
// blade: on the surface, Pa (suction growing with r); on the line, N (thrust
// and in-plane reaction on the fluid, -fn e_z + fc e_motion).
io::WopwopFunctionalZone loads(bool surface, std::int32_t number) {
  io::WopwopFunctionalZone zone;
  zone.name = surface ? "blade" : "line";
  zone.zone_number = std::abs(number);
  zone.compute_thickness = number > 0;
  zone.i_max = surface ? chord_nodes : 1;
  zone.j_max = span_nodes;
  zone.period = static_cast<float>(period);
  const std::size_t points = surface ? chord_nodes * span_nodes : span_nodes;
  for (std::size_t k = 0; k < steps; ++k) {
    const double t = period * static_cast<double>(k) / static_cast<double>(steps);
    io::WopwopFunctionalStep f;
    f.time = static_cast<float>(t);
    std::vector<Vec3> values;
    for (std::size_t p = 0; p < points; ++p) {
      const double r = body_node(0, p % span_nodes).x;
      values.push_back(
          rotate(surface ? Vec3{0.0, 50.0, -400.0 * r} : Vec3{0.0, 2.0, -20.0 * r}, omega * t));
    }
    for (int c = 0; c < 3; ++c) {
      for (const Vec3& v : values) {
        f.values.push_back(static_cast<float>(c == 0 ? v.x : c == 1 ? v.y : v.z));
      }
    }
    zone.steps.push_back(std::move(f));
  }
  return zone;
}

io::WopwopFunctionalFile functional_of(std::int32_t patch_zones,
                                       std::vector<io::WopwopFunctionalZone> zones) {
  io::WopwopFunctionalFile file;
  file.patch_zone_count = patch_zones;
  file.time_type = io::WopwopTimeType::periodic;
  file.data = io::WopwopFunctionalData::loading_vector;
  file.zones = std::move(zones);
  return io::decode_wopwop_functional(io::encode_wopwop_functional(file), "loading.dat");
}

// The lifting line's compact thickness volumes, m^3 (0.064 c^2 dr).
std::vector<double> line_volumes() {
  return std::vector<double>(span_nodes, 0.064 * 0.12 * 0.12 * 0.1);
}

std::vector<Observer> observers() {
  const UniformTimeGrid grid{0.02, period / 64.0, 64};
  return {{"in_plane", {5.0, 0.0, 0.0}, {}, grid}, {"below", {3.5, 0.0, -3.5}, {}, grid}};
}

TEST(AcousticsWopwopMixed, MixedPatchIsTheSumOfTheCompactAndSurfaceRuns) {
  const std::vector<Observer> mics = observers();
  SourceTimeDominantOptions options;
  options.periodic_period = period;
  const io::WopwopPatchFile mixed = patch_of({blade_zone(), line_zone()});
  const io::WopwopPatchFile surface_only = patch_of({blade_zone()});
  const io::WopwopPatchFile line_only = patch_of({line_zone()});
  const io::WopwopFunctionalFile line_loads = functional_of(1, {loads(false, -1)});
  const auto p_line = source_time_dominant_pressure(
      compact_sources_from_wopwop(line_only, &line_loads, line_volumes(), "line").history, mics,
      air, options);
  // VSP2WOPWOP's layout (loads on the line only, zone -2; the blade surface
  // thickness only), then loading vectors on both zones.
  for (const bool surface_loads : {false, true}) {
    const io::WopwopFunctionalFile mixed_loads =
        surface_loads ? functional_of(2, {loads(true, 1), loads(false, -2)})
                      : functional_of(2, {loads(false, -2)});
    const io::WopwopFunctionalFile blade_loads = functional_of(1, {loads(true, 1)});
    const WopwopStoredSources sources =
        wopwop_stored_sources(mixed, &mixed_loads, line_volumes(), air, "mixed");
    EXPECT_EQ(sources.kind(), "compact+surface");
    EXPECT_EQ(sources.element_count(), span_nodes + chord_nodes * span_nodes);
    EXPECT_EQ(sources.time_count(), steps);
    EXPECT_EQ(sources.period(), period);
    EXPECT_EQ(sources.compact->history.element_name(0), "line node 1");
    EXPECT_EQ(sources.surface->history.element_name(0), "blade node 1");
    const auto p_mixed = stored_sources_pressure(sources, mics, air, {});
    const auto p_surface = source_time_dominant_pressure(
        surface_sources_from_wopwop(surface_only, surface_loads ? &blade_loads : nullptr, air,
                                    "surface")
            .history,
        mics, air, options);
    // The same histories from both file sets and one addition per sample:
    // equal bit for bit, thickness and loading separately.
    for (std::size_t o = 0; o < mics.size(); ++o) {
      for (std::size_t i = 0; i < mics[o].grid.count; ++i) {
        EXPECT_EQ(p_mixed[o].thickness[i], p_line[o].thickness[i] + p_surface[o].thickness[i]);
        EXPECT_EQ(p_mixed[o].loading[i], p_line[o].loading[i] + p_surface[o].loading[i]);
        EXPECT_EQ(p_mixed[o].total[i], p_line[o].total[i] + p_surface[o].total[i]);
      }
    }
    std::printf(
        "mixed patch (%s): peaks thickness %.3g Pa (line %.3g, surface %.3g), loading %.3g Pa "
        "(line %.3g, surface %.3g)\n",
        surface_loads ? "loads on both zones" : "loads on the line",
        peak(p_mixed, &ObserverPressure::thickness), peak(p_line, &ObserverPressure::thickness),
        peak(p_surface, &ObserverPressure::thickness), peak(p_mixed, &ObserverPressure::loading),
        peak(p_line, &ObserverPressure::loading), peak(p_surface, &ObserverPressure::loading));
    // Both kinds contribute to both parts (or the sum would test nothing).
    EXPECT_GT(peak(p_line, &ObserverPressure::thickness), 0.0);
    EXPECT_GT(peak(p_surface, &ObserverPressure::thickness), 0.0);
    EXPECT_GT(peak(p_line, &ObserverPressure::loading), 0.0);
    EXPECT_EQ(peak(p_surface, &ObserverPressure::loading) > 0.0, surface_loads);
  }
  // Volumes belong to compact zones: refused without one, naming the field.
  try {
    wopwop_stored_sources(surface_only, nullptr, line_volumes(), air, "surface");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "volumes");
  }
}

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("rotornoise_wopwop_mixed_" + name + "_" +
       std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(AcousticsWopwopMixed, AcousticsCaseRunsBothKindsAndSaysSo) {
  const std::filesystem::path dir = scratch("case");
  const io::WopwopPatchFile patch = patch_of({blade_zone(), line_zone()});
  const io::WopwopFunctionalFile loading = functional_of(2, {loads(true, 1), loads(false, -2)});
  io::write_wopwop_patch(dir / "mixed_patch.dat", patch);
  io::write_wopwop_functional(dir / "mixed_loading.dat", loading);
  {
    std::ofstream out(dir / "line_volumes.csv");
    out << "# compact thickness volumes of the lifting line\nzone,node,volume\n"
        << std::setprecision(17);
    for (std::size_t j = 0; j < span_nodes; ++j) {
      out << "line," << j + 1 << "," << line_volumes()[j] << "\n";
    }
  }
  const std::vector<Observer> mics = observers();
  {
    std::ofstream out(dir / "case.toml");
    out << "[case]\nname = \"mixed\"\n[medium]\ndensity = 1.226\nspeed_of_sound = 340.0\n"
        << "[sources]\npatch = \"mixed_patch.dat\"\nfunctional = \"mixed_loading.dat\"\n"
        << "volumes = \"line_volumes.csv\"\n"
        << test_support::observer_table(mics[0]);
  }
  AcousticsRunOptions options;
  options.output_directory = dir / "out";
  const AcousticsRunSummary summary =
      run_acoustics_case(load_acoustics_case(dir / "case.toml"), options);
  EXPECT_EQ(summary.elements, span_nodes + chord_nodes * span_nodes);
  EXPECT_EQ(summary.source_times, steps);
  std::ifstream json_file(dir / "out/summary.json");
  const nlohmann::json json = nlohmann::json::parse(json_file);
  EXPECT_EQ(json["sources"]["kind"], "compact+surface");
  EXPECT_EQ(json["sources"]["compact_elements"], span_nodes);
  EXPECT_EQ(json["sources"]["surface_elements"], chord_nodes * span_nodes);
  EXPECT_EQ(json["run"]["periodic"], true);

  // The case runs what the library runs on the same files: equal to the
  // CSV's 10 significant digits.
  const WopwopStoredSources sources =
      wopwop_stored_sources(patch, &loading, line_volumes(), air, "memory");
  const auto expected = stored_sources_pressure(sources, std::span(mics).first(1), air, {});
  test_support::expect_csv_holds(
      dir / "out/observer_in_plane.csv", expected[0],
      {&ObserverPressure::thickness, &ObserverPressure::loading, &ObserverPressure::total}, 1e-9);
  std::filesystem::remove_all(dir);
}

}  // namespace
