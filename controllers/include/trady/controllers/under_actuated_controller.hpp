#pragma once
// Flight control of one tilted-rotor unit in the unitary state (sec. Under-actuated Flight Control).

#include <Eigen/Core>

#include "trady/controllers/flight_state.hpp"
#include "trady/controllers/integral_carry_over.hpp"
#include "trady/controllers/lqi_attitude.hpp"
#include "trady/controllers/pid.hpp"

namespace trady {

/// The unit as the controller models it. Frames: {CoG} is the unit's body frame; {C} is the tilted
/// frame whose z axis carries the static hover force (equation:define_rc); R_C maps {CoG} vectors
/// into {C}, so the {C} attitude is R_WC = R_WB R_Cᵀ, ω_C = R_C ω and I_C = R_C I R_Cᵀ.
struct UnderActuatedModel {
  double mass_kg = 0.0;                                      ///< m > 0
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();    ///< about the CoG, in {CoG} (SPD)
  UnitAllocation q_tran_c = UnitAllocation::Zero();          ///< Q'_tran = R_C Q_tran (equation:final1)
  UnitAllocation q_rot_c = UnitAllocation::Zero();           ///< Q'_rot = R_C Q_rot (equation:final2)
  UnitThrusts static_thrust_n = UnitThrusts::Zero();         ///< λ_s with ‖Q_tran λ_s‖ = mg [N]
  Eigen::Matrix3d rotation_c = Eigen::Matrix3d::Identity();  ///< R_C
  double max_thrust_n = 0.0;                                 ///< λ_max > 0 [N]
  double gravity_mps2 = 9.81;                                ///< g > 0 (only in equation:lambda_z)
};

/// How the unit turns the collective force f_z into the collective thrusts λ_z along λ_s.
enum class UnitZAllocation {
  /// λ_z = f_z/(m g) · λ_s (equation:lambda_z): at f_z = m g the rotors give λ_s, whose vertical
  /// component carries m g, so the z integral term settles at g.
  kEquation,
  /// λ_z = f_z/Σλ_s · λ_s: the sum of the thrust magnitudes equals f_z, the rotors' tilt ignored
  /// (the makers' unit code before the fix that introduced equation:lambda_z). Hovering then needs
  /// f_z = Σλ_s = m g/η, η = m g/Σλ_s the vertical efficiency, so the z integral term settles at g/η.
  kAsFlown,
};

/// The scenario names: "equation", "as_flown".
[[nodiscard]] const char* to_string(UnitZAllocation allocation);

/// Gains and limits. The position PID acts on e_r = r_des − r in {W} and outputs an acceleration
/// [m/s²]; there is no gravity feed-forward: its z integral term must reach g (equation:des_f).
struct UnderActuatedGains {
  PidGains position = default_position_gains();
  LqiWeights attitude{};
  /// |target roll|, |target pitch| ≤ this [rad] (the paper gives no limit), in (0, π/2).
  double max_target_tilt_rad = 0.5;
  /// |∫e| bound per attitude axis [rad·s], > 0.
  Eigen::Vector3d attitude_integral_limit_rad_s{0.5, 0.5, 0.5};
  CareOptions riccati{};
  /// Period of update_attitude() [s]; 0 = the position period. The makers run the position loop at
  /// 40 Hz on the onboard computer and the attitude loop at 1 kHz on the flight controller.
  double attitude_period_s = 0.0;
  UnitZAllocation z_allocation = UnitZAllocation::kEquation;

