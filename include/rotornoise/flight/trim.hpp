#pragma once
/// Quasi-steady trim: the controls (theta0, theta1c, theta1s, tail theta0)
/// and fuselage pitch and roll for which forces and moments about the cg
/// balance (helicopter_loads.hpp), by Newton's method with a
/// finite-difference Jacobian and a backtracking line search.
///
/// Residuals are scaled: forces by m g, moments by m g R (R the main-rotor
/// radius). Converged when every scaled force and moment is below its
/// tolerance (default 1e-6: 0.064 N and 0.46 N m for the example helicopter).
#include <array>
#include <optional>

#include "rotornoise/flight/helicopter_loads.hpp"

namespace rotornoise::flight {

struct TrimSettings {
  RotorModelSettings rotor;
  double force_tolerance = 1e-6;   ///< fraction of the weight
  double moment_tolerance = 1e-6;  ///< fraction of m g R
  int max_iterations = 40;
};

struct TrimResult {
  FlightCondition condition;
  TrimVariables variables;
  HelicopterLoads loads;
  RotorStates rotor_states;
  std::array<double, 6> residual{};  ///< F_x, F_y, F_z / (m g), M_x, M_y, M_z / (m g R)
  double force_residual = 0.0;       ///< max |F_i| / (m g)
  double moment_residual = 0.0;      ///< max |M_i| / (m g R)
  int iterations = 0;
  bool converged = false;
  ThrustCorrections thrust_corrections;  ///< the free-wake corrections balanced
};

/// Trims from a hover-like first guess, or from `start` (a neighbouring
/// trim), with the rotors' thrust corrected by `corrections`.
TrimResult trim(const HelicopterDefinition& helicopter, const FlightCondition& condition,
                const TrimSettings& settings = {},
                const std::optional<TrimResult>& start = std::nullopt,
                const ThrustCorrections& corrections = {});

}  // namespace rotornoise::flight
