#include <cmath>
#include <stdexcept>

#include "rotornoise/aero/uvlm_settings.hpp"

namespace rotornoise::aero {

long step_count(const TimeStepping& time) {
  if (!(time.time_step > 0.0) || !(time.end_time > time.start_time)) {
    throw std::invalid_argument("UvlmSolver: need time_step > 0 and end_time > start_time");
  }
  const double steps = (time.end_time - time.start_time) / time.time_step;
  const double nearest = std::round(steps);
  return static_cast<long>(std::abs(steps - nearest) < 1e-4 ? nearest : std::ceil(steps));
}

long steps_from(const TimeStepping& time, double first_time) {
  long kept = 0;
  for (long n = 1, total = step_count(time); n <= total; ++n) {
    kept += time.start_time + static_cast<double>(n) * time.time_step >= first_time ? 1 : 0;
  }
  return kept;
}

}  // namespace rotornoise::aero
