#include "trady/examples/cart_pole.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "trady/automata/builder.hpp"
#include "trady/controllers/riccati.hpp"

namespace trady::examples {
namespace {

constexpr double kPi = std::numbers::pi;

// The declared ranges of the automaton's parameters (make_cart_pole declares them with these).
struct Range {
  double min;
  double max;
};
constexpr Range kCartMassRange{0.5, 2.0};
constexpr Range kPoleMassRange{0.05, 0.5};
constexpr Range kPoleLengthRange{0.25, 1.0};
constexpr Range kForceLimitRange{20.0, 100.0};
constexpr Range kTheta0Range{-kPi, kPi};
constexpr Range kImpulseRange{-20.0, 20.0};

void check(const CartPoleParameters& p) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("cart pole: " + what); };
  auto in_range = [&](const char* name, double value, Range r) {
    if (!(value >= r.min && value <= r.max)) {
      fail(std::string(name) + " must lie in [" + std::to_string(r.min) + ", " + std::to_string(r.max) + "], got " +
           std::to_string(value));
    }
  };
  auto positive = [&](const char* name, double value) {
    if (!(value > 0.0 && std::isfinite(value))) fail(std::string(name) + " must be > 0, got " + std::to_string(value));
  };
  auto non_negative = [&](const char* name, double value) {
    if (!(value >= 0.0 && std::isfinite(value))) {
      fail(std::string(name) + " must be ≥ 0, got " + std::to_string(value));
    }
  };
  in_range("cart_mass_kg", p.cart_mass_kg, kCartMassRange);
  in_range("pole_mass_kg", p.pole_mass_kg, kPoleMassRange);
  in_range("pole_length_m", p.pole_length_m, kPoleLengthRange);
  positive("gravity_mps2", p.gravity_mps2);
  in_range("force_limit_n", p.force_limit_n, kForceLimitRange);
  in_range("theta0_rad", p.theta0_rad, kTheta0Range);
  positive("energy_gain", p.energy_gain);
  non_negative("centering_stiffness", p.centering_stiffness);
  non_negative("centering_damping", p.centering_damping);
  positive("lqr_weight_x", p.lqr_weight_x);
  non_negative("lqr_weight_v", p.lqr_weight_v);
  non_negative("lqr_weight_theta", p.lqr_weight_theta);
  non_negative("lqr_weight_omega", p.lqr_weight_omega);
  positive("lqr_weight_u", p.lqr_weight_u);
  positive("capture_angle_rad", p.capture_angle_rad);
  positive("capture_rate_radps", p.capture_rate_radps);
  if (!(p.fall_angle_rad > p.capture_angle_rad && p.fall_angle_rad < kPi / 2.0)) {
    fail("fall_angle_rad must lie in (capture_angle_rad, π/2), got " + std::to_string(p.fall_angle_rad));
  }
}

// The pole's inertia about the pivot, (4/3) m l² [kg m²] (uniform rod, centre of mass at l).
double pivot_inertia(const CartPoleParameters& p) {
  return 4.0 / 3.0 * p.pole_mass_kg * p.pole_length_m * p.pole_length_m;
}

