#include "rotornoise/io/uvlm_run.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "io/observer_metrics_stage.hpp"
#include "io/rotor_hub_loads.hpp"
#include "io/run_report.hpp"
#include "io/strip_loads_csv.hpp"
#include "io/tip_vortex_csv.hpp"
#include "rotornoise/acoustics/body_fixed_observer.hpp"
#include "rotornoise/acoustics/observer_output.hpp"
#include "rotornoise/acoustics/source_time_dominant.hpp"
#include "rotornoise/aero/force_coefficients.hpp"
#include "rotornoise/aero/uvlm_solver.hpp"
#include "rotornoise/backends/multi_gpu_backend.hpp"
#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/error.hpp"
#include "rotornoise/core/progress_line.hpp"
#include "rotornoise/core/version.hpp"
#include "rotornoise/io/csv_writer.hpp"
#include "rotornoise/io/free_wake_trim.hpp"
#include "rotornoise/io/output_directory.hpp"
#include "rotornoise/io/rotor_noise_sources.hpp"
#include "rotornoise/io/rotor_surface_thickness.hpp"
#include "rotornoise/io/summary_json.hpp"
#include "rotornoise/io/trim_case.hpp"
#include "rotornoise/io/vtk_writer.hpp"
#include "rotornoise/io/wopwop_from_run.hpp"

