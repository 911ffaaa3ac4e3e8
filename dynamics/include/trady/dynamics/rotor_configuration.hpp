#pragma once
// Rotor geometry of a multirotor and its allocation matrix Q = [Q_tran; Q_rot]
// (equation:allocation … equation:defin_v).
//
// Frames: every vector is expressed in the body's {CoG} frame (origin at the centre of mass,
// z along the airframe normal, "up" when the airframe is level). Thrust of rotor i acts along u_i.
//
// Angle convention (spherical angles of table:op_result, fig. unit_config(B)):
//   u(α, β) = (sin α cos β, sin α sin β, cos α),
// α is the polar angle from +z (0 = a plain upright rotor) and β the azimuth about +z from +x.
// The TRADY unit numbers its rotors counter-clockwise seen from above, starting at front-left:
//   rotor 1 at (+0.12, +0.12), rotor 2 at (−0.12, +0.12), rotor 3 at (−0.12, −0.12),
//   rotor 4 at (+0.12, −0.12) [m], with spins s = (−1, +1, −1, +1).
// Why this one: with the paper's rounded angles, every corner assignment that balances roll and yaw
// leaves the same pitch residual Q_rot·1 = (0, −0.0078, 0) N·m per N (equation:constraint_3, without
// the counter torque, as in the paper's analysis), because the two rotors at +x are more upright
// (α = 0.45) than the two at −x (α = 0.52). Among those, this numbering is the one whose published
// guaranteed torques are reproduced best (τ_min,unit 0.49 N·m and τ_min,assem ≈ 2.5 N·m against the
// published 0.64 and 2.8; the other balanced numbering gives 0.12 and ≈ 2.0), and with these spins
// the counter torque changes the residual least (0.0080 N·m per N). Q_tran·1 then leans towards +x
// by 0.041 rad about y (the paper's design target for constraint ∗5 is atan(1/9.81) ≈ 0.10 rad; no
// rounding of the published angles reaches it). The numbers are checked in
// tests/dynamics/rotor_configuration_test.cpp.
//
// Spin and counter torque: s_i = +1 when the propeller's angular velocity points along +u_i
// (counter-clockwise seen from above for an upright rotor). Rotor i then adds the reaction torque
// σ s_i λ_i u_i with the counter-torque coefficient σ [m] (−0.011 m for TRADY, table:op_param), so a
// counter-clockwise rotor twists the body clockwise — the term σ f of equation:torque.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace trady {

/// Whether the rotational allocation includes the rotors' counter torque σ s_i u_i.
/// The paper drops it in its analysis (below equation:defin_v); a simulation should include it.
enum class CounterTorque {
  kOmit,     ///< v_i = p_i × u_i (equation:defin_v), the paper's Q
  kInclude,  ///< v_i = p_i × u_i + σ s_i u_i (equation:torque)
};

/// One rotor: where it sits, where it pushes, which way it spins.
struct Rotor {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< p_i in {CoG} [m]
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< u_i in {CoG}, unit length
  int spin = 1;                                          ///< s_i ∈ {+1, −1} (see file comment)
};

/// Force [N] and torque [N·m] about the CoG, both in {CoG}.
struct Wrench {
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();
};

/// Unit thrust direction u(α, β) = (sin α cos β, sin α sin β, cos α) from the polar angle α [rad]
/// and the azimuth β [rad] (the convention stated at the top of this file).
Eigen::Vector3d rotor_direction(double polar_angle_rad, double azimuth_rad);

/// Spherical angles (α ∈ [0, π], β ∈ (−π, π]) [rad] of a non-zero direction; inverse of
/// rotor_direction. @throws std::invalid_argument for a zero vector.
Eigen::Vector2d rotor_angles(const Eigen::Vector3d& direction);

/// The TRADY unit's published values (table:op_param, table:op_result).
inline constexpr double kTradyRotorArm_m = 0.12;                    ///< |p_x| = |p_y| of every rotor [m]
inline constexpr double kTradyMaxThrust_n = 7.0;                    ///< λ_max per rotor [N]
inline constexpr double kTradyCounterTorqueCoefficient_m = -0.011;  ///< σ [m]

/// Geometry of n rotors with a common counter-torque coefficient σ [m] and thrust range
/// [0, λ_max] [N]. Immutable once built; Q is computed once in the constructor.
class RotorConfiguration {
 public:
  /// @param rotors at least one rotor; directions are normalised here (a direction whose norm is 1
  ///        within 4 ulp is kept bit for bit, so that rebuilding a configuration from another's
  ///        rotors gives the same directions), spins must be ±1.
  /// @param counter_torque_coefficient_m σ [m] (any sign; TRADY: −0.011).
  /// @param max_thrust_n λ_max > 0 [N].
  /// @throws std::invalid_argument for no rotors, a zero or non-finite direction or position,
  ///         a spin other than ±1, or λ_max ≤ 0.
  RotorConfiguration(std::vector<Rotor> rotors, double counter_torque_coefficient_m, double max_thrust_n);

