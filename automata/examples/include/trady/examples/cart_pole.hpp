#pragma once
// Cart-pole: an energy-based swing-up ("swing_up") hands over to an LQR ("balance") near the
// upright ("capture") and takes back over when the pole falls ("fall"); an input "push" strikes
// the cart with a horizontal impulse. docs/cart_pole.md derives the model and the figures.

#include <Eigen/Core>
#include <numbers>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/model.hpp"
#include "trady/automata/simulation_options.hpp"
#include "trady/automata/state_layout.hpp"

namespace trady::examples {

/// The cart (mass M) moves on a frictionless track; the pole is a uniform rod of mass m hinged
/// on the cart, its centre of mass at distance l from the pivot (rod length 2l, inertia m l²/3
/// about its centre of mass, (4/3) m l² about the pivot). θ = 0 is upright, θ > 0 leans to +x.
struct CartPoleParameters {
  double cart_mass_kg = 1.0;             ///< M, declared parameter in [0.5, 2]
  double pole_mass_kg = 0.1;             ///< m, declared parameter in [0.05, 0.5]
  double pole_length_m = 0.5;            ///< l, pivot to the pole's centre of mass; declared parameter in [0.25, 1]
  double gravity_mps2 = 9.81;            ///< g > 0
  double force_limit_n = 50.0;           ///< u_max: |u| ≤ u_max in both locations; declared parameter in [20, 100]
  double theta0_rad = std::numbers::pi;  ///< initial angle (cart at rest at x = 0); declared in [−π, π]

  /// Swing-up: desired cart acceleration a = k_E E s(ω cos θ) − k_x x − k_v v [m/s²] with E the
  /// pole's energy relative to the upright at rest (negative below it) and s a smoothed sgn,
  /// tanh((y + ε/2)/ε) with ε = 0.05 rad/s (s(0) > 0 starts the swing from rest), realised by
  /// collocated feedback linearisation and saturated at u_max.
  double energy_gain = 8.0;          ///< k_E [m/s² per J], > 0
  double centering_stiffness = 1.0;  ///< k_x [1/s²], ≥ 0
  double centering_damping = 1.5;    ///< k_v [1/s], ≥ 0

  /// Balance: u = sat(−K z), z = (x, v, θ, ω), K from the CARE with Q = diag(q) and R = r.
  double lqr_weight_x = 1.0;       ///< [1/m²], > 0
  double lqr_weight_v = 1.0;       ///< [s²/m²], ≥ 0
  double lqr_weight_theta = 10.0;  ///< [1/rad²], ≥ 0
  double lqr_weight_omega = 1.0;   ///< [s²/rad²], ≥ 0
  double lqr_weight_u = 10.0;      ///< r [1/N²], > 0

