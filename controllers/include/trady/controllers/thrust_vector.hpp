#pragma once
// Rotor thrust vectors with a compile-time upper bound on their length (no heap per cycle).

#include <Eigen/Core>

namespace trady {

/// Most rotors a controller in this library drives (TRADY: 4 per unit, 8 assembled).
inline constexpr int kMaxRotors = 16;

/// Thrusts λ_i [N], one per rotor, at most kMaxRotors; stored inline.
using ThrustVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1>;

/// A wrench allocation matrix with six rows (force [N]; torque [N·m]) and one column per rotor.
using AllocationMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxRotors>;

/// Its pseudo-inverse: one row per rotor.
using AllocationInverse = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxRotors, 6>;

}  // namespace trady
