#pragma once
/// The trim stage of the chain (issue 7): a case with [helicopter] and a
/// [flight_path] is trimmed at points along the path (flight/path_trim.hpp),
/// and the trim's controls, flapping and fuselage attitude, interpolated in
/// time, replace the case's: the unsteady free-wake run then flies the
/// trimmed manoeuvre, as the paper's §5.3 does.
#include <filesystem>
#include <span>

#include "rotornoise/flight/path_trim.hpp"
#include "rotornoise/io/case_definition.hpp"

namespace rotornoise::io {

/// The trim model's helicopter: the [helicopter] parameters with both rotors'
/// geometry taken from their [[rotor]] tables (blades, radius, root cut-out,
/// thrust-weighted chord, linear twist fitted to the stations, speed at the
/// start time, hinge offset, hub placement) and flap inertia from the Lock
/// numbers at sea level.
flight::HelicopterDefinition trim_helicopter(const CaseDefinition& definition);

/// The points the path is trimmed at: every trim_interval from the start to
/// the end time (the end always included), with the path's speed, flight-path
/// angle and acceleration along it there.
std::vector<flight::FlightPathPoint> trim_points(const CaseDefinition& definition);

/// Trims `definition`'s helicopter at trim_points, with the rotors' thrust
/// at point i corrected by `corrections[i]` (empty: none). Throws InputError
/// at [flight_path] naming every limit crossed when the path cannot be flown.
flight::PathTrim trim_flight_path(const CaseDefinition& definition,
                                  std::span<const flight::ThrustCorrections> corrections = {});

/// Writes a path's trim into `definition`: main-rotor pitch and flap
/// histories, tail-rotor pitch and flap, fuselage pitch and roll. The UVLM
/// collective is the trim's theta0 (at 0.75 R) less the blade's station twist
/// at 0.75 R. Rotors that only enter the trim leave the case.
void apply_trim(CaseDefinition& definition, const flight::PathTrim& trim);

/// trim_flight_path at trim_points, then apply_trim; throws before anything
/// is written when the path cannot be flown.
flight::PathTrim trim_case(CaseDefinition& definition);

/// trim.csv: one row per trimmed point, with units.
void write_trim_csv(const std::filesystem::path& path, const flight::PathTrim& trim);

}  // namespace rotornoise::io