namespace rotornoise::io {

aero::UvlmProblem make_uvlm_problem(const CaseDefinition& definition) {
  aero::UvlmProblem problem;
  for (const SurfacePlacement& placement : definition.surfaces) {
    const Rotation surface_to_body = Rotation::from_roll_pitch_yaw(
        placement.orientation.x, placement.orientation.y, placement.orientation.z);
    problem.surfaces.push_back({placement.planform.name,
                                geometry::build_surface_mesh(placement.planform),
                                std::make_shared<kinematics::BodyFixedSurface>(
                                    definition.motion, surface_to_body, placement.offset_body)});
  }
  for (const RotorPlacement& rotor : definition.rotors) {
    const auto motion = std::make_shared<const kinematics::RotorMotionDefinition>(rotor.motion);
    const geometry::SurfaceMesh blade_mesh = geometry::build_surface_mesh(geometry::blade_planform(
        rotor.blade, rotor.name, kinematics::blade_side(rotor.motion.direction)));
    // The cut-off in revolutions of this rotor, at its speed at t = 0.
    const double wake_cutoff_age =
        definition.wake.cutoff_revolutions * 2.0 * pi / rotor.motion.angular_speed.value(0.0);
    const double contour_transition_age = definition.wake.contour_transition_revolutions * 2.0 *
                                          pi / rotor.motion.angular_speed.value(0.0);
    for (int blade = 0; blade < rotor.motion.blade_count; ++blade) {
      problem.surfaces.push_back(
          {rotor.name + "/blade" + std::to_string(blade), blade_mesh,
           std::make_shared<kinematics::RotorBladeKinematics>(definition.motion, motion, blade),
           wake_cutoff_age, contour_transition_age});
    }
  }
  problem.motion = definition.motion;
  problem.fluid = definition.fluid;
  problem.time = definition.time;
  problem.wake = definition.wake;
  problem.linear_solve = definition.linear_solve;
  problem.moment_point_body = definition.reference.moment_point_body;
  return problem;
}

namespace {

// Reference area, span and chord: given ones, else derived from the mesh
// (sum of panel areas, extent along body y, area / span).
aero::ReferenceGeometry reference_geometry(const CaseDefinition& definition,
                                           const aero::UvlmSolver& solver) {
  double area = 0.0;
  double y_min = std::numeric_limits<double>::infinity();
  double y_max = -y_min;
  const kinematics::BodyState& body = solver.body_state();
  const Rotation inertial_to_body = body.body_to_inertial.inverse();
  for (const aero::BoundSurface& surface : solver.surfaces()) {
    area += std::accumulate(surface.areas().begin(), surface.areas().end(), 0.0);
    for (const Vec3& node : surface.inertial().panel_nodes) {
      const double y_body = inertial_to_body.apply(node - body.origin_inertial).y;
      y_min = std::min(y_min, y_body);
      y_max = std::max(y_max, y_body);
    }
  }
  aero::ReferenceGeometry reference;
  reference.area = definition.reference.area.value_or(area);
  reference.span = definition.reference.span.value_or(y_max - y_min);
  reference.chord = definition.reference.chord.value_or(reference.area / reference.span);
  return reference;
}

std::vector<CsvColumn> loads_columns() {
  return {{"time", "s"}, {"CL", "-"},   {"CDi", "-"},  {"CY", "-"},   {"Cl", "-"}, {"Cm", "-"},
          {"Cn", "-"},   {"lift", "N"}, {"drag", "N"}, {"side", "N"}, {"Fx", "N"}, {"Fy", "N"},
          {"Fz", "N"},   {"Mx", "N m"}, {"My", "N m"}, {"Mz", "N m"}, {"q", "Pa"}};
}

void write_sectional_loads(const std::filesystem::path& path, const aero::UvlmSolver& solver,
                           const aero::WindAxes& axes, double dynamic_pressure) {
  std::vector<std::string> comments{
      "Sectional loads of each spanwise strip at t = " + std::to_string(solver.time()) + " s",
      "positions in the inertial frame; force per unit span in inertial components and wind axes",
      "surface index: order of [[surface]] in the case file"};
  CsvWriter csv(path,
                {{"surface", "-"},
                 {"strip", "-"},
                 {"x", "m"},
                 {"y", "m"},
                 {"z", "m"},
                 {"chord", "m"},
                 {"width", "m"},
                 {"fx", "N/m"},
                 {"fy", "N/m"},
                 {"fz", "N/m"},
                 {"lift_per_span", "N/m"},
                 {"drag_per_span", "N/m"},
                 {"cl", "-"}},
                comments);
  const aero::StepLoads& loads = solver.loads();
  for (std::size_t s = 0; s < loads.surfaces.size(); ++s) {
    const auto& strips = loads.surfaces[s].strips;
    for (std::size_t j = 0; j < strips.size(); ++j) {
      const aero::StripLoad& strip = strips[j];
      const Vec3 per_span = strip.force / strip.width;
      const double lift = dot(per_span, axes.lift);
      const std::array<double, 13> row{static_cast<double>(s),
                                       static_cast<double>(j),
                                       strip.quarter_chord_point.x,
                                       strip.quarter_chord_point.y,
                                       strip.quarter_chord_point.z,
                                       strip.chord,
                                       strip.width,
                                       per_span.x,
                                       per_span.y,
                                       per_span.z,
                                       lift,
                                       dot(per_span, axes.drag),
                                       lift / (dynamic_pressure * strip.chord)};
      csv.write_row(row);
    }
  }
  csv.close();
}

// Loads of one rotor along the run, one CSV row per step: thrust along the
// shaft, torque required about it, hub forces and moments in the hub frame.
class RotorLoadsWriter {
 public:
  RotorLoadsWriter(const std::filesystem::path& path, const CaseDefinition& definition,
                   std::size_t rotor_index, std::size_t first_surface)
      : rotor_(definition.rotors[rotor_index]),
        hub_loads_(definition, rotor_index, first_surface),
        density_(definition.fluid.density),
        csv_(path,
             {{"time", "s"},
              {"azimuth", "deg"},
              {"thrust", "N"},
              {"torque", "N m"},
              {"power", "W"},
              {"CT", "-"},
              {"CQ", "-"},
              {"Fx_hub", "N"},
              {"Fy_hub", "N"},
              {"Fz_hub", "N"},
              {"Mx_hub", "N m"},
              {"My_hub", "N m"},
              {"Mz_hub", "N m"}},
             std::vector<std::string>{
                 "rotor '" + rotor_.name + "', " + std::to_string(rotor_.motion.blade_count) +
                     " blades, R = " + std::to_string(rotor_.blade.radius) + " m",
                 "thrust along the hub z axis; torque required about it (positive: the rotor "
                 "absorbs power); hub frame components, moments about the hub centre",
                 "CT = T / (rho pi R^2 (Omega R)^2), CQ = Q / (rho pi R^2 (Omega R)^2 R); "
                 "azimuth of blade 0"}) {}

