#pragma once
// Static hover thrust λ_s and the tilted frame {C} of an under-actuated tilted-rotor multirotor
// (equation:force_condition … equation:final2).

#include <Eigen/Core>

#include "trady/dynamics/constants.hpp"
#include "trady/dynamics/rotor_configuration.hpp"

namespace trady {

/// How λ_s is chosen.
enum class StaticThrustMethod {
  /// λ_s = λ_s·1, scaled so that ‖Q_tran λ_s‖ = mg (the paper's assumption, constraints ∗3–∗4).
  /// Q_rot λ_s is then whatever the geometry leaves; see StaticHover::torque_residual_nm.
  kUniform,
  /// The least-norm solution of the 4×n linear system [Q_rot; ẑᵀ Q_tran] λ = (0, 0, 0, mg), then
  /// rescaled so that ‖Q_tran λ_s‖ = mg: torque-free by construction (equation:torquecondition2).
  /// For n = 4 this λ_s is unique; for n > 4 it is the smallest-norm solution of that system.
  kLeastNorm,
};

/// Result of static_hover(): everything the unit's under-actuated controller needs.
struct StaticHover {
  Eigen::VectorXd lambda_s_n;                         ///< λ_s [N] (dim n)
  Eigen::Vector3d hover_force_n;                      ///< F_z = Q_tran λ_s in {CoG} [N], ‖F_z‖ = mg
  Eigen::Vector3d torque_residual_nm;                 ///< Q_rot λ_s in {CoG} [N·m] (0 for kLeastNorm)
  Eigen::Matrix3d rotation_c;                         ///< R_C: maps {CoG} vectors into {C}; R_C F_z = (0, 0, mg)
  Eigen::Matrix<double, 3, Eigen::Dynamic> q_tran_c;  ///< Q'_tran = R_C Q_tran (equation:final1)
  Eigen::Matrix<double, 3, Eigen::Dynamic> q_rot_c;   ///< Q'_rot = R_C Q_rot (equation:final2)
  /// Lean of F_z from the {CoG} z axis [rad]: F_z ∝ (sin θ_y cos θ_x, −sin θ_x, cos θ_y cos θ_x),
  /// i.e. F_z = R_y(θ_y) R_x(θ_x) ẑ mg. TRADY unit: θ_x = 0, θ_y ≈ +0.041 (F_z leans towards +x).
  double tilt_about_x_rad = 0.0;
  double tilt_about_y_rad = 0.0;
  bool feasible = false;  ///< 0 ≤ λ_s,i ≤ λ_max for every rotor
};

/// The rotation R_C with R_C f̂ = ẑ of least angle (axis f̂ × ẑ), for a non-zero force direction
/// (equation:define_rc). @throws std::invalid_argument for a zero or non-finite vector, or one
/// pointing straight down (no unique least rotation).
Eigen::Matrix3d minimal_rotation_to_z(const Eigen::Vector3d& force);

/// λ_s, R_C and the allocation in {C} for a configuration carrying mass m [kg] under gravity g
/// [m/s²] (equation:force_condition, equation:torque_condition, equation:define_rc,
/// equation:final1, equation:final2). `counter_torque` selects the Q_rot used for the torque
/// condition (the paper: kOmit).
/// @throws std::invalid_argument for m ≤ 0 or g ≤ 0, a configuration whose thrusts cannot produce
///         a non-zero upward force, or (kLeastNorm) a rank-deficient 4×n system.
StaticHover static_hover(const RotorConfiguration& rotors, double mass_kg,
                         StaticThrustMethod method = StaticThrustMethod::kUniform,
                         CounterTorque counter_torque = CounterTorque::kOmit, double gravity_mps2 = kGravity_mps2);

}  // namespace trady
