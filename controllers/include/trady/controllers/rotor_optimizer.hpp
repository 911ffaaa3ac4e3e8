#pragma once
// The rotor-configuration design problem of the paper (equation:prob_state): choose the unit's four
// rotor directions so that the docked pair has the largest guaranteed force and torque, while one unit
// alone can still hover with equal thrusts in a frame {C} tilted by the designed angle.
//
// What we decided where the paper is silent (docs/results.md, "Rotor configuration", has the numbers):
// - Decision variables: the unit's spherical angles (α_i, β_i), i = 1…4, u(α, β) as in
//   rotor_direction(); bounds α ∈ [0, π/2], β ∈ [−π, π]. Rotor positions and spins are fixed (those of
//   RotorConfiguration::trady_unit()); the assembled body reuses the unit's directions
//   (equation:constraint_1) through assemble(): the male unit yawed by −π, kTradyDockedDistance_m
//   ahead.
// - Objective S = w1 f_min,assem + w2 τ_min,assem (equation:ob_func); the paper does not give the
//   weights, we take w1 = 1 /N and w2 = 1 /(N m).
// - ∗1, ∗2 (f_min > 0, τ_min > 0) are required of both the unit and the assembled body, as
//   "≥ minimum_margin".
// - λ_s: constraints ∗3 and ∗4 leave the scalar λ_s free, so we set λ_s = m g / ‖Q_tran 1‖ (as
//   static_hover() does with StaticThrustMethod::kUniform). ∗3 then holds by construction, ∗4 becomes
//   Q_rot 1 = 0 up to the scale λ_s, and ∗5 becomes a condition on the direction of F_z = λ_s Q_tran 1.
// - ∗5: R_C is only defined up to a turn about the z-axis of {C}; we compare the direction of F_z
//   with the one R_C,des maps to ẑ. We read the target tilt as the one that makes the level airframe
//   accelerate along +x with ^des a: F_z ∝ (sin θ, 0, cos θ), θ = atan(^des a / g), i.e.
//   R_C,des = R_y(−θ). (Taken literally, the paper's γ = −atan(a/g) inserted in its R_y(−γ) tilts F_z
//   towards −x; the published angles tilt it towards +x, by 0.041 rad.) A negative ^des a gives −x.
// - Counter torque: the paper drops it in its analysis but lists its coefficient among the
//   optimisation parameters, so by default τ_min in S and Q_rot in ∗4 include it (configurable).
// - Force offset: the paper takes gravity along −z of {CoG} (roll and pitch near zero), so f_min is
//   measured around (0, 0, m g) for both bodies.

#include <array>
#include <numbers>
#include <string>

#include <Eigen/Core>

#include "trady/controllers/feasible_wrench.hpp"
#include "trady/dynamics/assembly.hpp"
#include "trady/dynamics/body_properties.hpp"
#include "trady/dynamics/constants.hpp"
#include "trady/dynamics/rotor_configuration.hpp"

namespace trady {

/// The unit's spherical rotor angles (α_i, β_i) [rad], i = 1…4 (table:op_result layout).
using RotorAngles = std::array<Eigen::Vector2d, 4>;

/// The angles published in table:op_result: [0.45, 0.73], [0.52, −2.1], [0.52, 2.1], [0.45, −0.73].
RotorAngles published_rotor_angles();

/// The paper's reported optimum values (table:op_result, rounded to two significant digits).
struct PublishedGuaranteedWrenches {
  static constexpr double kUnitForce_n = 3.1;
  static constexpr double kUnitTorque_nm = 0.64;
  static constexpr double kAssembledForce_n = 7.5;
  static constexpr double kAssembledTorque_nm = 2.8;
};

/// Parameters of equation:prob_state; the defaults are table:op_param and the choices in the file
/// comment.
struct RotorDesignProblem {
  BodyProperties unit_body = trady_unit_body();  ///< one unit's mass properties (1.1 kg)
  /// Rotor hubs in the unit's body frame [m] (numbering of RotorConfiguration::trady_unit()).
  std::array<Eigen::Vector3d, 4> rotor_positions_m = {Eigen::Vector3d(kTradyRotorArm_m, kTradyRotorArm_m, 0.0),
                                                      Eigen::Vector3d(-kTradyRotorArm_m, kTradyRotorArm_m, 0.0),
                                                      Eigen::Vector3d(-kTradyRotorArm_m, -kTradyRotorArm_m, 0.0),
                                                      Eigen::Vector3d(kTradyRotorArm_m, -kTradyRotorArm_m, 0.0)};
  std::array<int, 4> spins = {-1, 1, -1, 1};                               ///< s_i ∈ {±1}
  double max_thrust_n = kTradyMaxThrust_n;                                 ///< λ_max [N]
  double counter_torque_coefficient_m = kTradyCounterTorqueCoefficient_m;  ///< σ [m]
  double docked_distance_m = kTradyDockedDistance_m;                       ///< between the units' CoGs [m]
  double desired_acceleration_mps2 = 1.0;                                  ///< ^des a along +x [m/s²] (∗5)
  double gravity_mps2 = kGravity_mps2;                                     ///< g [m/s²]
  double force_weight_per_n = 1.0;                                         ///< w1 [1/N]
  double torque_weight_per_nm = 1.0;                                       ///< w2 [1/(N m)]
  /// Which Q_rot enters τ_min of S and the hover torque of ∗4.
  CounterTorque counter_torque = CounterTorque::kInclude;
  double minimum_margin = 1e-6;             ///< ∗1, ∗2: f_min, τ_min ≥ this [N], [N m]
  double hover_torque_tolerance_nm = 1e-3;  ///< ∗4: |λ_s (Q_rot 1)_k| ≤ this, k = x, y, z [N m]
  double hover_direction_tolerance = 1e-3;  ///< ∗5: |(F̂_z − F̂_des)_k| ≤ this, k = x, y

