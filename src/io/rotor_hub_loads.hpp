#pragma once
// The air loads on one rotor of a run at the solver's current step: the
// strip forces of its blades (UvlmSolver::loads) summed, in hub-frame
// components (hub z along the shaft), moments about the hub centre. Read by
// the rotor CSV of `rotornoise run` and by the free-wake trim.
#include <cstddef>

#include "rotornoise/aero/uvlm_solver.hpp"
#include "rotornoise/io/case_definition.hpp"
#include "rotornoise/kinematics/rotor_kinematics.hpp"

namespace rotornoise::io {

struct HubLoads {
  Vec3 force_hub;   ///< N
  Vec3 moment_hub;  ///< N m, about the hub centre
};

class RotorHubLoads {
 public:
  /// The rotor definition.rotors[rotor_index], whose blade 0 is the solver's
  /// surface `first_surface` (surfaces first, then each rotor's blades).
  RotorHubLoads(const CaseDefinition& definition, std::size_t rotor_index,
                std::size_t first_surface);
  HubLoads at(const aero::UvlmSolver& solver) const;
  const RotorPlacement& rotor() const { return rotor_; }

 private:
  const RotorPlacement& rotor_;
  std::size_t first_surface_;
  kinematics::RotorBladeKinematics hub_;  // blade 0's kinematics, for its hub frame
};

}  // namespace rotornoise::io
