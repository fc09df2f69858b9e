#include "io/rotor_hub_loads.hpp"

#include <memory>

namespace rotornoise::io {

RotorHubLoads::RotorHubLoads(const CaseDefinition& definition, std::size_t rotor_index,
                             std::size_t first_surface)
    : rotor_(definition.rotors[rotor_index]),
      first_surface_(first_surface),
      hub_(definition.motion,
           std::make_shared<const kinematics::RotorMotionDefinition>(rotor_.motion), 0) {}

HubLoads RotorHubLoads::at(const aero::UvlmSolver& solver) const {
  const kinematics::BodyState hub = hub_.hub_state(solver.time());
  Vec3 force;
  Vec3 moment;
  for (int blade = 0; blade < rotor_.motion.blade_count; ++blade) {
    const aero::SurfaceLoads& loads =
        solver.loads().surfaces[first_surface_ + static_cast<std::size_t>(blade)];
    for (const aero::StripLoad& strip : loads.strips) {
      force += strip.force;
      moment += cross(strip.quarter_chord_point - hub.origin_inertial, strip.force);
    }
  }
  // Inertial to hub frame.
  const Rotation inertial_to_hub = hub.body_to_inertial.inverse();
  return {inertial_to_hub.apply(force), inertial_to_hub.apply(moment)};
}

}  // namespace rotornoise::io