  /// @throws std::invalid_argument naming the first field that is out of range (invalid body, λ_max
  ///         ≤ 0, a spin other than ±1, docked distance ≤ 0, g ≤ 0, negative weights or both zero,
  ///         negative tolerances, non-finite values).
  void validate() const;
};

/// Everything the design problem asks of one set of angles.
struct RotorDesignEvaluation {
  RotorAngles angles_rad{};
  double unit_force_n = 0.0;                             ///< f_min,unit [N]
  double unit_torque_nm = 0.0;                           ///< τ_min,unit without counter torque [N m]
  double unit_torque_with_counter_torque_nm = 0.0;       ///< τ_min,unit with it [N m]
  double assembled_force_n = 0.0;                        ///< f_min,assem [N]
  double assembled_torque_nm = 0.0;                      ///< τ_min,assem without counter torque [N m]
  double assembled_torque_with_counter_torque_nm = 0.0;  ///< τ_min,assem with it [N m]
  /// f_min,unit measured around the unit's actual hover force F_z instead of (0, 0, m g) [N]
  /// (for comparison only; not used in S).
  double unit_force_about_hover_force_n = 0.0;
  double score = 0.0;  ///< S = w1 f_min,assem + w2 τ_min,assem (τ per problem.counter_torque)

  double static_thrust_n = 0.0;                                        ///< λ_s [N] per rotor
  double hover_force_residual_n = 0.0;                                 ///< ∗3: ‖λ_s Q_tran 1‖ − m g [N]
  Eigen::Vector3d hover_torque_residual_nm = Eigen::Vector3d::Zero();  ///< ∗4: λ_s Q_rot 1 [N m]
  Eigen::Vector3d hover_direction = Eigen::Vector3d::UnitZ();          ///< F̂_z = F_z/‖F_z‖ in {CoG}
  Eigen::Vector3d desired_hover_direction = Eigen::Vector3d::UnitZ();  ///< R_C,desᵀ ẑ
  double hover_direction_error_rad = 0.0;  ///< ∗5: angle between F̂_z and R_C,desᵀ ẑ [rad]
  double hover_tilt_about_y_rad = 0.0;     ///< F_z's lean towards +x [rad] (design target θ)
  double desired_tilt_about_y_rad = 0.0;   ///< θ = atan(^des a / g) [rad]

  /// Sum of the amounts by which ∗1, ∗2, ∗4, ∗5 miss their bounds and tolerances (0 when feasible).
  double constraint_violation = 0.0;
  /// constraint_violation == 0.
  [[nodiscard]] bool feasible() const { return constraint_violation == 0.0; }
};

/// Evaluates f_min, τ_min (unit and assembled, with and without counter torque), S and the residuals
/// of ∗3–∗5 for the given angles.
/// @throws std::invalid_argument from RotorDesignProblem::validate(), for non-finite angles, or when the
///         rotors give no upward force (all α = π/2).
RotorDesignEvaluation evaluate_rotor_design(const RotorDesignProblem& problem, const RotorAngles& angles_rad);

/// The unit (rotors about its CoG) and the assembled body built from `angles_rad`, as
/// evaluate_rotor_design() sees them. @throws like evaluate_rotor_design().
UnitModel rotor_design_unit(const RotorDesignProblem& problem, const RotorAngles& angles_rad);

/// Settings of the ISRES run.
struct RotorOptimizerOptions {
  unsigned seed = 1;            ///< nlopt::srand(seed) before the run: equal seeds give equal runs
  int max_evaluations = 20000;  ///< objective evaluations (> 0)
  int population = 0;           ///< ISRES population; 0 = NLopt's default 20 (n + 1) = 180
  double max_time_s = 0.0;      ///< wall-clock limit [s]; 0 = none (a limit makes runs irreproducible)
  /// Starting point (one member of ISRES's first population); the default is the middle of the bounds,
  /// α = π/4, β = 0, which favours no design.
  RotorAngles initial_angles_rad = {
      Eigen::Vector2d(std::numbers::pi / 4.0, 0.0), Eigen::Vector2d(std::numbers::pi / 4.0, 0.0),
      Eigen::Vector2d(std::numbers::pi / 4.0, 0.0), Eigen::Vector2d(std::numbers::pi / 4.0, 0.0)};
};

/// Result of optimize_rotor_design().
struct RotorOptimizationResult {
  /// The best point evaluated: the feasible one of largest S, or, if none was feasible, the one of
  /// smallest constraint violation (tracked by us, independently of NLopt's ranking).
  RotorDesignEvaluation best;
  bool found_feasible = false;
  int evaluations = 0;       ///< objective evaluations NLopt made
  double wall_time_s = 0.0;  ///< of the NLopt run [s]
  std::string nlopt_status;  ///< e.g. "MAXEVAL_REACHED"
};

/// Maximises S subject to ∗1–∗5 with NLopt's ISRES (nlopt::GN_ISRES): ∗1, ∗2 as inequality
/// constraints, ∗4 (three components) and ∗5 (x and y components of F̂_z − F̂_des) as equality
/// constraints with the problem's tolerances. Not thread-safe: nlopt::srand() seeds a global stream.
/// @throws std::invalid_argument for an invalid problem or options (max_evaluations ≤ 0, population
///         < 0, max_time_s < 0, initial angles outside the bounds or not finite).
RotorOptimizationResult optimize_rotor_design(const RotorDesignProblem& problem,
                                              const RotorOptimizerOptions& options = {});

}  // namespace trady
