#pragma once
// Physical constants shared by the dynamics models.

namespace trady {

/// Gravitational acceleration g [m/s²]; the paper's value (γ = atan(a/9.81) in constraint ∗5).
inline constexpr double kGravity_mps2 = 9.81;

}  // namespace trady
