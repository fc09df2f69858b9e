#include "rotornoise/metrics/ten_db_down.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotornoise::metrics {

RecordRange ten_db_down_range(std::span<const double> levels) {
  if (levels.empty()) {
    throw std::invalid_argument("a level history needs at least one record");
  }
  RecordRange range;
  range.maximum =
      static_cast<std::size_t>(std::max_element(levels.begin(), levels.end()) - levels.begin());
  const double peak = levels[range.maximum];
  if (!std::isfinite(peak)) {
    throw std::invalid_argument("the maximum of a level history must be finite");
  }
  const double threshold = peak - 10.0;
  const auto distance = [&](std::size_t i) { return std::abs(levels[i] - threshold); };
  range.first = static_cast<std::size_t>(
      std::find_if(levels.begin(), levels.end(), [&](double l) { return l >= threshold; }) -
      levels.begin());
  range.last = levels.size() - 1 -
               static_cast<std::size_t>(std::find_if(levels.rbegin(), levels.rend(),
                                                     [&](double l) { return l >= threshold; }) -
                                        levels.rbegin());
  range.cut_at_start = range.first == 0;
  range.cut_at_end = range.last == levels.size() - 1;
  // A36.4.5.5: when the 10 dB-down points fall between records, the records
  // closest to PNLTM - 10 dB bound the interval.
  if (range.first > 0 && distance(range.first - 1) < distance(range.first)) {
    --range.first;
  }
  if (range.last + 1 < levels.size() && distance(range.last + 1) < distance(range.last)) {
    ++range.last;
  }
  return range;
}

}  // namespace rotornoise::metrics