// θ into (−π, π] [rad].
double wrap_angle(double theta) {
  double w = std::remainder(theta, 2.0 * kPi);  // in [−π, π]
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

double saturate(double u, double limit) { return std::clamp(u, -limit, limit); }

// The nonlinear model, written into xdot (x, v, θ, ω) → (v, ẍ, ω, θ̈), for the cart force u [N].
void derivative(const CartPoleParameters& p, double jp, ConstStateRef s, double u, StateRef xdot) {
  const double big_m = p.cart_mass_kg;
  const double m = p.pole_mass_kg;
  const double l = p.pole_length_m;
  const double c = std::cos(s[2]);
  const double sn = std::sin(s[2]);
  const double omega = s[3];
  // M(θ) (ẍ, θ̈) = (u + m l ω² sin θ, m g l sin θ) solved by Cramer's rule; det > 0 since
  // (M + m)(4/3) m l² > m² l² ≥ m² l² cos² θ.
  const double det = (big_m + m) * jp - m * m * l * l * c * c;
  const double f_x = u + m * l * omega * omega * sn;   // [N]
  const double f_theta = m * p.gravity_mps2 * l * sn;  // [N m]
  xdot[0] = s[1];
  xdot[1] = (jp * f_x - m * l * c * f_theta) / det;
  xdot[2] = omega;
  xdot[3] = ((big_m + m) * f_theta - m * l * c * f_x) / det;
}

// The swing-up force [N]: desired cart acceleration from the energy error (E_ref = 0), realised by
// collocated partial feedback linearisation, then saturated.
double swing_up_force(const CartPoleParameters& p, double jp, ConstStateRef s) {
  const double m = p.pole_mass_kg;
  const double l = p.pole_length_m;
  const double c = std::cos(s[2]);
  const double sn = std::sin(s[2]);
  const double omega = s[3];
  const double energy = 0.5 * jp * omega * omega + m * p.gravity_mps2 * l * (c - 1.0);  // [J], ≤ 0 below the top
  // sgn(ω cos θ), smoothed over |ω cos θ| ≲ 0.05 rad/s and biased so that the pole at rest at the
  // bottom gets a push (as sgn(0) = +1 would). The discontinuous sign makes a sliding surface on
  // which an adaptive integrator can fail its error test at h_min (a campaign found one run).
  constexpr double kSmoothing = 0.05;  // [rad/s]
  const double sign = std::tanh((omega * c + 0.5 * kSmoothing) / kSmoothing);
  // dE/dt = −m l ω cos θ ẍ, so ẍ = k_E E sgn(ω cos θ) gives dE/dt = m l k_E |E| |ω cos θ| ≥ 0 for E < 0.
  const double a = p.energy_gain * energy * sign - p.centering_stiffness * s[0] - p.centering_damping * s[1];
  // The pole's equation m l cos θ ẍ + (4/3) m l² θ̈ = m g l sin θ gives θ̈ for ẍ = a; the cart's
  // (M + m) ẍ + m l cos θ θ̈ − m l ω² sin θ = u then gives the force that produces a.
  const double theta_ddot = (m * p.gravity_mps2 * l * sn - m * l * c * a) / jp;
  const double u = (p.cart_mass_kg + m) * a + m * l * c * theta_ddot - m * l * sn * omega * omega;
  return saturate(u, p.force_limit_n);
}

double balance_force(const CartPoleParameters& p, const Eigen::RowVector4d& k, ConstStateRef s) {
  return saturate(-(k * s)(0), p.force_limit_n);
}

// |e_θᵀ exp(A_cl t) B| or |K exp(A_cl t) B|, maximised over t ∈ [0, horizon] on a grid of dt, then
// refined by golden-section search on the bracket around the best grid point.
struct Peak {
  double value = 0.0;
  double time_s = 0.0;
};

Peak peak_of(const Eigen::Matrix4d& a_cl, const Eigen::Vector4d& b, const Eigen::RowVector4d& c, double horizon_s,
             double dt_s) {
  auto at = [&](double t) { return std::abs((c * (a_cl * t).exp() * b)(0)); };
  const Eigen::Matrix4d step = (a_cl * dt_s).exp();
  Eigen::Vector4d z = b;
  Peak best{std::abs((c * z)(0)), 0.0};
  const long n = std::lround(horizon_s / dt_s);
  for (long i = 1; i <= n; ++i) {
    z = step * z;
    const double v = std::abs((c * z)(0));
    if (v > best.value) best = {v, static_cast<double>(i) * dt_s};
  }
  double lo = std::max(0.0, best.time_s - dt_s);
  double hi = best.time_s + dt_s;
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 80 && hi - lo > 1e-12; ++it) {
    const double t1 = hi - ratio * (hi - lo);
    const double t2 = lo + ratio * (hi - lo);
    if (at(t1) >= at(t2)) {
      hi = t2;
    } else {
      lo = t1;
    }
  }
  const double t = 0.5 * (lo + hi);
  const double v = at(t);
  if (v > best.value) best = {v, t};
  return best;
}

}  // namespace

