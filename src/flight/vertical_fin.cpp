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
  if (!(area >= 0.0 && std::isfinite(area))) fail("area must be finite and >= 0");
  if (!(std::isfinite(position_body.x) && std::isfinite(position_body.y) &&
        std::isfinite(position_body.z))) {
    fail("position_body must be finite");
  }
  if (!(lift_curve_slope > 0.0)) fail("lift_curve_slope must be > 0");
  if (!(max_lift_coefficient > 0.0)) fail("max_lift_coefficient must be > 0");
  if (!std::isfinite(incidence)) fail("incidence must be finite");
}

Vec3 fin_side_force(const VerticalFin& fin, const Vec3& air_velocity_body, double density) {
  const double horizontal_speed_squared =
      air_velocity_body.x * air_velocity_body.x + air_velocity_body.y * air_velocity_body.y;
  if (fin.area == 0.0 || horizontal_speed_squared == 0.0) {
    return {};
  }
  // In rearward flight (u_x < 0) the flow meets the fin from behind: the
  // incidence acts the other way, while air from starboard still pushes to
  // port. A small-angle model either way; the clamp bounds it in sideways
  // flight.
  const double angle_of_attack = (air_velocity_body.x < 0.0 ? -fin.incidence : fin.incidence) +
                                 std::atan2(air_velocity_body.y, std::abs(air_velocity_body.x));
  const double lift_coefficient = std::clamp(fin.lift_curve_slope * angle_of_attack,
                                             -fin.max_lift_coefficient, fin.max_lift_coefficient);
  const double dynamic_pressure = 0.5 * density * horizontal_speed_squared;
  return {0.0, dynamic_pressure * fin.area * lift_coefficient, 0.0};
}

}  // namespace rotornoise::flight
