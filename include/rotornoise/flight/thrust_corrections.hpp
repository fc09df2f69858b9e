#pragma once
/// Free-wake corrections of the fast rotor model's thrust, for the trim
/// (io/free_wake_trim.hpp): the loose coupling's delta method, in which the
/// trim balances the fast model's loads plus the difference between the free
/// wake's and the fast model's revolution-mean thrust at the previous
/// controls, held fixed while the controls change (as comprehensive codes
/// couple CFD loads into a trim, e.g. Potsdam et al. 2006, J. Aircraft 43(3),
/// "delta airloads"). Only the thrust, along each hub's z axis: the
/// free wake's forces lack the blades' profile drag and its moments about
/// the hub come with flapping prescribed from the fast model, so neither
/// in-plane forces, torque nor hub moments are comparable.
namespace rotornoise::flight {

struct ThrustCorrections {
  double main = 0.0;  ///< N, added to the main rotor's thrust
  double tail = 0.0;  ///< N, added to the tail rotor's thrust
};

}  // namespace rotornoise::flight