StateLayout cart_pole_layout() {
  StateLayout layout;
  layout.scalar("x", "m", "cart position on the track")
      .scalar("v", "m/s", "cart velocity")
      .scalar("theta", "rad", "pole angle from the upright, positive towards +x")
      .scalar("omega", "rad/s", "pole angular velocity dθ/dt");
  return layout;
}

Eigen::Matrix2d cart_pole_mass_matrix(const CartPoleParameters& p, double theta_rad) {
  check(p);
  const double ml_cos = p.pole_mass_kg * p.pole_length_m * std::cos(theta_rad);
  Eigen::Matrix2d mass;
  mass << p.cart_mass_kg + p.pole_mass_kg, ml_cos, ml_cos, pivot_inertia(p);
  return mass;
}

Eigen::Vector2d cart_pole_push_velocity_change(const CartPoleParameters& p, double theta_rad, double impulse_ns) {
  return cart_pole_mass_matrix(p, theta_rad).inverse() * Eigen::Vector2d(impulse_ns, 0.0);
}

double cart_pole_pole_energy(const CartPoleParameters& p, double theta_rad, double omega_radps) {
  check(p);
  return 0.5 * pivot_inertia(p) * omega_radps * omega_radps +
         p.pole_mass_kg * p.gravity_mps2 * p.pole_length_m * (std::cos(theta_rad) - 1.0);
}

double cart_pole_swing_up_force(const CartPoleParameters& p, const Eigen::Vector4d& state) {
  check(p);
  return swing_up_force(p, pivot_inertia(p), state);
}

Eigen::Vector4d cart_pole_derivative(const CartPoleParameters& p, const Eigen::Vector4d& state, double force_n) {
  check(p);
  Eigen::Vector4d xdot;
  derivative(p, pivot_inertia(p), state, force_n, xdot);
  return xdot;
}

CartPoleLqr cart_pole_lqr(const CartPoleParameters& p) {
  check(p);
  const double big_m = p.cart_mass_kg;
  const double m = p.pole_mass_kg;
  const double l = p.pole_length_m;
  const double g = p.gravity_mps2;
  const double jp = pivot_inertia(p);
  // At θ = 0, sin θ ≈ θ, cos θ ≈ 1, ω² sin θ ≈ 0: M(0) (ẍ, θ̈) = (u, m g l θ), det₀ = (M + m) J_p − m² l².
  const double det0 = (big_m + m) * jp - m * m * l * l;
  CartPoleLqr lqr;
  lqr.a.setZero();
  lqr.a(0, 1) = 1.0;
  lqr.a(1, 2) = -m * l * m * g * l / det0;  // [m/s² per rad]
  lqr.a(2, 3) = 1.0;
  lqr.a(3, 2) = (big_m + m) * m * g * l / det0;  // [1/s²]
  lqr.b << 0.0, jp / det0, 0.0, -m * l / det0;   // [m/s² per N], [rad/s² per N]
  lqr.q = Eigen::Vector4d(p.lqr_weight_x, p.lqr_weight_v, p.lqr_weight_theta, p.lqr_weight_omega).asDiagonal();
  lqr.r = p.lqr_weight_u;
  const CareSolution care = solve_care(lqr.a, lqr.b, lqr.q, Eigen::Matrix<double, 1, 1>::Constant(lqr.r));
  lqr.p = care.p;
  lqr.k = care.k;
  lqr.relative_residual = care.relative_residual;
  return lqr;
}

Eigen::RowVector4d cart_pole_lqr_gain(const CartPoleParameters& p) { return cart_pole_lqr(p).k; }

