#pragma once
// Per-rotor thrust saturation with a report of what was cut.

#include <Eigen/Core>

namespace trady {

/// What saturate() changed.
struct SaturationReport {
  int clipped_rotors = 0;     ///< rotors whose thrust lay outside [0, λ_max]
  double max_clip_n = 0.0;    ///< largest |λ_i − sat(λ_i)| [N]
  double total_clip_n = 0.0;  ///< Σ |λ_i − sat(λ_i)| [N]
};

/// Clips every thrust into [0, max_thrust_n] in place and reports by how much. Use it after the
/// thrust transition (equation:trans_lambda), whose scaling can push rotors past their limit.
/// @throws std::invalid_argument if max_thrust_n is not finite and > 0.
SaturationReport saturate(Eigen::Ref<Eigen::VectorXd> thrusts_n, double max_thrust_n);

}  // namespace trady
