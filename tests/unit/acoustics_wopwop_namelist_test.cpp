// PSU-WOPWOP case namelists (acoustics/wopwop_namelist.hpp): the Fortran
// namelist syntax, the change-of-base (CB) frame motions applied to stored
// sources (acoustics/wopwop_frame_motion.hpp), a blade at rest in its own
// frame turned by a rotation CB against the same blade written as rotating
// (aperiodic) files and against exact kinematics, a turning and
// translating blade against its closed-form kinematics, the
// `rotornoise acoustics` case with [sources] namelist, and the errors
// (file, line, key) for what is not supported.
#include <gtest/gtest.h>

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
#include "rotornoise/acoustics/wopwop_frame_motion.hpp"
#include "rotornoise/acoustics/wopwop_namelist.hpp"
#include "rotornoise/acoustics/wopwop_stored_sources.hpp"
#include "rotornoise/acoustics/wopwop_surface_sources.hpp"
#include "rotornoise/core/error.hpp"
#include "rotornoise/io/fortran_namelist.hpp"
#include "rotornoise/metrics/pressure_csv.hpp"
#include "unit/acoustics_case_observer.hpp"
#include "wopwop_rotating_blade.hpp"

using namespace rotornoise;
using namespace rotornoise::acoustics;
using namespace rotornoise::test_support::rotating_blade;
using test_support::difference;
using test_support::peak;

