#pragma once
// Generators shared by the dynamics property tests. Values are drawn through RapidCheck, so a failing
// property prints its seed and shrinks towards simple inputs.

#include <rapidcheck.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "trady/dynamics/rotor_configuration.hpp"

namespace trady::testing {

/// A double in [low, high] on a grid of 1e6 steps (shrinks towards `low`).
inline double in_range(double low, double high) {
  constexpr int kSteps = 1'000'000;
  return low + (high - low) * static_cast<double>(*rc::gen::inRange(0, kSteps + 1)) / kSteps;
}

inline Eigen::Vector3d vector_in_box(double half_width) {
  return {in_range(-half_width, half_width), in_range(-half_width, half_width), in_range(-half_width, half_width)};
}

/// A rotation from a random unit quaternion (never degenerate: components are bounded away from 0 norm).
inline Eigen::Quaterniond rotation() {
  Eigen::Vector4d c(in_range(-1, 1), in_range(-1, 1), in_range(-1, 1), in_range(-1, 1));
  if (c.norm() < 1e-3) {
    c = Eigen::Vector4d(1, 0, 0, 0);
  }
  c.normalize();
  return {c[0], c[1], c[2], c[3]};
}

/// n rotors within 0.5 m of the CoG, pointing into the upper hemisphere with a polar angle ≤ 0.8 rad.
inline RotorConfiguration rotor_configuration(int n) {
  std::vector<Rotor> rotors(static_cast<std::size_t>(n));
  for (Rotor& rotor : rotors) {
    rotor.position_m = vector_in_box(0.5);
    rotor.direction = rotor_direction(in_range(0.0, 0.8), in_range(-3.14159, 3.14159));
    rotor.spin = *rc::gen::element(1, -1);
  }
  return {rotors, in_range(-0.02, 0.02), in_range(1.0, 10.0)};
}

}  // namespace trady::testing
