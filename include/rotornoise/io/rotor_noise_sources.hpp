#pragma once
/// The compact sources of the rotor blades of a vortex-lattice run, recorded
/// in memory step by step as the aerodynamics runs (paper fig. 3, issue 7):
/// one element per blade strip at the strip's quarter-chord point, with the
/// strip's aerodynamic force (its opposite acts on the fluid) and the strip's
/// section volume (the section area over c^2, linear in r between the
/// stations: a coordinate file's AirfoilSection::area(), else
/// naca_section_area_factor t; times c^2 and the strip width); and, for the
/// thickness noise, the same volume at the section's area centroid
/// (geometry::blade_section_area_centroid, 0.42 c for NACA 00xx), carried by
/// the blade's kinematics.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotornoise/acoustics/periodic_extension.hpp"
#include "rotornoise/acoustics/source_history.hpp"
#include "rotornoise/aero/uvlm_solver.hpp"
#include "rotornoise/io/case_definition.hpp"
#include "rotornoise/kinematics/rotor_kinematics.hpp"

namespace rotornoise::io {

/// Area of a NACA 4-digit section over thickness times chord: the integral of
/// its thickness distribution (Abbott & von Doenhoff §6.4), 0.6851.
inline constexpr double naca_section_area_factor = 0.6851;

class RotorNoiseSources {
 public:
  /// Elements for every strip of every blade of `definition.rotors`; the
  /// solver must have been built from `definition` (make_uvlm_problem).
  RotorNoiseSources(const CaseDefinition& definition, const aero::UvlmSolver& solver);

  /// Appends the solver's current step: positions and forces of the strips.
  void record(const aero::UvlmSolver& solver);

  std::size_t element_count() const { return elements_.size(); }
  std::size_t recorded_steps() const { return times_.size(); }

  /// From now on history() and thickness_history() continue the recorded
  /// steps by repeating their last period (acoustics::extend_by_last_period).
  void extend_by_last_period(const acoustics::PeriodicExtension& extension) {
    extension_ = extension;
  }
  /// How far the recorded loads are from that periodicity (the loading
  /// history); needs extend_by_last_period first.
  acoustics::PeriodicityMismatch periodicity_mismatch() const;

  /// The recorded history (extended, when asked) with its source-time
  /// derivatives by second-order finite differences
  /// (differentiate_in_source_time, one-sided ends): elements at the strips'
  /// quarter-chord points with their loads and volumes (the loading noise;
  /// the PSU-WOPWOP files of a run). Needs at least 5 recorded steps.
  acoustics::CompactSourceHistory history() const;

  /// The thickness sources: the same strips' volumes at their sections' area
  /// centroids, no load, differentiated as history(). A point volume at the
  /// centroid differs from the closed blade surface by O((k c)^2), at the
  /// quarter chord by O(k c) (docs/acoustics.md); names end in "thickness".
  acoustics::CompactSourceHistory thickness_history() const;

 private:
  struct Element {
    std::size_t surface = 0;
    std::size_t strip = 0;
    double volume = 0.0;  ///< m^3: section area times strip width
    std::string name;
    std::size_t blade = 0;  ///< index into blades_
    Vec3 centroid_blade;    ///< section area centroid, blade frame, m
  };
  // The recorded samples at `positions` (positions_ or centroid_positions_),
  // with the loads or without, not yet differentiated.
  acoustics::CompactSourceHistory samples(const std::vector<Vec3>& positions, bool with_loads,
                                          const std::string& name_suffix) const;
  // `recorded` continued by extension_, when one was asked for.
  acoustics::CompactSourceHistory extended(acoustics::CompactSourceHistory recorded) const;

  std::vector<Element> elements_;
  std::vector<kinematics::RotorBladeKinematics> blades_;  ///< as make_uvlm_problem builds them
  std::vector<double> times_;
  std::vector<Vec3> positions_;           ///< [step][element]
  std::vector<Vec3> centroid_positions_;  ///< inertial, [step][element]
  std::vector<Vec3> loads_;               ///< force on the fluid, N, [step][element]
  std::optional<acoustics::PeriodicExtension> extension_;
};

}  // namespace rotornoise::io
