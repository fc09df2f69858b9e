#pragma once
/// The trims refined with the free-wake model ([helicopter]
/// free_wake_trim_iterations = n; issue 7: "quasi-steady trims interpolated
/// along the path ... optionally refined with the free-wake model").
///
/// Each of the n passes runs the case's unsteady free-wake aerodynamics with
/// the current trims (no acoustics, nothing written), takes each rotor's
/// thrust (along its shaft) averaged over one revolution about every trim
/// point, and re-trims every point with the thrust corrections
/// T_free_wake - T_fast_model at the previous controls
/// (flight/thrust_corrections.hpp: the delta method). The revolution is
/// centred on the point's time and moved inside [start + the wake cut-off,
/// end], since the wake has developed only once its oldest rows are cut off.
/// Only the thrust is corrected (thrust_corrections.hpp says why); a
/// rotor that only enters the trim (aerodynamics = false) keeps the fast
/// model's.
#include <ostream>
#include <vector>

#include "rotornoise/backends/backend.hpp"
#include "rotornoise/flight/path_trim.hpp"
#include "rotornoise/io/case_definition.hpp"

namespace rotornoise::io {

struct FreeWakeTrimPass {
  /// max over the trim points and rotors of |T_free_wake - (T_fast_model +
  /// correction)| / (m g): how far the free wake was from the thrust that
  /// the pass's trims balanced.
  double largest_thrust_mismatch = 0.0;
  double wall_time_s = 0.0;
};

struct FreeWakeTrim {
  flight::PathTrim trim;  ///< after the last pass
  std::vector<FreeWakeTrimPass> passes;
};

/// Throws InputError at [helicopter] free_wake_trim_iterations when the case
/// asks for passes but its wake has no cut-off or its run is shorter than the
/// cut-off plus one revolution of the slowest rotor with aerodynamics.
void check_free_wake_trim(const CaseDefinition& definition);

/// `untrimmed` is the case as read (with [helicopter]), `trim` its fast-model
/// trim (trim_flight_path). Throws as check_free_wake_trim, and InputError at
/// [flight_path] when a re-trimmed point cannot be flown.
/// Prints a line per pass to `progress` when not null.
FreeWakeTrim refine_trim_with_free_wake(const CaseDefinition& untrimmed, flight::PathTrim trim,
                                        const backends::Backend& backend, int passes,
                                        std::ostream* progress);

}  // namespace rotornoise::io
