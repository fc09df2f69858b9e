#pragma once
/// Trims along a flight path and the control time histories for the
/// aerodynamics: each path point is trimmed as a quasi-steady condition and
/// the trims are interpolated linearly in time between points, as the paper
/// does for its low-noise approach (§5.3: steady trims interpolated into the
/// unsteady trim data of Figure 17).
#include <span>
#include <vector>

#include "rotornoise/flight/flyability.hpp"
#include "rotornoise/flight/thrust_corrections.hpp"
#include "rotornoise/kinematics/rotor_kinematics.hpp"
#include "rotornoise/kinematics/time_history.hpp"

namespace rotornoise::flight {

struct FlightPathPoint {
  double time = 0.0;               ///< s, strictly increasing along the path
  double speed = 0.0;              ///< m/s
  double flight_path_angle = 0.0;  ///< rad, climb positive
  double acceleration = 0.0;       ///< m/s^2 along the path
  double air_density = 1.225;      ///< kg/m^3
};

struct PathTrim {
  std::vector<FlightPathPoint> points;
  std::vector<TrimResult> trims;  ///< one per point
  FlyabilityReport flyability;    ///< every violation at every point
};

/// Trims every point (each from its predecessor's trim) and checks limits,
/// with the rotors' thrust at point i corrected by `corrections[i]` (empty:
/// none; otherwise one per point). Does not throw for an unflyable path: see
/// `flyability`.
PathTrim trim_path(const HelicopterDefinition& helicopter,
                   const std::vector<FlightPathPoint>& points, const TrimSettings& settings = {},
                   std::span<const ThrustCorrections> corrections = {});

/// trim_path, then require_flyable: throws UnflyablePathError naming the
/// time, quantity, value and limit of every violation.
PathTrim trim_flyable_path(const HelicopterDefinition& helicopter,
                           const std::vector<FlightPathPoint>& points,
                           const TrimSettings& settings = {});

/// Piecewise-linear time histories of the trim along the path (rad).
struct TrimHistories {
  kinematics::HarmonicControl main_pitch;  ///< theta0, theta1c, theta1s
  kinematics::HarmonicControl main_flap;   ///< beta0, beta1c, beta1s
  kinematics::HarmonicControl tail_pitch;  ///< theta0 (cyclics zero)
  kinematics::HarmonicControl tail_flap;
  kinematics::TimeHistory fuselage_pitch;  ///< nose up positive
  kinematics::TimeHistory fuselage_roll;   ///< about body +x (aft)
  kinematics::TimeHistory engine_power;    ///< W
};

TrimHistories trim_histories(const PathTrim& path);

/// The rotor's motion for the blade kinematics (UVLM): blades, Omega, hub
/// placement in the body frame (origin: the helicopter's reference point),
/// hinge offset, and the pitch and flap histories.
kinematics::RotorMotionDefinition rotor_motion(const RotorDefinition& rotor,
                                               const kinematics::HarmonicControl& pitch,
                                               const kinematics::HarmonicControl& flap);

}  // namespace rotornoise::flight
