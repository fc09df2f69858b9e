#pragma once
/// Everything a case file describes, in SI units and radians: the parser
/// (case_file.hpp) converts degrees and checks every value on the way in.
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rotornoise/acoustics/ground_reflection.hpp"
#include "rotornoise/acoustics/observer.hpp"
#include "rotornoise/acoustics/observer_output.hpp"
#include "rotornoise/aero/refined_lu_solver.hpp"
#include "rotornoise/aero/uvlm_settings.hpp"
#include "rotornoise/backends/backend.hpp"
#include "rotornoise/backends/tree_code_backend.hpp"
#include "rotornoise/flight/helicopter_definition.hpp"
#include "rotornoise/flight/rotor_model.hpp"
#include "rotornoise/geometry/blade.hpp"
#include "rotornoise/geometry/planform.hpp"
#include "rotornoise/kinematics/body_motion.hpp"
#include "rotornoise/kinematics/rotor_kinematics.hpp"
#include "rotornoise/metrics/metrics_run.hpp"

namespace rotornoise::io {

/// A lifting surface placed in the body frame: surface frame -> body frame is
/// a rotation by `orientation` (roll, pitch, yaw, rad) and a shift by `offset`.
struct SurfacePlacement {
  geometry::PlanformDefinition planform;
  Vec3 offset_body{};  ///< m
  Vec3 orientation{};  ///< roll, pitch, yaw, rad
};

/// A rotor on the body: its blade (all blades alike) and its motion (hub
/// placement, speed, sense of rotation, controls, flap).
struct RotorPlacement {
  std::string name;
  geometry::BladeDefinition blade;
  kinematics::RotorMotionDefinition motion;
  /// false: the rotor only enters the trim ([helicopter]); it has no blades
  /// in the vortex lattice and makes no noise (the paper's isolated main
  /// rotor of §5.3, trimmed with its tail rotor).
  bool aerodynamics = true;
};

/// Reference quantities for the coefficients. Unset values are derived:
/// area = sum of panel areas, span = extent in body y, chord = area / span,
/// speed = |free stream - velocity of the body origin| at each step,
/// moment point = body origin.
struct ReferenceValues {
  std::optional<double> area;   ///< m^2
  std::optional<double> span;   ///< m
  std::optional<double> chord;  ///< m
  std::optional<double> speed;  ///< m/s
  Vec3 moment_point_body{};     ///< m
};

/// Where the rotor thickness noise of a run comes from.
enum class ThicknessSource {
  /// A point volume per blade strip (compact chord), from the strip's
  /// recorded motion: cheap, exact as the chord becomes small against the
  /// wavelength.
  compact,
  /// The closed blade surface (geometry::build_blade_surface) carried by each
  /// blade's kinematics, non-porous surface-panel Farassat 1A.
  surface,
};

/// Rotor noise at observers, computed from the blade loads of the run
/// (compact Farassat 1A loading; compact or surface thickness). Without
/// observers no acoustics is run.
struct RunAcoustics {
  std::vector<acoustics::Observer> observers;
  /// s: steps before this time are not used as sources (the impulsive start).
  double source_start = -std::numeric_limits<double>::infinity();
  /// [acoustics] extension_start / extension_end: when set, the sources cover
  /// [start, end] s, outside the recorded steps by repeating the last
  /// revolution (acoustics::extend_by_last_period, paper §5.3) moved with the
  /// aircraft's velocity at the end time; `period_steps` is one revolution of
  /// every simulated rotor in time steps.
  struct Extension {
    double start = 0.0;
    double end = 0.0;
    std::size_t period_steps = 0;
  };
  std::optional<Extension> extension;
  ThicknessSource thickness = ThicknessSource::compact;
  /// With ThicknessSource::surface: panels per side (upper, lower) along the
  /// chord of the blade surface; spanwise, the blade's lattice strips.
  int surface_chordwise_panels = 24;
  /// [acoustics] ground: free field, or a rigid plane z = height (inertial)
  /// that adds every source's mirror image.
  acoustics::GroundReflection ground;
};

struct OutputSettings {
  /// Write VTK surface + wake geometry every N steps (and at the last step); 0: never.
  int vtk_every_steps = 0;
  bool sectional_loads = true;  ///< write sectional_loads.csv at the last step
  /// Write every strip's load, point of action and velocity to strip_loads.csv
  /// every N steps (and at the last step); 0: never.
  int strip_loads_every_steps = 0;
  /// Write the rotor blades' compact sources as PSU-WOPWOP v1 files
  /// (compact_patch.dat, compact_loading.dat, compact_volumes.csv).
  bool wopwop = false;
  /// File format of the observers' p'(t).
  acoustics::PressureFileFormat pressure_format = acoustics::PressureFileFormat::csv;
};

/// [helicopter]: the flight path is trimmed (flight/trim.hpp) and the trim's
/// controls and fuselage attitude drive the run (io/trim_case.hpp). The two
/// rotors' geometry, speed and placement come from their [[rotor]] tables;
/// `parameters` holds the rest (mass, drag, power, section aerodynamics,
/// flap inertia, limits), its rotors filled in when the case is trimmed.
struct HelicopterSettings {
  std::string main_rotor;  ///< name of the [[rotor]] that is the main rotor
  std::string tail_rotor;  ///< name of the [[rotor]] that is the tail rotor
  flight::HelicopterDefinition parameters;
  double main_lock_number = 8.0;  ///< gamma = rho a c R^4 / I_beta at sea level
  double tail_lock_number = 3.0;
  double trim_interval = 1.0;  ///< s between trimmed points along the path
  flight::RotorModelSettings rotor_model;
  /// Passes of the free-wake refinement of the trims (io/free_wake_trim.hpp); 0: none.
  int free_wake_trim_iterations = 0;
};

struct CaseDefinition {
  std::filesystem::path source_file;  ///< the case file it came from
  std::string name;
  std::string description;
  aero::FluidProperties fluid;
  aero::TimeStepping time;
  /// [solver] linear_solve: how each step's system is solved (aero/refined_lu_solver.hpp).
  aero::LinearSolveSettings linear_solve;
  /// Whether the case names linear_solve. Without it `rotornoise run` takes
  /// backend_lu on the cuda back-end (the matrix stays on the GPU; 28 % less
  /// wall time on the paper's rotor, docs/performance.md) and refined_lu on
  /// the others.
  bool linear_solve_given = false;
  /// [solver]: direct Biot–Savart sums (default) or the cpu tree code for large ones.
  backends::BiotSavartSettings biot_savart;
  aero::WakeSettings wake;
  kinematics::BodyMotion motion;           ///< [motion] or [flight_path]
  std::vector<SurfacePlacement> surfaces;  ///< wings and other body-fixed surfaces
  std::vector<RotorPlacement> rotors;      ///< at least one surface or rotor in all
  ReferenceValues reference;
  RunAcoustics acoustics;
  std::optional<HelicopterSettings> helicopter;
  /// [metrics]: noise metrics of every observer's p'(t) after the run (the
  /// options' input and output paths are unused: the run fills them).
  std::optional<metrics::MetricsRunOptions> metrics;
  OutputSettings output;
  /// Back-end named in the case file, if any; the CLI option overrides it.
  std::optional<backends::BackendKind> backend;
};

}  // namespace rotornoise::io