  void write(const aero::UvlmSolver& solver) {
    const double time = solver.time();
    const auto [force_hub, moment_hub] = hub_loads_.at(solver);
    const double side = kinematics::blade_side(rotor_.motion.direction);
    const double omega = rotor_.motion.angular_speed.value(time);
    const double radius = rotor_.blade.radius;
    const double tip_speed = omega * radius;
    const double scale = density_ * pi * radius * radius * tip_speed * tip_speed;
    const double thrust = force_hub.z;
    const double torque = -side * moment_hub.z;
    const double azimuth = std::fmod(kinematics::blade_azimuth(rotor_.motion, 0, time), 2.0 * pi);
    const std::array<double, 13> row{
        time,
        radians_to_degrees(azimuth < 0.0 ? azimuth + 2.0 * pi : azimuth),
        thrust,
        torque,
        torque * omega,
        thrust / scale,
        torque / (scale * radius),
        force_hub.x,
        force_hub.y,
        force_hub.z,
        moment_hub.x,
        moment_hub.y,
        moment_hub.z};
    csv_.write_row(row);
    thrust_history_.time.push_back(time);
    thrust_history_.thrust_coefficient.push_back(row[5]);
    last_thrust_coefficient_ = row[5];
    last_torque_coefficient_ = row[6];
  }
  void close() { csv_.close(); }
  const std::string& name() const { return rotor_.name; }
  /// CT at every step so far, for the report.
  RotorThrustHistory thrust_history() const {
    RotorThrustHistory history = thrust_history_;
    history.name = rotor_.name;
    return history;
  }
  double last_thrust_coefficient() const { return last_thrust_coefficient_; }
  double last_torque_coefficient() const { return last_torque_coefficient_; }