namespace {

const Medium air{1.226, 340.0};

// Aperiodic data over 1.5 revolutions (the observers need tau up to 0.09 s).
constexpr std::size_t aperiodic_count = 3 * steps_per_revolution / 2 + 1;

// The blade at rest in its own frame: the rotating files' geometry at t = 0
// (rotation by 0, the body frame exactly) as a constant patch; the surface
// pressure (a scalar: no frame) stays time-dependent.
void blade_at_rest(std::size_t count, bool periodic, io::WopwopPatchFile& patch,
                   io::WopwopFunctionalFile& loading) {
  blade_files(count, periodic, patch, loading);
  patch.time_type = io::WopwopTimeType::constant;
  patch.zones[0].steps.resize(1);
  round_trip(patch, loading);
}

// A KnownFunction rotation about z at the blade's omega.
WopwopChangeOfBase rotation_cb() {
  WopwopChangeOfBase cb;
  cb.omega = omega;
  return cb;
}

std::string message_of(const std::string& text) {
  try {
    parse_wopwop_namelist(text, "case.nam");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// The error's file, line and key.
void expect_error(const std::string& text, int line, const std::string& key,
                  const std::string& part) {
  try {
    parse_wopwop_namelist(text, "case.nam");
    ADD_FAILURE() << "expected an InputError for key " << key;
  } catch (const InputError& error) {
    EXPECT_EQ(error.location().file, "case.nam");
    EXPECT_EQ(error.location().line, line) << error.what();
    EXPECT_EQ(error.key(), key) << error.what();
    EXPECT_NE(std::string(error.what()).find(part), std::string::npos) << error.what();
  }
}

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("rotornoise_wopwop_namelist_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(AcousticsWopwopNamelist, FortranSyntaxGroupsKeysAndValues) {
  const std::string text =
      "! comment line\n"
      "&EnvironmentIn nbSourceContainers = 1, debugLevel=1 /\n"
      "&CB\n"
      "  Title = 'it''s \"here\"'  ! trailing comment\n"
      "  AxisValue = 0, 0.5d0,\n"
      "    1.0E+0\n"
      "  rotation = .true., windframe = F\n"
      "/\n";
  const auto groups = io::parse_fortran_namelist(text, "t.nam");
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[1].name, "CB");
  EXPECT_EQ(groups[1].line, 3);
  ASSERT_EQ(groups[1].entries.size(), 4u);
  EXPECT_EQ(groups[1].entries[0].values[0].text, "it's \"here\"");
  EXPECT_EQ(groups[1].entries[1].line, 5);
  ASSERT_EQ(groups[1].entries[1].values.size(), 3u);
  EXPECT_EQ(groups[1].entries[1].values[1].number, 0.5);
  EXPECT_EQ(groups[1].entries[1].values[2].number, 1.0);
  EXPECT_TRUE(groups[1].entries[2].values[0].logical);
  EXPECT_FALSE(groups[1].entries[3].values[0].logical);
  for (const auto& [bad, key] : std::vector<std::pair<std::string, std::string>>{
           {"&CB\n AxisValue = 3*0.0\n/\n", "AxisValue"},
           {"&ContainerIn\n patchGeometryFile(2) = 'a.dat'\n/\n", "patchGeometryFile"},
           {"&CB\n Title = 'open\n/\n", "CB"},
           {"&CB\n Omega = 1\n", "&CB"}}) {
    try {
      io::parse_fortran_namelist(bad, "t.nam");
      ADD_FAILURE() << bad;
    } catch (const InputError& error) {
      EXPECT_EQ(error.key(), key) << error.what();
      EXPECT_EQ(error.location().file, "t.nam");
      EXPECT_GE(error.location().line, 1);
    }
  }
}

TEST(AcousticsWopwopNamelist, ContainersComposeTheirChangesOfBase) {
  // VSP2WOPWOP's layout (Model360.nam): aircraft translation and tilt, rotor
  // rotation, blade azimuth offset; observers skipped with their CB.
  const std::string text =
      "&EnvironmentIn\n nbSourceContainers = 1\n nbObserverContainers = 1\n"
      " thicknessNoiseFlag = .true.\n/\n"
      "&EnvironmentConstants\n rho = 1.226\n c = 340.0\n/\n"
      "&ObserverIn\n title = 'Observers'\n nt = 16\n nbBase = 1\n/\n"
      "&CB\n Title = 'Observer motion'\n TranslationType = 'KnownFunction'\n"
      " VH = 5, 0, 0\n/\n"
      "&ContainerIn\n Title = 'Aircraft'\n nbContainer = 1\n nbBase = 2\n dTau = 0.001\n/\n"
      "&CB\n Title = 'Aircraft motion'\n TranslationType = 'KnownFunction'\n VH = 10, 0, 0\n/\n"
      "&CB\n Title = 'Tilt'\n AngleType = 'TimeIndependent'\n AxisType = 'TimeIndependent'\n"
      " AxisValue = 0, 2, 0\n angleValue = 0.1\n/\n"
      "&ContainerIn\n Title = 'Rotor'\n nbContainer = 1\n nbBase = 1\n/\n"
      "&CB\n Title = 'Rotation'\n rotation = .true.\n AngleType = 'KnownFunction'\n"
      " Omega = 100\n Psi0 = 0.2\n AxisValue = 0, 0, 1\n/\n"
      "&ContainerIn\n Title = 'Blade 1'\n patchGeometryFile = 'Geom.dat'\n"
      " patchLoadingFile = 'Load.dat'\n nbBase = 1\n/\n"
      "&CB\n Title = 'Offset'\n TranslationType = 'TimeIndependent'\n"
      " TranslationValue = 0.5, 0, 0\n/\n";
  const WopwopNamelist namelist = parse_wopwop_namelist(text, "case.nam");
  ASSERT_EQ(namelist.sources.size(), 1u);
  const WopwopNamelistSource& blade = namelist.sources[0];
  EXPECT_EQ(blade.title, "Blade 1");
  EXPECT_EQ(blade.patch, "Geom.dat");
  EXPECT_EQ(blade.functional, "Load.dat");
  EXPECT_EQ(blade.time_step, 0.001);  // inherited from the aircraft
  ASSERT_EQ(blade.motion.bases.size(), 4u);
  EXPECT_EQ(*namelist.density, 1.226);
  EXPECT_EQ(namelist.sound_speed_line, 8);
  // x_ground = VH t + Ry(0.1) Rz(100 t + 0.2) (x + 0.5 e_x), outermost first.
  const double t = 0.0123;
  const Vec3 x{0.1, 0.7, -0.05};
  const Vec3 inner = x + Vec3{0.5, 0.0, 0.0};
  const double psi = 100.0 * t + 0.2;
  const Vec3 turned{std::cos(psi) * inner.x - std::sin(psi) * inner.y,
                    std::sin(psi) * inner.x + std::cos(psi) * inner.y, inner.z};
  const Vec3 tilted{std::cos(0.1) * turned.x + std::sin(0.1) * turned.z, turned.y,
                    -std::sin(0.1) * turned.x + std::cos(0.1) * turned.z};
  const Vec3 expected = tilted + Vec3{10.0 * t, 0.0, 0.0};
  const Vec3 got = blade.motion.pose(t).point(x);
  EXPECT_NEAR(norm(got - expected), 0.0, 1e-14);
  EXPECT_TRUE(blade.motion.time_dependent());
  EXPECT_EQ(blade.motion.period(), 0.0);  // it translates
}

TEST(AcousticsWopwopNamelist, BladeAtRestTurnedByACbMatchesTheRotatingFiles) {
  const std::vector<Observer> mics = observers();
  WopwopMovingFrame frame;
  frame.motion.bases.push_back(rotation_cb());
  for (const bool periodic : {false, true}) {
    const std::size_t count = periodic ? steps_per_revolution : aperiodic_count;
    io::WopwopPatchFile rest;
    io::WopwopFunctionalFile rest_loading;
    blade_at_rest(count, periodic, rest, rest_loading);
    const WopwopSurfaceSources moved =
        surface_sources_from_wopwop(rest, &rest_loading, air, "blade_patch.dat", &frame);
    EXPECT_EQ(moved.history.time_count(), count);
    EXPECT_EQ(moved.period, periodic ? period : 0.0);
    // The existing rotating (inertial, time-dependent) files of the same blade.
    io::WopwopPatchFile turning;
    io::WopwopFunctionalFile turning_loading;
    blade_files(count, periodic, turning, turning_loading);
    round_trip(turning, turning_loading);
    const WopwopSurfaceSources files =
        surface_sources_from_wopwop(turning, &turning_loading, air, "blade_patch.dat");
    SourceTimeDominantOptions options;
    options.periodic_period = moved.period;
    const auto p_moved = source_time_dominant_pressure(moved.history, mics, air, options);
    const auto p_files = source_time_dominant_pressure(files.history, mics, air, options);
    const auto p_direct = source_time_dominant_pressure(direct_history(count), mics, air, options);
    const double vs_files = difference(p_moved, p_files, &ObserverPressure::total);
    const double thickness = difference(p_moved, p_direct, &ObserverPressure::thickness);
    const double loading = difference(p_moved, p_direct, &ObserverPressure::loading);
    std::printf(
        "%s blade at rest + rotation CB: vs rotating files %.2e (total); vs exact kinematics "
        "thickness %.2e, loading %.2e\n",
        periodic ? "periodic" : "aperiodic", vs_files, thickness, loading);
    // Against the rotating files: both difference the same motion at the same
    // step; the files' positions are float32 (6e-8 m at 1 m), turned here in
    // double, so what differs is that rounding through the second
    // differences (AcousticsWopwopSurface.RotatingBladeFilesMatchTheDirect
    // SurfaceRun: 6.0e-4 thickness, 5.1e-5 loading, 2.4e-4 total of the
    // files against exact kinematics). Against exact kinematics only the
    // truncation (omega h)^2 / 6 = 1.0e-4 of v and dn/dtau remains, so the
    // CB run is closer to the exact field than the files are. Measured
    // (aperiodic and periodic alike): 1.38e-4 against the files (total);
    // 3.84e-4 (thickness), 4.97e-5 (loading) against exact kinematics.
    // Bounds: 1.5x the measured values.
    EXPECT_LT(vs_files, 2.1e-4);
    EXPECT_LT(thickness, 5.8e-4);
    EXPECT_LT(loading, 7.5e-5);
  }
}

TEST(AcousticsWopwopNamelist, TranslatingTurningBladeMatchesClosedFormKinematics) {
  // Outermost a KnownFunction translation (VH), then the rotation: the hub
  // moves at 20 m/s along x while the blade turns.
  const Vec3 hub_velocity{20.0, 0.0, 5.0};
  WopwopMovingFrame frame;
  WopwopChangeOfBase translation;
  translation.velocity = hub_velocity;
  frame.motion.bases = {translation, rotation_cb()};
  io::WopwopPatchFile rest;
  io::WopwopFunctionalFile loading;
  blade_at_rest(aperiodic_count, false, rest, loading);
  const WopwopSurfaceSources moved =
      surface_sources_from_wopwop(rest, &loading, air, "blade_patch.dat", &frame);
  const std::vector<Observer> mics = observers();
  const SourceTimeDominantOptions options;
  const auto p_moved = source_time_dominant_pressure(moved.history, mics, air, options);
  const auto p_direct = source_time_dominant_pressure(
      direct_history(aperiodic_count, io::WopwopCentering::node, hub_velocity), mics, air, options);
  const double thickness = difference(p_moved, p_direct, &ObserverPressure::thickness);
  const double loading_error = difference(p_moved, p_direct, &ObserverPressure::loading);
  std::printf("translating + turning blade vs closed form: thickness %.2e, loading %.2e\n",
              thickness, loading_error);
  // A uniform translation is differenced exactly (linear in tau): the
  // error is the rotation's truncation, as in the previous test (the
  // relative Mach numbers change, so the values do). Measured 2.79e-4
  // (thickness), 3.60e-5 (loading); bounds 1.5x.
  EXPECT_LT(thickness, 4.2e-4);
  EXPECT_LT(loading_error, 5.4e-5);
  // Periodic data in a translating frame are refused (not periodic).
  io::WopwopPatchFile rest_periodic;
  io::WopwopFunctionalFile loading_periodic;
  blade_at_rest(steps_per_revolution, true, rest_periodic, loading_periodic);
  try {
    surface_sources_from_wopwop(rest_periodic, &loading_periodic, air, "blade_patch.dat", &frame);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "period");
    EXPECT_EQ(error.location().file, "blade_patch.dat");
  }
}

TEST(AcousticsWopwopNamelist, AcousticsCaseRunsANamelist) {
  const std::filesystem::path dir = scratch("case");
  io::WopwopPatchFile rest;
  io::WopwopFunctionalFile loading;
  blade_at_rest(steps_per_revolution, true, rest, loading);
  io::write_wopwop_patch(dir / "blade_patch.dat", rest);
  io::write_wopwop_functional(dir / "blade_loading.dat", loading);
  char omega_text[64];
  std::snprintf(omega_text, sizeof omega_text, "%.17g", omega);
  {
    std::ofstream out(dir / "case.nam");
    out << "&EnvironmentIn\n  nbSourceContainers = 1\n  ASCIIOutputFlag = .true.\n/\n"
        << "&EnvironmentConstants\n  rho = 1.226\n  c = 340.0\n/\n"
        << "&ContainerIn\n  Title = 'Rotor'\n  nbContainer = 1\n  nbBase = 1\n/\n"
        << "&CB\n  Title = 'Rotation'\n  rotation = .true.\n  AngleType = 'KnownFunction'\n"
        << "  Omega = " << omega_text << "\n  Psi0 = 0\n  AxisValue = 0, 0, 1\n/\n"
        << "&ContainerIn\n  Title = 'Blade 1'\n  patchGeometryFile = 'blade_patch.dat'\n"
        << "  patchLoadingFile = 'blade_loading.dat'\n  nbBase = 1\n/\n"
        << "&CB\n  Title = 'Constant Rotation'\n  AngleType = 'Timeindependent'\n"
        << "  AxisType = 'Timeindependent'\n  AxisValue = 0, 0, 1\n  angleValue = 0.0\n/\n";
  }
  {
    std::ofstream out(dir / "case.toml");
    out << "[case]\nname = \"namelist\"\n[medium]\ndensity = 1.226\nspeed_of_sound = 340.0\n"
        << "[sources]\nnamelist = \"case.nam\"\n"
        << test_support::observer_table(observers()[0]);
  }
  AcousticsRunOptions options;
  options.output_directory = dir / "out";
  const AcousticsRunSummary summary =
      run_acoustics_case(load_acoustics_case(dir / "case.toml"), options);
  EXPECT_EQ(summary.elements, chord_nodes * span_nodes);
  EXPECT_EQ(summary.source_times, steps_per_revolution);
  // The same as the library call on the same files and frame.
  WopwopMovingFrame frame;
  frame.motion.bases.push_back(rotation_cb());
  frame.motion.bases.push_back(WopwopChangeOfBase{});
  const WopwopSurfaceSources sources =
      surface_sources_from_wopwop(rest, &loading, air, "memory", &frame);
  SourceTimeDominantOptions settings;
  settings.periodic_period = sources.period;
  const std::vector<Observer> mics = observers();
  const auto expected =
      source_time_dominant_pressure(sources.history, std::span(mics).first(1), air, settings);
  // The namelist's Omega printed to 17 digits is the same double.
  test_support::expect_csv_holds(dir / "out/observer_in_plane.csv", expected[0],
                                 {&ObserverPressure::total}, 1e-9);
  // The namelist's rho must be the case's [medium] density.
  {
    std::ofstream out(dir / "case_medium.toml");
    out << "[case]\nname = \"m\"\n[medium]\ndensity = 1.2\n[sources]\nnamelist = \"case.nam\"\n"
        << "[[observer]]\nname = \"a\"\nposition = [5.0, 0.0, 0.0]\nstart = 0.03\nend = 0.04\n"
        << "samples = 4\n";
  }
  options.output_directory = dir / "out_medium";
  try {
    run_acoustics_case(load_acoustics_case(dir / "case_medium.toml"), options);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "rho");
    EXPECT_EQ(error.location().line, 6);
    EXPECT_NE(error.location().file.find("case.nam"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(AcousticsWopwopNamelist, UnsupportedKeysNameTheFileLineAndKey) {
  const std::string head = "&ContainerIn\n Title = 'Blade'\n patchGeometryFile = 'g.dat'\n";
  // A periodic (cyclic pitch) angle: VSP2WOPWOP's 'Pitch' CB.
  expect_error(head +
                   " nbBase = 1\n/\n&CB\n Title = 'Pitch'\n AngleType = 'Periodic'\n"
                   " A0 = 0.1\n/\n",
               8, "AngleType", "Periodic");
  expect_error(head + " nbBase = 1\n/\n&CB\n Omega = 3\n/\n", 7, "Omega", "KnownFunction");
  expect_error(head +
                   " nbBase = 1\n/\n&CB\n TranslationType = 'KnownFunction'\n"
                   " AH = 0, 0, 1\n/\n",
               8, "AH", "AH = 0");
  expect_error(head + " nbBase = 1\n/\n&CB\n AxisType = 'NonPeriodic'\n/\n", 7, "AxisType",
               "TimeIndependent");
  expect_error(head + " flightPath = .true.\n/\n", 4, "flightPath", "unknown");
  expect_error(head + " periodicKeyOffset = 1.57\n/\n", 4, "periodicKeyOffset", "0");
  expect_error(head + " nbBase = 2\n/\n&CB\n Title = 'one'\n/\n", 4, "nbBase", "2 &CB");
  expect_error("&BPMIn\n nSect = 3\n/\n", 1, "&BPMIn", "&ContainerIn");
  expect_error("&EnvironmentIn\n nbSourceContainers = 2\n/\n" + head + "/\n", 2,
               "nbSourceContainers", "1");
  expect_error("&EnvironmentIn\n wallIteration = 2\n/\n", 2, "wallIteration", "unknown");
  EXPECT_NE(message_of("&ContainerIn\n Title = 'x'\n/\n").find("patchGeometryFile"),
            std::string::npos);
}

}  // namespace
