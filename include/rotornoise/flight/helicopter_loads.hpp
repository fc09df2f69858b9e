#pragma once
/// Forces and moments about the centre of gravity of a helicopter in a
/// flight condition for given controls and attitude: the residual the trim
/// drives to zero.
///
///   sum F = F_MR + F_TR + Y_fin + D_fuselage + m g - m a = 0
///   sum M_cg = sum (r_hub - r_cg) x F_rotor + M_rotor + (r_fin - r_cg) x Y_fin = 0
/// (Padfield 2007, Helicopter Flight Dynamics, ch. 4, trim), body frame (x aft, y starboard,
/// z up), rotor loads revolution-averaged (rotor_model.hpp). Fuselage drag
/// acts at the cg, per body axis on the cross-flow principle:
/// D_i = -(1/2) rho f_i |v_i| v_i (v the body velocity relative to the air). The
/// vertical fin's side force: vertical_fin.hpp. Not modelled: fuselage and
/// horizontal-tail lift and moments, rotor–fuselage, rotor–fin and main–tail-rotor
/// interference.
#include "rotornoise/core/rotation.hpp"
#include "rotornoise/flight/flight_condition.hpp"
#include "rotornoise/flight/helicopter_definition.hpp"
#include "rotornoise/flight/rotor_model.hpp"
#include "rotornoise/flight/thrust_corrections.hpp"

namespace rotornoise::flight {

/// The six trim unknowns.
struct TrimVariables {
  double main_collective = 0.0;     ///< theta0 (at 0.75 R), rad
  double main_cyclic_cosine = 0.0;  ///< theta1c (lateral cyclic), rad
  double main_cyclic_sine = 0.0;    ///< theta1s (longitudinal cyclic), rad
  double tail_collective = 0.0;     ///< theta0 of the tail rotor, rad
  /// Fuselage attitude relative to the heading frame, the repo's z-y-x
  /// angles with yaw 0: body_to_heading = R_y(pitch) R_x(roll). Pitch
  /// positive nose up; roll about body +x (aft), positive starboard side up.
  double pitch = 0.0;  ///< rad
  double roll = 0.0;   ///< rad
};

struct HelicopterLoads {
  Vec3 force_body;             ///< sum of forces incl. -m a, N
  Vec3 moment_body;            ///< sum of moments about the cg, N m
  Vec3 main_rotor_force_body;  ///< with the thrust correction
  Vec3 tail_rotor_force_body;  ///< with the thrust correction
  Vec3 fuselage_drag_body;
  Vec3 fin_force_body;  ///< the vertical fin's side force, N
  Vec3 weight_body;
  Vec3 inertial_force_body;  ///< -m a
  Rotation body_to_heading;
  RotorSolution main_rotor;  ///< the fast model's, without the thrust correction
  RotorSolution tail_rotor;
  double rotor_power = 0.0;   ///< main + tail shaft power, W
  double engine_power = 0.0;  ///< rotor_power / transmission efficiency, W
};

/// Rotor states carried from one evaluation to the next (warm start).
struct RotorStates {
  RotorState main;
  RotorState tail;
};

/// Rotor air velocities follow from the flight condition and attitude (no
/// angular rates). `states` is the initial guess for the rotor solutions
/// and receives the converged ones. `corrections` are added to the rotors'
/// thrust (along each hub z axis) in the forces and moments.
HelicopterLoads evaluate_helicopter_loads(const HelicopterDefinition& helicopter,
                                          const FlightCondition& condition,
                                          const TrimVariables& variables,
                                          const RotorModelSettings& settings, RotorStates& states,
                                          const ThrustCorrections& corrections = {});

}  // namespace rotornoise::flight
