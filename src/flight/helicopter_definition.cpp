#include "rotornoise/flight/helicopter_definition.hpp"

#include <stdexcept>
#include <string>

namespace rotornoise::flight {

double HelicopterDefinition::weight() const { return mass * standard_gravity; }

void HelicopterDefinition::validate() const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("HelicopterDefinition: " + what);
  };
  if (!(mass > 0.0)) fail("mass must be > 0");
  if (!(drag_area_forward >= 0.0 && drag_area_side >= 0.0 && drag_area_vertical >= 0.0)) {
    fail("drag areas must be >= 0");
  }
  if (!(installed_power > 0.0)) fail("installed_power must be > 0");
  if (!(transmission_efficiency > 0.0 && transmission_efficiency <= 1.0)) {
    fail("transmission_efficiency must be in (0, 1]");
  }
  const auto check_range = [&](const ControlRange& range, const char* field) {
    if (!(range.min < range.max)) fail(std::string("limits.") + field + ": min must be < max");
  };
  check_range(limits.main_collective, "main_collective");
  check_range(limits.main_lateral_cyclic, "main_lateral_cyclic");
  check_range(limits.main_longitudinal_cyclic, "main_longitudinal_cyclic");
  check_range(limits.tail_collective, "tail_collective");
  try {
    main_rotor.validate();
    tail_rotor.validate();
    fin.validate();
  } catch (const std::invalid_argument& error) {
    fail(error.what());
  }
}

}  // namespace rotornoise::flight
