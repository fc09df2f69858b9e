#pragma once
// The helicopter of the chain tests, as case-file text: the paper's 6.5 t
// helicopter ([helicopter]) with a main rotor of 2 x 4 panels a blade and a
// tail rotor that enters the trim only ([[rotor]] tables).
#include <string>

namespace rotornoise::test {

/// [helicopter] and both [[rotor]] tables; `helicopter_keys` (lines of
/// key = value) go into [helicopter].
inline std::string small_helicopter_tables(double mass, const std::string& helicopter_keys) {
  return R"([helicopter]
main_rotor = "main"
tail_rotor = "tail"
mass = )" +
         std::to_string(mass) +
         R"(
drag_area = 1.8
side_drag_area = 12.0
vertical_drag_area = 15.0
installed_power = 2.0e6
transmission_efficiency = 0.95
)" + helicopter_keys +
         R"([[rotor]]
name = "main"
blades = 5
radius = 7.3
rpm = 285.17
hub_offset = [0.0, 0.0, 2.0]
hub_orientation = [0.0, -5.0, 0.0]
hinge_offset = 0.292
chordwise_panels = 2
spanwise_panels = 4
[[rotor.station]]
r = 0.2
chord = 0.064
twist = 4.5
[[rotor.station]]
r = 1.0
chord = 0.064
twist = -3.5
[[rotor]]
name = "tail"
aerodynamics = false
blades = 4
radius = 1.46
rpm = 1425.9
hub_offset = [8.4, 0.5, 0.8]
hub_orientation = [-75.0, 0.0, 0.0]
chordwise_panels = 1
spanwise_panels = 2
[[rotor.station]]
r = 0.2
chord = 0.14
[[rotor.station]]
r = 1.0
chord = 0.14
)";
}

}  // namespace rotornoise::test
