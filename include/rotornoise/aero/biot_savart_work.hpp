#pragma once
/// How much Biot–Savart work UvlmSolver::advance asks of its back-end (issue
/// 6): target–segment interactions, the unit of the direct sum's cost, so a
/// run's stage times can be set against a GPU's interaction rate limit.
#include <array>
#include <cstdint>
#include <string_view>
#include <utility>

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
  /// Adds another step's or run's counts stage by stage.
  BiotSavartWork& operator+=(const BiotSavartWork& other) {
    wake_velocity += other.wake_velocity;
    wake_right_hand_side += other.wake_right_hand_side;
    loads += other.loads;
    return *this;
  }
  /// (name, count) of every stage in the order above, for reports; the names
  /// are the members' (and UvlmStageTimes' stages).
  std::array<std::pair<std::string_view, std::uint64_t>, 3> named() const {
    return {{{"wake_velocity", wake_velocity},
             {"wake_right_hand_side", wake_right_hand_side},
             {"loads", loads}}};
  }
};

}  // namespace rotornoise::aero