CartPoleImpulseAnalysis cart_pole_impulse_analysis(const CartPoleParameters& p) {
  const CartPoleLqr lqr = cart_pole_lqr(p);
  const Eigen::Matrix4d a_cl = lqr.a - lqr.b * lqr.k;
  // The slowest closed-loop mode decays as exp(α t), α < 0: after 40/|α| the response is below
  // e⁻⁴⁰ of its start, so the peak lies within.
  const double abscissa = spectral_abscissa(a_cl);
  const double horizon_s = std::min(200.0, 40.0 / -abscissa);
  const double dt_s = 1e-3;
  // The velocity jump of the impulse at the upright, per N s: M(0)⁻¹ (1, 0)ᵀ, which is B.
  const Eigen::Vector2d jump = cart_pole_push_velocity_change(p, 0.0, 1.0);
  const Eigen::Vector4d b_j(0.0, jump(0), 0.0, jump(1));
  const Eigen::RowVector4d e_theta(0.0, 0.0, 1.0, 0.0);
  const Peak angle = peak_of(a_cl, b_j, e_theta, horizon_s, dt_s);
  const Peak force = peak_of(a_cl, b_j, lqr.k, horizon_s, dt_s);
  CartPoleImpulseAnalysis r;
  r.peak_angle_per_impulse = angle.value;
  r.peak_angle_time_s = angle.time_s;
  r.capture_impulse_ns = p.fall_angle_rad / angle.value;
  r.peak_force_per_impulse = force.value;
  r.peak_force_time_s = force.time_s;
  r.saturation_impulse_ns = p.force_limit_n / force.value;
  r.saturates_at_capture_impulse = r.saturation_impulse_ns < r.capture_impulse_ns;
  return r;
}

CartPoleParameters cart_pole_parameters(const ParameterValues& values) {
  CartPoleParameters p;
  if (values.empty()) return p;
  // The order make_cart_pole() declares them in.
  double* const fields[] = {&p.theta0_rad, &p.cart_mass_kg, &p.pole_mass_kg, &p.pole_length_m, &p.force_limit_n};
  if (values.size() != std::size(fields)) {
    throw std::invalid_argument("cart_pole: expected " + std::to_string(std::size(fields)) + " parameter values, got " +
                                std::to_string(values.size()));
  }
  for (std::size_t i = 0; i < values.size(); ++i) *fields[i] = values[i];
  return p;
}

double cart_pole_capture_impulse(const CartPoleParameters& p) {
  return cart_pole_impulse_analysis(p).capture_impulse_ns;
}

