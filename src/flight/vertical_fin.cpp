#include "rotornoise/flight/vertical_fin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rotornoise::flight {

void VerticalFin::validate() const {
  const auto fail = [](const char* what) {
    throw std::invalid_argument(std::string("VerticalFin: ") + what);
  };
  if (!(area >= 0.0)) fail("area must be >= 0");
  if (!(lift_curve_slope > 0.0)) fail("lift_curve_slope must be > 0");
  if (!(max_lift_coefficient > 0.0)) fail("max_lift_coefficient must be > 0");
  if (!std::isfinite(incidence)) fail("incidence must be finite");
}

Vec3 fin_force_body(const VerticalFin& fin, const Vec3& air_velocity_body, double density) {
  const double horizontal_speed_squared =
      air_velocity_body.x * air_velocity_body.x + air_velocity_body.y * air_velocity_body.y;
  if (fin.area == 0.0 || horizontal_speed_squared == 0.0) {
    return {};
  }
  // |u_x|: the fin is symmetric fore and aft in this model, so rearward
  // flight sees the same angle of attack as forward flight (a small-angle
  // model either way; the clamp keeps it bounded in sideways flight).
  const double angle_of_attack =
      fin.incidence + std::atan2(air_velocity_body.y, std::abs(air_velocity_body.x));
  const double lift_coefficient = std::clamp(fin.lift_curve_slope * angle_of_attack,
                                             -fin.max_lift_coefficient, fin.max_lift_coefficient);
  const double dynamic_pressure = 0.5 * density * horizontal_speed_squared;
  return {0.0, dynamic_pressure * fin.area * lift_coefficient, 0.0};
}

}  // namespace rotornoise::flight