  /// Rotors from positions [m], spherical angles (α_i, β_i) [rad] and spins (all of length n).
  /// @throws std::invalid_argument when the lengths differ, plus the constructor's checks.
  static RotorConfiguration from_angles(const std::vector<Eigen::Vector3d>& positions_m,
                                        const std::vector<Eigen::Vector2d>& angles_rad, const std::vector<int>& spins,
                                        double counter_torque_coefficient_m, double max_thrust_n);

  /// The TRADY unit in its own {CoG} frame: rotors at (±0.12, ±0.12, 0) m with the angles of
  /// table:op_result, λ_max = 7 N, σ = −0.011 m, numbered and spun as in the file comment.
  static RotorConfiguration trady_unit();

  /// Both configurations in one frame: `a` placed by `pose_of_a` (its {CoG} frame expressed in the
  /// target frame), then `b` placed by `pose_of_b`. Rotors keep their order: a's first, then b's.
  /// Spins are unchanged by a proper rotation. The result's positions are relative to the target
  /// frame's origin — put the combined CoG there (see assemble()).
  /// @throws std::invalid_argument if σ or λ_max of a and b differ (by more than 1e-12 relative),
  ///         or a pose is not a proper rigid transform.
  static RotorConfiguration combine(const RotorConfiguration& a, const Eigen::Isometry3d& pose_of_a,
                                    const RotorConfiguration& b, const Eigen::Isometry3d& pose_of_b);

  /// This configuration expressed in another frame: p ← R p + t, u ← R u, for pose = (R, t) of this
  /// frame in the target frame. @throws std::invalid_argument for an improper or non-rigid pose.
  [[nodiscard]] RotorConfiguration transformed(const Eigen::Isometry3d& pose) const;

  [[nodiscard]] int size() const { return static_cast<int>(rotors_.size()); }
  [[nodiscard]] const std::vector<Rotor>& rotors() const { return rotors_; }
  [[nodiscard]] const Rotor& rotor(int index) const { return rotors_.at(static_cast<std::size_t>(index)); }
  /// σ [m].
  [[nodiscard]] double counter_torque_coefficient_m() const { return counter_torque_coefficient_m_; }
  /// λ_max [N].
  [[nodiscard]] double max_thrust_n() const { return max_thrust_n_; }

  /// Q_tran = (u_1 … u_n), 3×n (equation:forceallo).
  [[nodiscard]] Eigen::Matrix<double, 3, Eigen::Dynamic> translational_allocation() const;
  /// Q_rot = (v_1 … v_n), 3×n (equation:torqueallo, equation:defin_v; counter torque per the flag).
  [[nodiscard]] Eigen::Matrix<double, 3, Eigen::Dynamic> rotational_allocation(
      CounterTorque counter_torque = CounterTorque::kOmit) const;
  /// Q = [Q_tran; Q_rot], 6×n, so that (f; τ) = Q λ (equation:allocation).
  [[nodiscard]] const Eigen::Matrix<double, 6, Eigen::Dynamic>& allocation(
      CounterTorque counter_torque = CounterTorque::kOmit) const;

  /// The wrench of thrusts λ [N] (dim n), summed rotor by rotor (equation:force, equation:torque).
  /// Unlike allocation(), it includes the counter torque by default: this is the physical wrench.
  /// Does not allocate; suitable for the simulator's right-hand side. Thrusts are not clipped.
  /// @pre thrusts_n.size() == size() (checked; throws std::invalid_argument otherwise).
  [[nodiscard]] Wrench wrench(const Eigen::Ref<const Eigen::VectorXd>& thrusts_n,
                              CounterTorque counter_torque = CounterTorque::kInclude) const;

  /// True when 0 ≤ λ_i ≤ λ_max for every i (dim n), within `tolerance_n` [N].
  [[nodiscard]] bool is_feasible(const Eigen::Ref<const Eigen::VectorXd>& thrusts_n, double tolerance_n = 0.0) const;

 private:
  std::vector<Rotor> rotors_;
  double counter_torque_coefficient_m_;
  double max_thrust_n_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> allocation_without_counter_torque_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> allocation_with_counter_torque_;
};

}  // namespace trady