HybridAutomaton make_cart_pole(const CartPoleParameters& p) {
  check(p);
  const double jp = pivot_inertia(p);
  const Eigen::RowVector4d k = cart_pole_lqr_gain(p);
  const StateLayout layout = cart_pole_layout();
  const int v = layout.component("v");
  const int theta = layout.component("theta");
  const int omega = layout.component("omega");

  AutomatonBuilder b("cart_pole");
  b.location("swing_up").layout(layout).flow([p, jp](double, ConstStateRef s, StateRef xdot) {
    derivative(p, jp, s, swing_up_force(p, jp, s), xdot);
  });
  b.location("balance").layout(layout).flow(
      [p, jp, k](double, ConstStateRef s, StateRef xdot) { derivative(p, jp, s, balance_force(p, k, s), xdot); });

  // In swing_up θ is continuous (unwrapped; the controller reads only cos θ and sin θ), so the
  // guard reads it wrapped; wrap(θ) jumps only at ±π, where θ_c − |wrap(θ)| < 0 on both sides.
  const double theta_c = p.capture_angle_rad;
  const double omega_c = p.capture_rate_radps;
  b.edge("swing_up", "balance")
      .on("capture")
      .when((Predicate::at_least_zero(
                 "θ_c − |wrap(θ)| ≥ 0",
                 [theta, theta_c](double, ConstStateRef s) { return theta_c - std::abs(wrap_angle(s[theta])); }) &&
             Predicate::at_least_zero(
                 "ω_c − |ω| ≥ 0", [omega, omega_c](double, ConstStateRef s) { return omega_c - std::abs(s[omega]); }))
                .with_arity(4))
      .reset([theta](double, ConstStateRef s) {
        StateVector y = s;
        y[theta] = wrap_angle(s[theta]);
        return y;
      })
      .action("engage_lqr");
  // One conjunct |θ| − θ_fall ≥ 0 (continuous, and smooth where it is zero since θ_fall > 0)
  // states the disjunction θ ≥ θ_fall ∨ θ ≤ −θ_fall with one edge.
  const double theta_fall = p.fall_angle_rad;
  b.edge("balance", "swing_up")
      .on("fall")
      .when(Predicate::at_least_zero(
                "|θ| − θ_fall ≥ 0",
                [theta, theta_fall](double, ConstStateRef s) { return std::abs(s[theta]) - theta_fall; })
                .with_arity(4))
      .action("engage_swing_up");
  b.action("engage_lqr", "hand the cart force to the LQR balance controller")
      .action("engage_swing_up", "hand the cart force to the energy swing-up controller");

  const double m = p.pole_mass_kg;
  const double l = p.pole_length_m;
  const double big_m = p.cart_mass_kg;
  b.input("push")
      .parameter("impulse_ns", "N s", 0.0, kImpulseRange.min, kImpulseRange.max,
                 "horizontal impulse J on the cart, positive towards +x")
      .apply([=](Tick& tick, std::span<const double> args) {
        // Integrating M(q) q̈ = (u + J δ(t) + m l ω² sin θ, m g l sin θ) over the blow: q and the
        // bounded terms do not change, so M(q) Δq̇ = (J, 0)ᵀ.
        const double c = std::cos(tick.state[theta]);
        const double det = (big_m + m) * jp - m * m * l * l * c * c;
        tick.state[v] += jp * args[0] / det;              // Δv [m/s]
        tick.state[omega] += -m * l * c * args[0] / det;  // Δω [rad/s]
      })
      .describe("strike the cart: (Δv, Δω) = M(θ)⁻¹ (J, 0)ᵀ");

  b.parameter("theta0_rad", "rad", p.theta0_rad, kTheta0Range.min, kTheta0Range.max,
              "initial pole angle from the upright (π: hanging down)")
      .parameter("cart_mass_kg", "kg", p.cart_mass_kg, kCartMassRange.min, kCartMassRange.max, "cart mass M")
      .parameter("pole_mass_kg", "kg", p.pole_mass_kg, kPoleMassRange.min, kPoleMassRange.max, "pole mass m")
      .parameter("pole_length_m", "m", p.pole_length_m, kPoleLengthRange.min, kPoleLengthRange.max,
                 "pivot to the pole's centre of mass, l")
      .parameter("force_limit_n", "N", p.force_limit_n, kForceLimitRange.min, kForceLimitRange.max,
                 "saturation u_max of the cart force");

  const StateVector x0 = (StateVector(4) << 0.0, 0.0, p.theta0_rad, 0.0).finished();
  const bool captured = std::abs(wrap_angle(p.theta0_rad)) <= theta_c;  // ω0 = 0 ≤ ω_c
  b.initial(captured ? "balance" : "swing_up", x0);
  return b.build();
}

SimulationOptions cart_pole_options(const CartPoleParameters& p) {
  check(p);
  SimulationOptions o;
  o.end_time_s = 20.0;
  // Non-stiff; the swing-up force jumps where ω cos θ changes sign, which step-size control absorbs.
  // Dormand–Prince and Adams tie here (about 2.7 ms for the default run, 1252 steps); all six
  // integrators capture at the same 5.4995 s.
  o.integrator = Integrator::kErkDormandPrince;
  o.relative_tolerance = 1e-9;
  o.absolute_tolerance = 1e-11;
  o.output_period_s = 0.01;
  return o;
}

}  // namespace trady::examples
