#pragma once
// Which sign change of a scalar function g(t, x) counts as a crossing.

#include <string_view>

namespace trady {

/// Direction of a zero crossing of g. A conjunct "g ≥ 0" becomes true on a rising crossing
/// (g goes from negative to non-negative) and becomes false on a falling one.
enum class CrossingDirection {
  kRising,   ///< g increases through zero (CVODE direction +1)
  kFalling,  ///< g decreases through zero (CVODE direction −1)
  kEither,   ///< both (CVODE direction 0)
};

/// The CVODE root-direction code (+1, −1, 0) of a direction.
constexpr int cvode_root_direction(CrossingDirection direction) {
  switch (direction) {
    case CrossingDirection::kRising:
      return 1;
    case CrossingDirection::kFalling:
      return -1;
    case CrossingDirection::kEither:
      return 0;
  }
  return 0;
}

/// "rising", "falling" or "either".
constexpr std::string_view to_string(CrossingDirection direction) {
  switch (direction) {
    case CrossingDirection::kRising:
      return "rising";
    case CrossingDirection::kFalling:
      return "falling";
    case CrossingDirection::kEither:
      return "either";
  }
  return "either";
}

}  // namespace trady
