#pragma once
/// Settings of the unsteady vortex-lattice method (Katz & Plotkin ch. 13,
/// paper §4.1.1): fluid, time stepping and wake model.
#include <limits>

#include "rotornoise/backends/vortex_types.hpp"

namespace rotornoise::aero {

struct FluidProperties {
  double density = 1.225;                  ///< rho, kg/m^3
  double kinematic_viscosity = 1.4607e-5;  ///< nu, m^2/s (ISA sea level)
  double speed_of_sound = 340.294;         ///< c0, m/s (ISA sea level)
  Vec3 freestream_inertial{};              ///< uniform wind, m/s, inertial frame
};

struct TimeStepping {
  double start_time = 0.0;  ///< s
  double end_time = 0.0;    ///< s, > start_time
  double time_step = 0.0;   ///< s, > 0
};

/// Steps of a run, (end - start) / step rounded up; within 1e-4 of a whole
/// number counts as that number, so that a step written with few digits
/// (0.0013333333 for 1/750 s) does not add a step. Throws
/// std::invalid_argument unless time_step > 0 and end_time > start_time.
long step_count(const TimeStepping& time);

/// How many of the steps n = 1 .. step_count end at or after `first_time`
/// (at start + n step): the steps a recording from `first_time` keeps.
long steps_from(const TimeStepping& time, double first_time);

/// free: wake nodes move with the local velocity (free stream + induced);
/// rigid: wake nodes move with the free stream only.
enum class WakeModel { free, rigid };
/// Time integration of wake node positions.
/// euler: x += v dt; adams_bashforth2: x += dt (3/2 v_n - 1/2 v_{n-1}).
enum class WakeIntegration { euler, adams_bashforth2 };

struct VortexCoreSettings {
  backends::VortexCoreModel model = backends::VortexCoreModel::vatistas;
  double initial_radius = 0.0;  ///< rc0 of wake filaments, m
  /// rc(t) = sqrt(rc0^2 + 4 alpha delta nu t), delta = 1 + a1 |Gamma| / nu (paper eq. 7).
  bool viscous_growth = true;
  double squire_parameter = 1.0e-4;  ///< a1, dimensionless
  double bound_radius = 0.0;         ///< core radius of the bound (surface) rings, m
  /// Smallest core of a surface-wake interaction, m (docs/theory.md, "Surface-wake
  /// interaction core"): the wake segments seen from the collocation points and
  /// bound-segment midpoints, and the bound segments seen from the wake nodes,
  /// take a core of at least this radius. The bound lattice within itself, the
  /// buffer rings and the wake within itself keep their own cores. 0: off.
  double interaction_radius = 0.0;
};

/// Far wake (paper §4.1.1, its Fig. 7): all vortex rings (the paper's
/// baseline), or constant-vorticity contours beyond a transition age.
enum class FarWakeModel { rings, contours };

struct WakeSettings {
  WakeModel model = WakeModel::free;
  WakeIntegration integration = WakeIntegration::euler;
  /// Wake rows older than this are removed, s; infinity keeps the whole wake.
  double cutoff_age = std::numeric_limits<double>::infinity();
  /// Rotor-blade wakes: rows older than this many revolutions of their own
  /// rotor are removed as well (the paper's wake cut-off, §5.3); infinity: none.
  double cutoff_revolutions = std::numeric_limits<double>::infinity();
  FarWakeModel far_wake = FarWakeModel::rings;
  /// The paper's CVC parameter: the contour increment as a percentage of the
  /// peak trailing-edge circulation of each surface (larger is coarser).
  double contour_increment_percent = 3.0;
  /// Ring rows at least this old become contours, s (with FarWakeModel::contours).
  double contour_transition_age = std::numeric_limits<double>::infinity();
  /// Rotor-blade wakes: the transition in revolutions of their own rotor; infinity: none.
  double contour_transition_revolutions = std::numeric_limits<double>::infinity();
  VortexCoreSettings core;
};

}  // namespace rotornoise::aero
