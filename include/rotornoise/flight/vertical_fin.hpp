#pragma once
/// The vertical tail plane (fin) of a helicopter in the trim: a side force
/// that carries part of the main rotor's torque reaction in forward flight,
/// so that the tail rotor needs less thrust (the "unloading" of the tail
/// rotor by the fin that the paper's §5.4 names).
///
/// Model (as the empennage forces of Padfield 2007, Helicopter Flight
/// Dynamics, ch. 3, in the small-angle form of a trim): a lifting surface in the body's x–z plane,
/// lift along body y,
///   Y_fin = q S C_L,  q = (1/2) rho (u_x^2 + u_y^2),
///   C_L = clamp(a (sign(u_x) i + atan2(u_y, |u_x|)), -C_L,max, +C_L,max),
/// with u the air velocity relative to the fin in the body frame (x aft,
/// y starboard, z up), i the fin's incidence (positive with its leading edge
/// to starboard, so that it pushes to starboard in forward flight), a its
/// lift-curve slope and C_L,max its stall limit. atan2(u_y, |u_x|) is minus
/// the sideslip: air from starboard (u_y < 0) pushes the fin to port; in
/// rearward flight (u_x < 0) the incidence acts the other way. The
/// force acts at the fin's aerodynamic centre. Not modelled: the main and
/// tail rotors' wakes at the fin (blockage, sidewash), the fin's drag (it
/// belongs to the fuselage drag area), the vertical component of u.
#include "rotornoise/core/vec3.hpp"

namespace rotornoise::flight {

struct VerticalFin {
  double area = 0.0;   ///< S, m^2; 0: no fin
  Vec3 position_body;  ///< aerodynamic centre, m
  /// a, 1/rad; the default is Helmbold's low-aspect-ratio slope
  /// 2 pi A / (2 + sqrt(A^2 + 4)) = 2.6 at A = 2, rounded down.
  double lift_curve_slope = 2.5;
  double incidence = 0.0;             ///< i, rad, leading edge to starboard positive
  double max_lift_coefficient = 1.0;  ///< C_L,max (stall limit), > 0

  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// The fin's side force (body frame, N) for the air velocity relative to
/// the fin `air_velocity_body` (m/s) and air density (kg/m^3).
Vec3 fin_side_force(const VerticalFin& fin, const Vec3& air_velocity_body, double density);

}  // namespace rotornoise::flight