  /// kp = (3, 3, 4) s⁻², ki = (1, 1, 2) s⁻³, kd = (2.5, 2.5, 3) s⁻¹, |Ki∫e| ≤ (2, 2, 2g) m/s²: closed-loop
  /// poles of s³ + kd s² + kp s + ki at −0.5, −1 ± i (x, y) and −1, −1 ± i (z)
  /// (our choice: the makers' position gains are not published in FACTS).
  static PidGains default_position_gains();
};

/// Targets from the motion planner.
struct UnderActuatedTarget {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    ///< r_des in {W} [m]
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  ///< ṙ_des in {W} [m/s]
  double yaw_rad = 0.0;                                    ///< yaw of {C} [rad]
  /// The roll and pitch of {C} at which the body counts as level, added to the targets of step 2
  /// [rad]: zero for a unit flying alone. Docked under unit control, a level pair holds each unit's
  /// {C} tilted (the CoG moved), and two units that each level their own {C} fight each other
  /// through the rigid coupling; the planner passes that tilt so both hold one pair attitude.
  Eigen::Vector2d level_roll_pitch_rad = Eigen::Vector2d::Zero();
};

/// What the position loop hands to the attitude loop.
struct UnderActuatedCommand {
  Eigen::Vector3d desired_force_world_n = Eigen::Vector3d::Zero();      ///< f_des = m·PID in {W} [N]
  double collective_force_n = 0.0;                                      ///< f_z = (R_WC b)ᵀ f_des [N]
  UnitThrusts collective_thrusts_n = UnitThrusts::Zero();               ///< λ_z (equation:lambda_z) [N]
  Eigen::Vector3d target_roll_pitch_yaw_rad = Eigen::Vector3d::Zero();  ///< of {C} (equation:theta, equation:phi)
};

/// Everything one control cycle computed.
struct UnderActuatedOutput {
  UnitThrusts thrusts_n = UnitThrusts::Zero();                          ///< λ saturated to [0, λ_max] [N]
  UnitThrusts unclipped_thrusts_n = UnitThrusts::Zero();                ///< λ = λ_z + λ_rot before saturation [N]
  UnitThrusts collective_thrusts_n = UnitThrusts::Zero();               ///< λ_z (equation:lambda_z) [N]
  UnitThrusts rotational_thrusts_n = UnitThrusts::Zero();               ///< λ_rot = K x + Q'_rot⁺(ω × Iω) [N]
  Eigen::Vector3d desired_force_world_n = Eigen::Vector3d::Zero();      ///< f_des = m·PID in {W} [N]
  double collective_force_n = 0.0;                                      ///< f_z = (R_WC b)ᵀ f_des [N]
  Eigen::Vector3d desired_torque_c_nm = Eigen::Vector3d::Zero();        ///< Q'_rot λ_rot in {C} [N·m]
  Eigen::Vector3d target_roll_pitch_yaw_rad = Eigen::Vector3d::Zero();  ///< of {C} (equation:theta, equation:phi)
  LqiState attitude_state = LqiState::Zero();                           ///< x of equation:state_func
  int clipped_rotors = 0;                                               ///< rotors outside [0, λ_max]
  double max_clip_n = 0.0;                                              ///< largest |λ − sat(λ)| [N]
  double total_clip_n = 0.0;                                            ///< Σ |λ − sat(λ)| [N]
};

/// Position PID → desired force → target roll and pitch, collective thrust λ_z along λ_s, and the
/// LQI attitude loop; λ = λ_z + λ_rot, saturated. One instance per unit; update() once per cycle.
///
/// Per cycle, with R_WC the {C} attitude and ψ its current yaw:
///  1. f_des = m (Kp e_r + Ki∫e_r + Kd ė_r) in {W} (equation:des_f; ė_r = ṙ_des − ṙ).
///  2. f_h = R_z(ψ)ᵀ f_des; roll_des = atan2(−f_h,y, √(f_h,x² + f_h,z²)) (equation:theta) and
///     pitch_des = atan2(f_h,x, f_h,z) (equation:phi; the paper's squares inside that atan2 read as a
///     typesetting slip, since the angle must change sign with f_x), both clamped to
///     ±max_target_tilt_rad. The paper writes f_des in the body frame; using the yaw-only heading
///     frame (as in Lee et al. 2010, which the paper follows) keeps the targets absolute angles.
///     The target's level_roll_pitch_rad is added after the clamp.
///  3. f_z = (R_WC b)ᵀ f_des with b = (0, 0, 1); λ_z = f_z/(mg) λ_s (equation:lambda_z), or
///     f_z/Σλ_s λ_s with UnitZAllocation::kAsFlown.
///  4. x from e = α_des − α of {C} (yaw wrapped), ė = −ω_C (desired rates zero; body rates stand in
///     for Euler-angle rates, as in the linearisation), ∫e += e T (clamped); λ_rot = K x + Q'_rot⁺(ω_C × I_C ω_C).
///  5. λ = λ_z + λ_rot, clipped to [0, λ_max].
/// Allocation-free after construction.
class UnderActuatedController {
 public:
  /// @throws std::invalid_argument for an invalid model (m, g, λ_max ≤ 0, non-SPD inertia, R_C not
  /// a rotation, non-finite entries), gains (see VectorPid, LqiAttitude; 3 position axes), tilt
  /// limit outside (0, π/2), a non-positive integral limit, period_s ≤ 0 or attitude_period_s < 0.
  /// @throws std::runtime_error if the LQI Riccati equation has no stabilising solution.
  UnderActuatedController(const UnderActuatedModel& model, const UnderActuatedGains& gains, double period_s);

