#pragma once
/// A single-main-rotor helicopter for trim: mass, centre of gravity,
/// fuselage drag, power, main and tail rotors, vertical fin and control limits.
///
/// Body frame (as in the repo, docs/architecture.md): x aft, y to starboard,
/// z up. All positions in the body frame, metres.
#include <string>

#include "rotornoise/core/vec3.hpp"
#include "rotornoise/flight/rotor_definition.hpp"
#include "rotornoise/flight/vertical_fin.hpp"

namespace rotornoise::flight {

/// An allowed interval of one control, rad.
struct ControlRange {
  double min = -1.0;
  double max = 1.0;
};

/// Limits of the pilot's controls (blade pitch at 0.75 R), rad.
struct ControlLimits {
  ControlRange main_collective;           ///< theta0
  ControlRange main_lateral_cyclic;       ///< theta1c
  ControlRange main_longitudinal_cyclic;  ///< theta1s
  ControlRange tail_collective;           ///< theta0 of the tail rotor
};

struct HelicopterDefinition {
  std::string name;
  double mass = 1000.0;         ///< kg
  Vec3 center_of_gravity_body;  ///< m
  /// Fuselage equivalent flat-plate drag areas f (m^2) along body x (the
  /// parasite drag area of forward flight), y (side) and z (vertical).
  double drag_area_forward = 1.0;
  double drag_area_side = 0.0;
  double drag_area_vertical = 0.0;
  double installed_power = 1.0e6;        ///< W, available at the engines
  double transmission_efficiency = 1.0;  ///< shaft power of both rotors / engine power
  /// Largest main-rotor blade loading C_T / sigma accepted (no stall model:
  /// a proxy for retreating-blade stall; Leishman 2006, ch. 5). <= 0: not checked.
  double max_blade_loading = 0.0;
  RotorDefinition main_rotor;
  RotorDefinition tail_rotor;
  VerticalFin fin;  ///< area 0 (the default): no fin
  ControlLimits limits;

  double weight() const;  ///< m g, N
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// Standard gravity, m/s^2.
inline constexpr double standard_gravity = 9.80665;
/// ISA sea-level density, kg/m^3.
inline constexpr double sea_level_density = 1.225;

}  // namespace rotornoise::flight