  double capture_angle_rad = 0.3;   ///< θ_c: capture when |θ| ≤ θ_c (θ wrapped into (−π, π])
  double capture_rate_radps = 1.5;  ///< ω_c: … and |ω| ≤ ω_c
  double fall_angle_rad = 0.5;      ///< θ_fall: fall when |θ| ≥ θ_fall; must exceed θ_c, below π/2
};

/// The state of both locations: x [m], v [m/s], theta [rad], omega [rad/s] (components 0…3).
StateLayout cart_pole_layout();

/// M(θ) = [[M + m, m l cos θ], [m l cos θ, (4/3) m l²]] of q = (x, θ) [kg, kg m, kg m²].
/// @throws std::invalid_argument for parameters check rejects (as every function below).
Eigen::Matrix2d cart_pole_mass_matrix(const CartPoleParameters& parameters, double theta_rad);
/// The velocity jump (Δv [m/s], Δω [rad/s]) = M(θ)⁻¹ (J, 0)ᵀ of an impulse J [N s] on the cart.
Eigen::Vector2d cart_pole_push_velocity_change(const CartPoleParameters& parameters, double theta_rad,
                                               double impulse_ns);
/// The pole's energy relative to the upright at rest, E = ½ (4/3) m l² ω² + m g l (cos θ − 1) [J].
double cart_pole_pole_energy(const CartPoleParameters& parameters, double theta_rad, double omega_radps);
/// The cart force [N] of the swing-up controller at state (x, v, θ, ω), saturated at u_max.
double cart_pole_swing_up_force(const CartPoleParameters& parameters, const Eigen::Vector4d& state);
/// The state derivative (v, ẍ, ω, θ̈) of the nonlinear model under the cart force u [N].
Eigen::Vector4d cart_pole_derivative(const CartPoleParameters& parameters, const Eigen::Vector4d& state,
                                     double force_n);

/// The linearisation ż = A z + B u at the upright (z = 0, u = 0) and the LQR designed on it.
struct CartPoleLqr {
  Eigen::Matrix4d a;
  Eigen::Vector4d b;
  Eigen::Matrix4d q;
  double r = 0.0;
  Eigen::Matrix4d p;               ///< the stabilising CARE solution
  Eigen::RowVector4d k;            ///< u = −K z [N/m, N s/m, N/rad, N s/rad]
  double relative_residual = 0.0;  ///< as solve_care reports it
};
CartPoleLqr cart_pole_lqr(const CartPoleParameters& parameters);
/// cart_pole_lqr(parameters).k.
Eigen::RowVector4d cart_pole_lqr_gain(const CartPoleParameters& parameters);

/// The linearised closed loop ż = (A − BK) z after an impulse J on the balanced cart at the upright:
/// z(0⁺) = b_J J with b_J = (0, Δv/J, 0, Δω/J) = B (the jump M(0)⁻¹(J, 0)ᵀ is B J), so
/// θ(t) = J e_θᵀ exp(A_cl t) B and u(t) = −J K exp(A_cl t) B.
struct CartPoleImpulseAnalysis {
  double peak_angle_per_impulse = 0.0;        ///< g_θ = max_t |e_θᵀ exp(A_cl t) B| [rad per N s]
  double peak_angle_time_s = 0.0;             ///< where that maximum is
  double capture_impulse_ns = 0.0;            ///< J* = θ_fall / g_θ [N s]
  double peak_force_per_impulse = 0.0;        ///< g_u = max_t |K exp(A_cl t) B| [N per N s]
  double peak_force_time_s = 0.0;             ///< where that maximum is (0: the jump of u at the push)
  double saturation_impulse_ns = 0.0;         ///< J_sat = u_max / g_u [N s]: |u| first reaches u_max
  bool saturates_at_capture_impulse = false;  ///< J_sat < J*
};
CartPoleImpulseAnalysis cart_pole_impulse_analysis(const CartPoleParameters& parameters);
/// cart_pole_impulse_analysis(parameters).capture_impulse_ns.
double cart_pole_capture_impulse(const CartPoleParameters& parameters);

/// Locations "swing_up" and "balance" with the layout above; edges "capture" (swing_up → balance,
/// guard θ_c − |wrap(θ)| ≥ 0 ∧ ω_c − |ω| ≥ 0, reset θ' = wrap(θ) into (−π, π]) and "fall"
/// (balance → swing_up, guard |θ| − θ_fall ≥ 0); input "push" (impulse_ns [N s] in [−20, 20]);
/// parameters theta0_rad, cart_mass_kg, pole_mass_kg, pole_length_m, force_limit_n. Starts at
/// (0, 0, θ0, 0) in "balance" when that state lies in the capture region, else in "swing_up".
/// The parameters for values in the order the automaton declares them (theta0_rad, cart_mass_kg,
/// pole_mass_kg, pole_length_m, force_limit_n; none: the defaults).
CartPoleParameters cart_pole_parameters(const ParameterValues& values);

HybridAutomaton make_cart_pole(const CartPoleParameters& parameters = {});

/// Dormand–Prince at rtol 1e-9, atol 1e-11, 20 s (the default run captures at 5.50 s and has
/// settled by then), output every 0.01 s.
SimulationOptions cart_pole_options(const CartPoleParameters& parameters = {});

}  // namespace trady::examples
