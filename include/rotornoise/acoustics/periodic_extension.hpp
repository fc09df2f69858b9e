#pragma once
/// Continues a recorded compact source history beyond its recorded steps by
/// repeating its last period, translated with a constant velocity: the
/// paper's §5.3 extension ("a steady state has been reached at the end of the
/// manoeuvre and the aerodynamic loading of the last revolution is
/// repeatedly used until the final acoustic analysis time is reached"), for a
/// rotor in steady straight flight (attitude held, hub moving at `velocity`).
#include <cstddef>

#include "rotornoise/acoustics/source_history.hpp"
#include "rotornoise/core/vec3.hpp"

namespace rotornoise::acoustics {

struct PeriodicExtension {
  /// Recorded steps in one period (one revolution of every rotor): the
  /// history's last `period_steps` samples are repeated.
  std::size_t period_steps = 0;
  /// m/s, inertial: the sources of one period later are those of the last
  /// period moved by velocity * period.
  Vec3 velocity_inertial;
  /// s: the extended history covers [start, end] (it keeps every recorded
  /// step; samples are added only outside the recorded span).
  double start = 0.0;
  double end = 0.0;
};

/// How far the recording is from the steady state the extension assumes:
/// the last sample against the one a period earlier, moved by velocity *
/// period. Zero for an exactly periodic history.
struct PeriodicityMismatch {
  /// max over elements |load(last) - load(last - period)|, over the largest
  /// |load| of the last period (0 when every load is zero).
  double load = 0.0;
  /// The same change in the rms over elements: sqrt(sum |load(last) -
  /// load(last - period)|^2 / sum |load(last)|^2) (0 when every load is
  /// zero). A free wake's blade-vortex encounters differ from one revolution
  /// to the next at a few strips, which sets `load`; this says how much of
  /// the whole loading changed.
  double load_rms = 0.0;
  /// The total load (sum over elements) of the last sample against the one a
  /// period earlier, over the total's magnitude (0 when it is zero).
  double total_load = 0.0;
  /// m: max over elements |y(last) - y(last - period) - velocity * period|.
  double position = 0.0;
};

/// The recorded history (positions, loads and volumes; derivatives are not
/// copied: differentiate the result) extended over [start, end] on the same
/// uniform step. Sample N - 1 + j (j >= 1) is sample N - 1 + j - m P, and
/// sample -j is sample -j + m P, with m the number of periods that brings
/// the index into the last period [N - P, N - 1], moved by +-m P h velocity.
/// Throws std::invalid_argument when the times are not uniform (relative
/// deviation > 1e-9), period_steps is 0, or fewer than period_steps + 1
/// samples are recorded (the mismatch needs one sample before the period).
CompactSourceHistory extend_by_last_period(const CompactSourceHistory& recorded,
                                           const PeriodicExtension& extension);

/// The mismatch of `recorded` against the periodicity `extension` assumes
/// (same preconditions as extend_by_last_period).
PeriodicityMismatch periodicity_mismatch(const CompactSourceHistory& recorded,
                                         const PeriodicExtension& extension);

}  // namespace rotornoise::acoustics
