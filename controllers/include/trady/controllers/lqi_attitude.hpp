#pragma once
// LQI attitude control of an under-actuated tilted-rotor unit
// (equation:state_func, equation:cost_func, equation:weight).

#include <Eigen/Core>

#include "trady/controllers/riccati.hpp"

namespace trady {

/// Number of LQI states and of a unit's rotors.
inline constexpr int kLqiStates = 9;
inline constexpr int kUnitRotors = 4;

/// x = [e_roll, ė_roll, e_pitch, ė_pitch, e_yaw, ė_yaw, ∫e_roll, ∫e_pitch, ∫e_yaw] with e = α_des − α
/// of the {C} frame ([rad], [rad/s], [rad·s]); the paper's e_x, e_y, e_z in the makers' order.
using LqiState = Eigen::Matrix<double, kLqiStates, 1>;
using LqiGain = Eigen::Matrix<double, kUnitRotors, kLqiStates>;
using UnitAllocation = Eigen::Matrix<double, 3, kUnitRotors>;
using UnitThrusts = Eigen::Matrix<double, kUnitRotors, 1>;

/// Weights of the cost J = ∫ xᵀMx + λᵀNλ dt (equation:cost_func) with M diagonal and
/// N = W1 + Q'_tranᵀ W2 Q'_tran (equation:weight). Defaults: the makers' values (FACTS).
struct LqiWeights {
  Eigen::Vector3d angle{300.0, 300.0, 250.0};  ///< M on e (roll, pitch, yaw) [1/rad²]
  Eigen::Vector3d rate{1.0, 1.0, 50.0};        ///< M on ė [s²/rad²]
  Eigen::Vector3d integral{2.0, 2.0, 0.5};     ///< M on ∫e [1/(rad·s)²]
  double input = 1.0;                          ///< W1 = input·I [1/N²], > 0
  /// W2 = diag(force) on the force Q'_tran λ produced by the rotational thrusts [1/N²], ≥ 0.
  /// z is weighted like x and y (as the makers' code weights all three rows): the collective force
  /// is commanded separately by λ_z (equation:lambda_z), so the attitude loop should change it as
  /// little as it changes the horizontal force. Set z to 0 for the paper's literal "horizontal" term.
  /// The paper's N uses Q'_tran in newtons; the makers scale it by 1/m first (weight/m² here).
  Eigen::Vector3d force{100.0, 100.0, 100.0};
};

/// The LQI design for one unit: the linear error model, the weights and the optimal gain.
///
/// Plant: α̈ = I_C⁻¹ Q'_rot λ about hover, so with e = α_des − α (desired angles held constant):
///   ẋ = A x − B λ,   B = ᵗ[0 B1 0 B2 0 B3 0 0 0], [B1 B2 B3] = ᵗ(I_C⁻¹ Q'_rot)   (equation:state_func)
/// The paper writes +Bλ; because the CARE is unchanged by B → −B, the gain K = R⁻¹BᵀP enters as
/// λ_rot = +K x exactly as in the paper, and the closed loop is ẋ = (A − BK) x.
/// The gyroscopic term of equation:state_func is cancelled by feed-forward (rotational_thrust()).
class LqiAttitude {
 public:
  /// @param inertia_c_kgm2 I_C, the unit's inertia about its CoG in {C} [kg m²] (SPD)
  /// @param q_tran_c Q'_tran (3×4) and @param q_rot_c Q'_rot (3×4) in {C} [N/N], [N·m/N]
  /// @throws std::invalid_argument for a non-SPD inertia, non-finite entries, negative weights or
  /// input weight ≤ 0, or a Q'_rot of rank < 3 (the attitude would be uncontrollable).
  /// @throws std::runtime_error if the Riccati equation has no stabilising solution.
  LqiAttitude(const Eigen::Matrix3d& inertia_c_kgm2, const UnitAllocation& q_tran_c, const UnitAllocation& q_rot_c,
              const LqiWeights& weights = {}, const CareOptions& riccati_options = {});

  /// A of the error model (the same for every unit): ė rows are zero, d/dt ∫e = e.
  [[nodiscard]] static Eigen::Matrix<double, kLqiStates, kLqiStates> state_matrix();
  /// B as the paper defines it (see the class comment for the sign).
  [[nodiscard]] const Eigen::Matrix<double, kLqiStates, kUnitRotors>& input_matrix() const { return b_; }
  /// M (9×9, diagonal) and N (4×4) of equation:cost_func.
  [[nodiscard]] const Eigen::Matrix<double, kLqiStates, kLqiStates>& state_weight() const { return m_; }
  [[nodiscard]] const Eigen::Matrix4d& input_weight() const { return n_; }
  /// K (4×9): λ_rot = K x.
  [[nodiscard]] const LqiGain& gain() const { return k_; }
  /// The columns of K acting on ∫e (4×3).
  [[nodiscard]] Eigen::Matrix<double, kUnitRotors, 3> integral_gain() const { return k_.rightCols<3>(); }
  /// The Riccati solution (P, relative residual, Newton iterations).
  [[nodiscard]] const CareSolution& riccati() const { return care_; }
  /// A − BK of the linear closed loop.
  [[nodiscard]] Eigen::Matrix<double, kLqiStates, kLqiStates> closed_loop_matrix() const;
  /// −max Re λ(A − BK) [1/s]: > 0 when the linear closed loop is stable.
  [[nodiscard]] double stability_margin() const;

  /// K x [N].
  [[nodiscard]] UnitThrusts feedback(const LqiState& x) const { return k_ * x; }
  /// Q'_rot⁺ (ω × I_C ω) [N]: thrusts whose torque cancels the gyroscopic term, ω in {C} [rad/s].
  [[nodiscard]] UnitThrusts gyroscopic_compensation(const Eigen::Vector3d& body_rate_c_radps) const;
  /// λ_rot = K x + Q'_rot⁺ (ω × I_C ω) [N] (the paper's λ^des_rot).
  [[nodiscard]] UnitThrusts rotational_thrust(const LqiState& x, const Eigen::Vector3d& body_rate_c_radps) const {
    return feedback(x) + gyroscopic_compensation(body_rate_c_radps);
  }

  [[nodiscard]] const Eigen::Matrix3d& inertia_c() const { return inertia_c_; }
  [[nodiscard]] const UnitAllocation& q_rot_c() const { return q_rot_c_; }
  [[nodiscard]] const UnitAllocation& q_tran_c() const { return q_tran_c_; }

 private:
  Eigen::Matrix3d inertia_c_;
  UnitAllocation q_tran_c_, q_rot_c_;
  Eigen::Matrix<double, kUnitRotors, 3> q_rot_c_pinv_;
  Eigen::Matrix<double, kLqiStates, kUnitRotors> b_;
  Eigen::Matrix<double, kLqiStates, kLqiStates> m_;
  Eigen::Matrix4d n_;
  LqiGain k_;
  CareSolution care_;
};

}  // namespace trady