 private:
  const RotorPlacement& rotor_;
  RotorHubLoads hub_loads_;
  double density_;
  CsvWriter csv_;
  RotorThrustHistory thrust_history_;
  double last_thrust_coefficient_ = 0.0;
  double last_torque_coefficient_ = 0.0;
};

}  // namespace

RunSummary run_uvlm_case(const CaseDefinition& case_definition, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const backends::BackendKind backend_kind =
      options.backend.value_or(case_definition.backend.value_or(backends::default_backend_kind()));
  if (options.gpus) {
    // Refused before anything is made or written.
    if (backend_kind != backends::BackendKind::cuda) {
      throw InputError(
          {}, "--gpus",
          "needs the cuda back-end, got " + std::string(backends::to_string(backend_kind)));
    }
    if (case_definition.biot_savart.summation == backends::BiotSavartSummation::tree) {
      throw InputError({}, "--gpus",
                       "direct Biot-Savart sums ([solver] biot_savart = \"tree\" runs the large "
                       "sums on one GPU's tree code, so the other GPUs would stand idle)");
    }
    if (const std::string reason = backends::multi_gpu_unavailable_reason(*options.gpus);
        !reason.empty()) {
      throw InputError({}, "--gpus", reason);
    }
  }
  const std::unique_ptr<backends::Backend> backend = backends::with_biot_savart_summation(
      options.gpus ? backends::make_multi_gpu_backend(*options.gpus)
                   : backends::make_backend(backend_kind),
      case_definition.biot_savart);
  const bool records_sources =
      !case_definition.acoustics.observers.empty() || case_definition.output.wopwop;
  if (records_sources) {
    // Refuse before any work a window too short to differentiate the sources.
    const long recorded =
        aero::steps_from(case_definition.time, case_definition.acoustics.source_start);
    if (recorded < 5) {
      throw InputError({case_definition.source_file.string(), 0, 0}, "acoustics.source_start",
                       "expected at least 5 steps from source_start to the end time to "
                       "differentiate the sources, got " +
                           std::to_string(recorded));
    }
  }
  check_free_wake_trim(case_definition);
  // Refuse an existing output folder before any work is done.
  OutputDirectory output(options.output_directory, options.force);
  const std::filesystem::path& staging = output.staging_path();
  // With [helicopter], the trimmed controls and attitude replace the case's.
  CaseDefinition definition = case_definition;
  if (!definition.linear_solve_given && backend_kind == backends::BackendKind::cuda) {
    // The matrix assembled, factorised and solved on the GPU (case_definition.hpp).
    definition.linear_solve.method = aero::LinearSolveMethod::backend_lu;
  }
  std::optional<flight::PathTrim> trim;
  std::vector<FreeWakeTrimPass> free_wake_trim_passes;
  if (definition.helicopter) {
    trim = trim_flight_path(definition);
    if (const int passes = definition.helicopter->free_wake_trim_iterations; passes > 0) {
      FreeWakeTrim refined = refine_trim_with_free_wake(
          definition, *trim, *backend, passes, options.show_progress ? &std::cout : nullptr);
      trim = std::move(refined.trim);
      free_wake_trim_passes = std::move(refined.passes);
    }
    apply_trim(definition, *trim);
    write_trim_csv(staging / "trim.csv", *trim);
    // Observers carried with the aircraft follow the trimmed attitude too.
    for (acoustics::Observer& observer : definition.acoustics.observers) {
      observer = acoustics::carried_by(observer, definition.motion);
    }
  }

  aero::UvlmSolver solver(make_uvlm_problem(definition), *backend);
  const aero::ReferenceGeometry reference = reference_geometry(definition, solver);
  const std::vector<std::string> comments{
      "rotornoise " + std::string(version_string) + ", case '" + definition.name + "'",
      "coefficients in wind axes: drag along the air velocity relative to the body, lift normal "
      "to it in the plane of drag and body z",
      "forces and moments: inertial frame (z up), moments about the reference point",
      "reference area " + std::to_string(reference.area) + " m^2, span " +
          std::to_string(reference.span) + " m, chord " + std::to_string(reference.chord) + " m"};
  CsvWriter loads_csv(staging / "loads.csv", loads_columns(), comments);

  std::optional<RotorNoiseSources> noise_sources;
  if (records_sources) {
    noise_sources.emplace(definition, solver);
  }
  std::vector<std::unique_ptr<RotorLoadsWriter>> rotor_writers;
  for (std::size_t r = 0, first = definition.surfaces.size(); r < definition.rotors.size(); ++r) {
    rotor_writers.push_back(std::make_unique<RotorLoadsWriter>(
        staging / ("rotor_" + definition.rotors[r].name + ".csv"), definition, r, first));
    first += static_cast<std::size_t>(definition.rotors[r].motion.blade_count);
  }

  const int strip_loads_every = definition.output.strip_loads_every_steps;
  std::optional<StripLoadsWriter> strip_loads;
  if (strip_loads_every > 0) {
    strip_loads.emplace(staging / "strip_loads.csv");
  }
  const int vtk_every = definition.output.vtk_every_steps;
  std::vector<PvdEntry> vtk_files;
  if (vtk_every > 0) {
    std::filesystem::create_directories(staging / "vtk");
  }
  const auto write_geometry = [&] {
    const std::string file = "vtk/step_" + std::to_string(solver.steps_done()) + ".vtp";
    write_vtp(staging / file, solver.snapshot());
    vtk_files.push_back({solver.time(), file});
  };

  ProgressLine progress("rotornoise " + definition.name, solver.total_steps(), std::cout,
                        options.show_progress);
  aero::ForceCoefficients coefficients;
  aero::WindAxes axes;
  double dynamic_pressure = 0.0;
  while (solver.steps_done() < solver.total_steps()) {
    solver.advance();
    const kinematics::BodyState& body = solver.body_state();
    const Vec3 relative_wind = definition.fluid.freestream_inertial - body.velocity_inertial;
    axes = aero::wind_axes(relative_wind, body.body_to_inertial);
    const double speed = definition.reference.speed.value_or(norm(relative_wind));
    dynamic_pressure = 0.5 * definition.fluid.density * speed * speed;
    coefficients = aero::force_coefficients(solver.loads(), axes, dynamic_pressure, reference);
    if (dynamic_pressure == 0.0) {
      // No relative wind and no reference speed (hover): coefficients are undefined.
      const double undefined = std::numeric_limits<double>::quiet_NaN();
      coefficients.CL = coefficients.CDi = coefficients.CY = undefined;
      coefficients.Cl = coefficients.Cm = coefficients.Cn = undefined;
    }
    const aero::StepLoads& loads = solver.loads();
    const std::array<double, 17> row{
        solver.time(),   coefficients.CL, coefficients.CDi,  coefficients.CY,   coefficients.Cl,
        coefficients.Cm, coefficients.Cn, coefficients.lift, coefficients.drag, coefficients.side,
        loads.force.x,   loads.force.y,   loads.force.z,     loads.moment.x,    loads.moment.y,
        loads.moment.z,  dynamic_pressure};
    loads_csv.write_row(row);
    for (const auto& writer : rotor_writers) {
      writer->write(solver);
    }
    if (noise_sources && solver.time() >= definition.acoustics.source_start) {
      noise_sources->record(solver);
    }
    const bool last_step = solver.steps_done() == solver.total_steps();
    if (strip_loads && (solver.steps_done() % strip_loads_every == 0 || last_step)) {
      strip_loads->write(solver);
    }
    if (vtk_every > 0 && (solver.steps_done() % vtk_every == 0 || last_step)) {
      write_geometry();
    }
    progress.update(solver.steps_done());
  }
  progress.finish();
  loads_csv.close();
  if (strip_loads) {
    strip_loads->close();
  }
  for (const auto& writer : rotor_writers) {
    writer->close();
  }
  if (vtk_every > 0) {
    write_pvd(staging / "geometry.pvd", vtk_files);
  }
  if (definition.output.sectional_loads) {
    write_sectional_loads(staging / "sectional_loads.csv", solver, axes, dynamic_pressure);
  }
  for (std::size_t r = 0, first = definition.surfaces.size(); r < definition.rotors.size(); ++r) {
    write_tip_vortex_csv(staging / ("tip_vortex_" + definition.rotors[r].name + ".csv"),
                         definition.rotors[r], definition.motion, solver, first);
    first += static_cast<std::size_t>(definition.rotors[r].motion.blade_count);
  }

  JsonSummary json;
  std::vector<ObserverNoiseResult> noise;
  std::vector<acoustics::ObserverPressure> pressures;
  std::optional<acoustics::CompactSourceHistory> source_history;
  if (noise_sources && definition.acoustics.extension) {
    // Paper §5.3: steady flight from the end on, so the last revolution
    // repeats, carried with the aircraft's velocity at the end time.
    const RunAcoustics::Extension& window = *definition.acoustics.extension;
    const Vec3 velocity = solver.body_state().velocity_inertial;
    noise_sources->extend_by_last_period({window.period_steps, velocity, window.start, window.end});
    const acoustics::PeriodicityMismatch mismatch = noise_sources->periodicity_mismatch();
    json.set("acoustics.extension.start_s", window.start);
    json.set("acoustics.extension.end_s", window.end);
    json.set("acoustics.extension.period_steps", static_cast<long>(window.period_steps));
    json.set("acoustics.extension.period_s",
             static_cast<double>(window.period_steps) * definition.time.time_step);
    const std::array<double, 3> velocity_components{velocity.x, velocity.y, velocity.z};
    json.set_array("acoustics.extension.velocity_m_s", velocity_components);
    json.set("acoustics.extension.load_periodicity_mismatch", mismatch.load);
    json.set("acoustics.extension.load_rms_periodicity_mismatch", mismatch.load_rms);
    json.set("acoustics.extension.total_load_periodicity_mismatch", mismatch.total_load);
    json.set("acoustics.extension.position_periodicity_mismatch_m", mismatch.position);
  }
  if (noise_sources) {
    source_history = noise_sources->history();
  }
  if (definition.output.wopwop) {
    // One compact zone per blade, in the recorded order: rotor, blade, strip.
    std::vector<WopwopCompactZone> zones;
    std::size_t first = 0;
    for (const RotorPlacement& rotor : definition.rotors) {
      const auto strips = static_cast<std::size_t>(rotor.blade.spanwise_panels);
      for (int blade = 0; blade < rotor.motion.blade_count; ++blade) {
        zones.push_back(
            {(rotor.name + " blade " + std::to_string(blade)).substr(0, 32), first, strips});
        first += strips;
      }
    }
    write_wopwop_compact_files(*source_history, zones, staging, "compact");
  }
  if (!definition.acoustics.observers.empty()) {
    const acoustics::Medium medium{definition.fluid.density, definition.fluid.speed_of_sound};
    acoustics::SourceTimeDominantOptions acoustic_options;
    acoustic_options.ground = definition.acoustics.ground;
    acoustic_options.backend = backend.get();
    pressures = acoustics::source_time_dominant_pressure(
        *source_history, definition.acoustics.observers, medium, acoustic_options);
    // The loading is that of the strips' quarter-chord points; the thickness
    // comes from the blade surfaces, or from point volumes at the sections'
    // area centroids (second order in k c, docs/acoustics.md).
    const bool surface = definition.acoustics.thickness == ThicknessSource::surface;
    std::vector<acoustics::ObserverPressure> thickness;
    if (surface) {
      thickness = rotor_surface_thickness_pressure(definition, source_history->source_times(),
                                                   definition.acoustics.observers, medium,
                                                   acoustic_options);
    } else {
      thickness = acoustics::source_time_dominant_pressure(noise_sources->thickness_history(),
                                                           definition.acoustics.observers, medium,
                                                           acoustic_options);
    }
    for (std::size_t o = 0; o < pressures.size(); ++o) {
      pressures[o].thickness = thickness[o].thickness;
      for (std::size_t i = 0; i < pressures[o].total.size(); ++i) {
        pressures[o].total[i] = pressures[o].thickness[i] + pressures[o].loading[i];
      }
    }
    json.set("acoustics.thickness", surface ? "surface" : "compact");
    acoustics::write_observer_pressures(
        staging, "rotornoise " + std::string(version_string) + ", case '" + definition.name + "'",
        definition.acoustics.observers, pressures, json,
        {definition.output.pressure_format,
         surface ? "Farassat 1A, source-time dominant: compact loading, thickness from the "
                   "blade surfaces; p' split into thickness and loading (docs/acoustics.md)"
                 : "compact Farassat 1A, source-time dominant; p' split into thickness and "
                   "loading (docs/acoustics.md)"});
    if (definition.metrics) {
      noise = write_observer_metrics(staging, *definition.metrics, definition.acoustics.observers,
                                     pressures, json);
    }
  }

  RunSummary summary;
  summary.backend = backend->description();
  summary.steps = solver.steps_done();
  summary.final_time = solver.time();
  summary.final_CL = coefficients.CL;
  summary.final_CDi = coefficients.CDi;
  for (const auto& writer : rotor_writers) {
    summary.rotors.push_back(
        {writer->name(), writer->last_thrust_coefficient(), writer->last_torque_coefficient()});
  }
  for (const ObserverNoiseResult& result : noise) {
    summary.noise.push_back(result.summary);
  }
  summary.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  json.set("case.name", definition.name);
  json.set("case.description", definition.description);
  json.set("case.file", definition.source_file.string());
  json.set("rotornoise.version", version_string);
  json.set("run.backend", summary.backend);
  json.set("run.wall_time_s", summary.wall_time);
  json.set("run.steps", summary.steps);
  json.set("run.time_step_s", definition.time.time_step);
  json.set("run.final_time_s", summary.final_time);
  // Where the solver's time went (UvlmStageTimes), and how its linear systems were solved.
  for (const auto& [stage, seconds] : solver.stage_times().named()) {
    json.set("run.stage_wall_time_s." + std::string(stage), seconds);
  }
  const aero::LinearSolveStatistics& solves = solver.linear_solve_statistics();
  json.set("run.linear_solve.method", aero::to_string(solver.problem().linear_solve.method));
  json.set("run.biot_savart.summation", backends::to_string(definition.biot_savart.summation));
  if (definition.biot_savart.summation == backends::BiotSavartSummation::tree) {
    json.set("run.biot_savart.tree_opening_angle", definition.biot_savart.tree.opening_angle);
    json.set("run.biot_savart.tree_min_segments",
             backends::tree_min_segments(definition.biot_savart, backend->kind()));
  }
  json.set("run.linear_solve.factorisations", solves.factorisations);
  json.set("run.linear_solve.refinement_iterations", solves.refinement_iterations);
  json.set("run.linear_solve.largest_relative_residual", solves.largest_relative_residual);
  // Target–segment interactions (BiotSavartWork): with the stage times, the
  // rate the back-end reached; the last step's, the direct sum's work a step
  // once the wake is full. With the tree code these are the pairs a direct
  // sum would take, not the work done.
  const auto set_work = [&](const std::string& key, const aero::BiotSavartWork& work) {
    for (const auto& [stage, interactions] : work.named()) {
      json.set(key + "." + std::string(stage), static_cast<long>(interactions));
    }
  };
  if (!free_wake_trim_passes.empty()) {
    // The free-wake refinement of the trims (free_wake_trim.hpp): per pass,
    // how far the free wake's thrust was from the one its trims balanced.
    std::vector<double> mismatch;
    std::vector<double> seconds;
    for (const FreeWakeTrimPass& pass : free_wake_trim_passes) {
      mismatch.push_back(pass.largest_thrust_mismatch);
      seconds.push_back(pass.wall_time_s);
    }
    json.set("trim.free_wake.passes", static_cast<long>(free_wake_trim_passes.size()));
    json.set_array("trim.free_wake.largest_thrust_mismatch_of_weight", mismatch);
    json.set_array("trim.free_wake.pass_wall_time_s", seconds);
  }
  set_work("run.biot_savart.interactions", solver.biot_savart_work());
  set_work("run.biot_savart.last_step_interactions", solver.last_step_biot_savart_work());
  json.set("reference.area_m2", reference.area);
  json.set("reference.span_m", reference.span);
  json.set("reference.chord_m", reference.chord);
  json.set("results.final.CL", coefficients.CL);
  json.set("results.final.CDi", coefficients.CDi);
  json.set("results.final.CY", coefficients.CY);
  json.set("results.final.Cm", coefficients.Cm);
  json.set("results.final.lift_N", coefficients.lift);
  json.set("results.final.drag_N", coefficients.drag);
  json.set("results.final.wake_rows", static_cast<long>(solver.wakes().front().ring_rows()));
  for (const auto& writer : rotor_writers) {
    json.set("results.final.rotors." + writer->name() + ".CT", writer->last_thrust_coefficient());
    json.set("results.final.rotors." + writer->name() + ".CQ", writer->last_torque_coefficient());
  }
  json.write(staging / "summary.json");

  RunReportInputs report;
  report.definition = &definition;
  report.summary = &summary;
  for (const auto& writer : rotor_writers) {
    report.rotors.push_back(writer->thrust_history());
  }
  report.trim = trim ? &*trim : nullptr;
  if (!definition.acoustics.observers.empty()) {
    report.observers = &definition.acoustics.observers;
    report.pressures = &pressures;
    report.noise = definition.metrics ? &noise : nullptr;
  }
  write_run_report(staging, report);

  output.commit();
  summary.output_directory = output.final_path();
  return summary;
}

}  // namespace rotornoise::io
