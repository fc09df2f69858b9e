#pragma once
/// The "10 dB-down" interval of a level time history (14 CFR 36 Appendix A,
/// A36.4.5.1 (t(1), t(2)) and A36.4.5.5; ICAO Annex 16 Vol. I Appendix 2
/// §4.5): from the first record at or above L_max - 10 dB to the last one,
/// each end moved one record outwards when that record's level is closer to
/// L_max - 10 dB. A36.4.5.5: "the PNLT(k) values defining the limits of the
/// duration interval must be chosen from the PNLT(k) values closest to
/// PNLTM-10. For those cases with more than one peak value of PNLT(k), the
/// applicable limits must be chosen to yield the largest possible value for
/// the duration time" (first and last crossing, as here). Text checked at
/// http://www.faraim.org.s3-website-us-east-1.amazonaws.com/faa/far/14CFR/vol1/part36/27/page-27.html
#include <cstddef>
#include <span>

namespace rotornoise::metrics {

struct RecordRange {
  std::size_t first = 0;    ///< index of the first record inside
  std::size_t last = 0;     ///< index of the last record inside
  std::size_t maximum = 0;  ///< index of the (first) maximum
  /// The first record is still at or above L_max - 10 dB: the event began
  /// before the record did, so the interval (and an SEL or EPNL summed over
  /// it) is cut short there, and the level is a lower bound.
  bool cut_at_start = false;
  /// Likewise at the last record: the event goes on after the record ends.
  bool cut_at_end = false;
  /// Both 10 dB-down points lie inside the record.
  bool complete() const { return !cut_at_start && !cut_at_end; }
};

/// Throws std::invalid_argument for an empty history or one whose maximum
/// is not finite.
RecordRange ten_db_down_range(std::span<const double> levels);

}  // namespace rotornoise::metrics
