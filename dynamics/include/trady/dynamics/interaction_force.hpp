#pragma once
// Aerodynamic interaction between two nearby units (rotor downwash and thrust interference).
//
// NOT from the paper: a smooth, plausible stand-in so that approach and docking can be tested
// against a disturbance that grows as the units close in. For the relative position d = r_B − r_A
// of unit B seen from unit A (in {W}), the force on B is
//   F_B = −ẑ · scale · gain · w(‖d‖/range) · c(d)
//   w(s) = (1 − s²)² for s < 1, 0 otherwise      (C¹: value and slope vanish at the range)
//   c(d) = ((1 − d_z/√(‖d‖² + ε²)) / 2)²          (1 straight below A, 1/4 level with A, 0 above)
// i.e. a downward push, strongest when B flies in A's wash and fading to zero at `range`.

#include <Eigen/Core>

namespace trady {

/// Interaction parameters.
struct InteractionParameters {
  bool enabled = false;
  double scale = 1.0;
  double gain_n = 2.0;        ///< peak downward force at zero distance straight below [N]
  double range_m = 0.8;       ///< the force is exactly zero at and beyond this distance [m] (> 0)
  double softening_m = 0.05;  ///< ε [m] (> 0): keeps c(d) smooth when d → 0
};

/// @throws std::invalid_argument for range ≤ 0, softening ≤ 0, or non-finite values.
void validate(const InteractionParameters& parameters);

/// The force on unit B [N] in {W} given B's position relative to A [m] in {W}; zero when disabled or
/// when ‖d‖ ≥ range. Call it twice with the roles swapped for both units.
Eigen::Vector3d interaction_force(const InteractionParameters& parameters, const Eigen::Vector3d& relative_position_m);

}  // namespace trady
