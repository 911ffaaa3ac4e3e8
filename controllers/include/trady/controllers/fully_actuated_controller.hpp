#pragma once
// Flight control of the assembled, fully-actuated TRADY (sec. Fully-actuated Flight Control).

#include <Eigen/Core>

#include "trady/controllers/flight_state.hpp"
#include "trady/controllers/integral_carry_over.hpp"
#include "trady/controllers/pid.hpp"
#include "trady/controllers/pseudo_inverse.hpp"
#include "trady/controllers/thrust_vector.hpp"

namespace trady {

/// The assembled body as the controller models it, everything in its {CoG} frame.
struct FullyActuatedModel {
  double mass_kg = 0.0;                                    ///< m > 0
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();  ///< about the CoG (SPD)
  AllocationMatrix allocation;                             ///< Q = [Q_tran; Q_rot], 6×n (equation:allocation)
  double max_thrust_n = 0.0;                               ///< λ_max > 0 [N]
};

/// How the pseudo-inverse is formed. Both give the same λ whenever Q has full row rank (the
/// least-norm solution of Qλ = w does not depend on an invertible row scaling); they differ in
/// which directions the tolerance discards when Q is (nearly) rank-deficient.
enum class AllocationScaling {
  /// Q_n = [Q_tran/m; I⁻¹Q_rot] and w_n = (f/m, I⁻¹τ), i.e. accelerations: the makers' choice,
  /// which makes one tolerance meaningful for forces and torques alike.
  kNormalised,
  /// Q and (f, τ) as they are [N], [N·m].
  kPlain,
};

/// The range of rotors one copy of the controller drives (distributed control: each unit runs the
/// whole assembled model and outputs only its own rotors).
struct RotorSlice {
  int first = 0;   ///< index of the first rotor driven
  int count = -1;  ///< number of rotors driven; −1 = all from `first` on
  /// Unit u (0 = female, 1 = male) of the assembled TRADY, whose rotors are 4u … 4u + 3.
  static RotorSlice trady_unit(int unit_index) { return {4 * unit_index, 4}; }
};

/// Gains. Position PID on e_r = r_des − r in {W} → acceleration [m/s²] (no gravity feed-forward);
/// attitude PID on e_α = α_des − α (roll, pitch, yaw; wrapped) → angular acceleration [rad/s²].
struct FullyActuatedGains {
  PidGains position = default_position_gains();
  PidGains attitude = default_attitude_gains();
  double pseudo_inverse_tolerance = kDefaultPseudoInverseTolerance;  ///< on singular values of Q_n or Q
  AllocationScaling scaling = AllocationScaling::kNormalised;

  /// kp = 4 s⁻², ki = 2 s⁻³, kd = 3 s⁻¹ on every axis, |Ki∫e| ≤ (2, 2, 2g) m/s²: poles of
  /// s³ + kd s² + kp s + ki at −1, −1 ± i (our choice; the makers' gains are not in FACTS).
  static PidGains default_position_gains();
  /// kp = (60, 60, 30) s⁻², ki = (40, 40, 15) s⁻³, kd = (12, 12, 10) s⁻¹, |Ki∫e| ≤ 10 rad/s²: poles
  /// near −0.78, −5.6 ± 4.4i (roll, pitch) and −0.62, −4.7 ± 1.5i (yaw) (our choice).
  static PidGains default_attitude_gains();
};

/// Targets from the motion planner.
struct FullyActuatedTarget {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();          ///< r_des in {W} [m]
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();        ///< ṙ_des in {W} [m/s]
  Eigen::Vector3d roll_pitch_yaw_rad = Eigen::Vector3d::Zero();  ///< α_des of {CoG} [rad]
};

/// Everything one control cycle computed.
struct FullyActuatedOutput {
  ThrustVector thrusts_n;                                    ///< the slice's λ, saturated to [0, λ_max] [N]
  ThrustVector unclipped_thrusts_n;                          ///< the slice's λ = Q⁺ (f; τ) before saturation [N]
  Eigen::Vector3d force_world_n = Eigen::Vector3d::Zero();   ///< m·PID in {W} [N]
  Eigen::Vector3d force_body_n = Eigen::Vector3d::Zero();    ///< f_des in {CoG} (equation:des_f) [N]
  Eigen::Vector3d torque_body_nm = Eigen::Vector3d::Zero();  ///< τ_des in {CoG} [N·m]
  Eigen::Vector3d attitude_error_rad = Eigen::Vector3d::Zero();  ///< e_α
  int clipped_rotors = 0;                                        ///< rotors of the slice outside [0, λ_max]
  double max_clip_n = 0.0;                                       ///< largest |λ_i − sat(λ_i)| in the slice [N]
  double total_clip_n = 0.0;                                     ///< Σ |λ_i − sat(λ_i)| over the slice [N]
};

/// PID position and attitude control with pseudo-inverse allocation:
///   f_des = m R_WBᵀ (Kp e_r + Ki∫e_r + Kd ė_r)                       (equation:des_f)
///   τ_des = I (Kp e_α + Ki∫e_α + Kd ė_α) + ω × I ω,  ė_α = −ω        (attitude control)
///   λ = Q⁺ (f_des; τ_des), then each rotor clipped to [0, λ_max]     (equation:Qinv)
/// Q⁺ is computed once (SVD, see AllocationScaling); update() does not allocate. Body rates stand in
/// for Euler-angle rates in ė_α. Saturation is elementwise and reported, the wrench is not
/// re-optimised (the controller is distributed, so no copy could know the other's clipping).
class FullyActuatedController {
 public:
  /// @throws std::invalid_argument for an invalid model (m, λ_max ≤ 0, non-SPD inertia, no rotors,
  /// more than kMaxRotors, non-finite entries), gains (3 axes each; see VectorPid), a negative
  /// tolerance, a slice outside the rotors, period_s ≤ 0, or a Q whose rank after the tolerance is
  /// below 6 (the body would not be fully actuated).
  FullyActuatedController(const FullyActuatedModel& model, const FullyActuatedGains& gains, double period_s,
                          RotorSlice slice = {});

  /// One control cycle. @throws std::invalid_argument for a non-finite estimate or target.
  FullyActuatedOutput update(const EstimatedState& estimate, const FullyActuatedTarget& target);

  /// Zeroes every integral and the PID memory.
  void reset();
  /// The integral terms in exchange units (see integral_carry_over.hpp).
  [[nodiscard]] ControllerIntegrals export_integrals() const;
  /// Sets the position integral term and the attitude integral term (I⁻¹ × the torque).
  void import_integrals(const ControllerIntegrals& integrals);

  /// The full allocation inverse (n × 6) mapping (f [N]; τ [N·m]) to all n thrusts, whichever
  /// scaling was used to compute it.
  [[nodiscard]] const AllocationInverse& allocation_inverse() const { return allocation_inverse_; }
  /// Singular values and rank of the matrix that was inverted.
  [[nodiscard]] const PseudoInverse& pseudo_inverse_details() const { return pinv_; }
  [[nodiscard]] const VectorPid& position_pid() const { return position_pid_; }
  [[nodiscard]] const VectorPid& attitude_pid() const { return attitude_pid_; }
  [[nodiscard]] int first_rotor() const { return first_; }
  [[nodiscard]] int rotor_count() const { return count_; }
  [[nodiscard]] const FullyActuatedModel& model() const { return model_; }

 private:
  FullyActuatedModel model_;
  VectorPid position_pid_;
  VectorPid attitude_pid_;
  PseudoInverse pinv_;
  AllocationInverse allocation_inverse_;
  int first_ = 0;
  int count_ = 0;
};

}  // namespace trady