  /// One control cycle of both loops at period_s (steps 1–5).
  /// @throws std::invalid_argument for a non-finite estimate or target.
  UnderActuatedOutput update(const EstimatedState& estimate, const UnderActuatedTarget& target);
  /// The position loop alone (steps 1–3) at period_s; its command is kept for update_attitude().
  /// @throws std::invalid_argument for a non-finite estimate or target.
  UnderActuatedCommand update_position(const EstimatedState& estimate, const UnderActuatedTarget& target);
  /// The attitude loop alone (steps 4–5) at attitude_period_s, with the last position command (a
  /// zero command before the first update_position()). @throws std::invalid_argument for a non-finite estimate.
  UnderActuatedOutput update_attitude(const EstimatedState& estimate);

  /// Zeroes every integral and the PID memory.
  void reset();

  /// s in λ_z = s f_z λ_s [1/N]: 1/(m g) (kEquation) or 1/Σλ_s (kAsFlown).
  [[nodiscard]] double collective_gain() const;

  /// The integral terms in exchange units (see integral_carry_over.hpp).
  [[nodiscard]] ControllerIntegrals export_integrals() const;
  /// Sets the position integral term and the attitude integral so that they command the given
  /// acceleration and torque (the latter by least squares through Q'_rot K_I).
  void import_integrals(const ControllerIntegrals& integrals);

  /// Ki∫e_r of the position PID in {W} [m/s²].
  [[nodiscard]] Eigen::Vector3d position_integral_term() const { return position_pid_.integral_term(); }
  void set_position_integral_term(const Eigen::Vector3d& term_mps2) { position_pid_.set_integral_term(term_mps2); }
  /// ∫e of the attitude loop (roll, pitch, yaw) [rad·s].
  [[nodiscard]] const Eigen::Vector3d& attitude_integral() const { return attitude_integral_; }
  void set_attitude_integral(const Eigen::Vector3d& integral_rad_s);

  [[nodiscard]] const LqiAttitude& lqi() const { return lqi_; }
  [[nodiscard]] const UnderActuatedModel& model() const { return model_; }
  [[nodiscard]] double period_s() const { return position_pid_.period_s(); }
  [[nodiscard]] double attitude_period_s() const { return attitude_period_s_; }

 private:
  UnderActuatedOutput attitude_stage(const EstimatedState& estimate, double step_s);

  UnderActuatedModel model_;
  UnderActuatedGains gains_;
  VectorPid position_pid_;
  LqiAttitude lqi_;
  Eigen::Vector3d attitude_integral_ = Eigen::Vector3d::Zero();
  UnderActuatedCommand command_;
  double attitude_period_s_;
};

}  // namespace trady
