#pragma once
/// How much Biot–Savart work UvlmSolver::advance asks of its back-end (issue
/// 6): target–segment interactions, the unit of the direct sum's cost, so a
/// run's stage times can be set against a GPU's interaction rate limit.
#include <cstdint>

namespace rotornoise::aero {

/// Target–segment pairs of the Biot–Savart calls of UvlmSolver::advance, by
/// the stage (UvlmStageTimes) that makes them. The influence matrix is not
/// counted: it is rings on collocation points, a fixed small share.
struct BiotSavartWork {
  /// All bound and wake segments at the wake nodes (free wake only).
  std::uint64_t wake_velocity = 0;
  /// The known wake at the collocation points.
  std::uint64_t wake_right_hand_side = 0;
  /// All segments at the bound-segment midpoints.
  std::uint64_t loads = 0;

  /// Sum of the three.
  std::uint64_t total() const { return wake_velocity + wake_right_hand_side + loads; }
};

}  // namespace rotornoise::aero
