#pragma once
// Rotor actuator model: thrust saturation, first-order lag, per-rotor efficiency.
//
// Each rotor i follows τ_m λ̇_i = sat(λ_cmd,i) − λ_i with sat(·) = clamp to [0, λ_max], and delivers
// the thrust η_i λ_i to the airframe, where η_i is an efficiency factor (1 = the model is exact;
// 0.9 = the rotor pushes 10 % less than the controller believes — a model error to test against).
// The default τ_m = 0.05 s is a typical thrust response of a 5-inch propeller on a brushless motor
// driven by an ESC (20–50 ms measured on similar hardware); it is a modelling choice, not a number
// from the paper.

#include <Eigen/Core>

namespace trady {

/// Parameters of n identical motors with individual efficiencies.
struct MotorParameters {
  double time_constant_s = 0.05;  ///< τ_m ≥ 0 [s]; 0 means thrust follows the command instantly
  double max_thrust_n = 7.0;      ///< λ_max > 0 [N] (table:op_param)
  /// η_i > 0 per rotor (dim n), or empty for η_i = 1.
  Eigen::VectorXd efficiency;
};

/// @throws std::invalid_argument for τ_m < 0 or non-finite, λ_max ≤ 0, or a non-positive η_i.
void validate(const MotorParameters& parameters);

/// Clamps each command to [0, λ_max] [N], written to `saturated_n` (may alias `commanded_n`).
void saturate_thrust(const MotorParameters& parameters, const Eigen::Ref<const Eigen::VectorXd>& commanded_n,
                     Eigen::Ref<Eigen::VectorXd> saturated_n);

/// λ̇ = (sat(λ_cmd) − λ)/τ_m [N/s] for the continuous-time simulator; allocation-free.
/// @throws std::invalid_argument when τ_m = 0 (no state to integrate) or the sizes differ.
void motor_thrust_derivative(const MotorParameters& parameters, const Eigen::Ref<const Eigen::VectorXd>& thrust_n,
                             const Eigen::Ref<const Eigen::VectorXd>& commanded_n,
                             Eigen::Ref<Eigen::VectorXd> thrust_rate_n_per_s);

/// Advances λ by dt ≥ 0 [s] under a command held constant over the step (exact solution of the
/// lag: λ ← s + (λ − s) e^{−dt/τ_m}, s = sat(λ_cmd)); with τ_m = 0, λ ← s. Allocation-free.
/// @throws std::invalid_argument for dt < 0 or sizes that differ.
void step_motors(const MotorParameters& parameters, double dt_s, const Eigen::Ref<const Eigen::VectorXd>& commanded_n,
                 Eigen::Ref<Eigen::VectorXd> thrust_n);

/// Thrust that reaches the airframe: η_i λ_i [N] (may alias `thrust_n`).
void delivered_thrust(const MotorParameters& parameters, const Eigen::Ref<const Eigen::VectorXd>& thrust_n,
                      Eigen::Ref<Eigen::VectorXd> delivered_n);

}  // namespace trady
