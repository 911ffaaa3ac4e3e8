// The cart-pole example against references computed here by other means: finite differences of
// the nonlinear model, the Riccati equation written out, momentum balances for the push, and an
// eigen-decomposition of the closed loop for the capture impulse. No randomness.
// Figures quoted in docs/cart_pole.md come from CartPole.QuotedFigures (run it with
// `examples_test --gtest_filter='CartPole.*'`; it prints them).

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <any>
#include <cmath>
#include <complex>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "trady/automata/execution_context.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/examples/cart_pole.hpp"

namespace trady::examples {
namespace {

constexpr double kPi = std::numbers::pi;

int count_events(const SimulationResult& r, const std::string& label) {
  return static_cast<int>(
      std::count_if(r.events.begin(), r.events.end(), [&](const EventRecord& e) { return e.label == label; }));
}

struct PeakAngle {
  double value_rad = 0.0;
  double time_s = 0.0;
};

// Largest |θ| over the trace samples at or after `from_s`.
PeakAngle peak_angle(const SimulationResult& r, double from_s) {
  PeakAngle peak;
  for (const TraceSample& s : r.trace) {
    if (s.time_s >= from_s && std::abs(s.state[2]) > peak.value_rad) peak = {std::abs(s.state[2]), s.time_s};
  }
  return peak;
}

// Balanced at the upright (θ0 = 0 starts in "balance"), struck at t = 1 s with J [N s].
SimulationResult push_run(const CartPoleParameters& base, double impulse_ns, double output_period_s = 0.01) {
  CartPoleParameters p = base;
  p.theta0_rad = 0.0;
  SimulationOptions o = cart_pole_options(p);
  o.end_time_s = 6.0;
  o.output_period_s = output_period_s;
  const HybridAutomaton h = make_cart_pole(p);
  return Simulator(h, o).run(InputTimeline{{1.0, "push", {impulse_ns}}});
}

TEST(CartPole, SwingsUpFromHangingCapturesOnceAndEndsBalanced) {
  // GIVEN the pole hanging down at rest (θ0 = π, the default)
  const CartPoleParameters p;
  const HybridAutomaton h = make_cart_pole(p);
  ASSERT_EQ(h.location(h.initial_location()).name, "swing_up");
  // WHEN the default run is simulated
  const SimulationResult r = Simulator(h, cart_pole_options(p)).run();
  // THEN it swings up, takes "capture" exactly once, never falls, and ends balanced
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front().message;
  EXPECT_EQ(count_events(r, "capture"), 1);
  EXPECT_EQ(count_events(r, "fall"), 0);
  EXPECT_EQ(h.location(r.final_location).name, "balance");
  EXPECT_LT(std::abs(r.final_state[2]), 1e-3) << "final θ [rad]";
  EXPECT_LT(std::abs(r.final_state[3]), 1e-3) << "final ω [rad/s]";
  ASSERT_FALSE(r.events.empty());
  const EventRecord& capture = r.events.front();
  ASSERT_EQ(capture.label, "capture");
  // The jump happens on the boundary of the capture box, with θ wrapped into (−π, π].
  EXPECT_LE(std::abs(std::remainder(capture.pre_state[2], 2.0 * kPi)), p.capture_angle_rad + 1e-9);
  EXPECT_LE(std::abs(capture.pre_state[3]), p.capture_rate_radps + 1e-9);
  EXPECT_GT(capture.post_state[2], -kPi);
  EXPECT_LE(capture.post_state[2], kPi);
  EXPECT_NEAR(std::cos(capture.post_state[2]), std::cos(capture.pre_state[2]), 1e-12);
  // … and inside the box from whose vertices the LQR is shown to hold (CaptureBoxVerticesAreHeld).
  EXPECT_LE(std::abs(capture.pre_state[0]), 1.0) << "x at capture [m]";
  EXPECT_LE(std::abs(capture.pre_state[1]), 1.0) << "v at capture [m/s]";
  // Every sample in "balance" keeps |θ| below θ_fall.
  for (const TraceSample& s : r.trace) {
    if (h.location(s.location).name == "balance") {
      EXPECT_LT(std::abs(s.state[2]), p.fall_angle_rad) << "at t = " << s.time_s;
    }
  }
}

TEST(CartPole, InitialLocationFollowsTheCaptureRegion) {
  for (const auto& [theta0, location] : std::vector<std::pair<double, std::string>>{{0.0, "balance"},
                                                                                    {0.3, "balance"},
                                                                                    {-0.3, "balance"},
                                                                                    {0.31, "swing_up"},
                                                                                    {kPi, "swing_up"},
                                                                                    {-2.0, "swing_up"}}) {
    CartPoleParameters p;
    p.theta0_rad = theta0;
    const HybridAutomaton h = make_cart_pole(p);
    EXPECT_EQ(h.location(h.initial_location()).name, location) << "θ0 = " << theta0;
    EXPECT_DOUBLE_EQ(h.initial_state()[2], theta0);
  }
}

TEST(CartPole, LinearisationMatchesFiniteDifferencesOfTheNonlinearModel) {
  const CartPoleParameters p;
  const CartPoleLqr lqr = cart_pole_lqr(p);
  const double h = 1e-6;
  Eigen::Matrix4d a_fd;
  for (int j = 0; j < 4; ++j) {
    const Eigen::Vector4d e = Eigen::Vector4d::Unit(j) * h;
    a_fd.col(j) = (cart_pole_derivative(p, e, 0.0) - cart_pole_derivative(p, -e, 0.0)) / (2.0 * h);
  }
  const Eigen::Vector4d zero = Eigen::Vector4d::Zero();
  const Eigen::Vector4d b_fd = (cart_pole_derivative(p, zero, h) - cart_pole_derivative(p, zero, -h)) / (2.0 * h);
  EXPECT_LT((a_fd - lqr.a).norm(), 1e-7 * lqr.a.norm()) << "A\n" << lqr.a << "\nfinite differences\n" << a_fd;
  EXPECT_LT((b_fd - lqr.b).norm(), 1e-7 * lqr.b.norm());
}

TEST(CartPole, LqrClosedLoopIsHurwitzAndRiccatiResidualIsSmall) {
  const CartPoleParameters p;
  const CartPoleLqr lqr = cart_pole_lqr(p);
  // Closed loop A − BK: every eigenvalue (Eigen's own solver) in the open left half plane.
  const Eigen::Matrix4d a_cl = lqr.a - lqr.b * lqr.k;
  const Eigen::EigenSolver<Eigen::Matrix4d> eig(a_cl);
  for (int i = 0; i < 4; ++i) EXPECT_LT(eig.eigenvalues()[i].real(), -0.1) << "λ" << i << " = " << eig.eigenvalues()[i];
  // AᵀP + PA − P B R⁻¹ Bᵀ P + Q = 0 with P = Pᵀ ≻ 0 and K = R⁻¹ Bᵀ P.
  const Eigen::Matrix4d& P = lqr.p;
  const Eigen::Matrix4d residual =
      lqr.a.transpose() * P + P * lqr.a - P * lqr.b * lqr.b.transpose() * P / lqr.r + lqr.q;
  EXPECT_LT(residual.norm() / lqr.q.norm(), 1e-10) << residual;
  EXPECT_LT((P - P.transpose()).norm(), 1e-12 * P.norm());
  EXPECT_EQ(Eigen::LLT<Eigen::Matrix4d>(P).info(), Eigen::Success) << "P is not positive definite\n" << P;
  EXPECT_LT((lqr.k - lqr.b.transpose() * P / lqr.r).norm(), 1e-10 * lqr.k.norm());
  EXPECT_EQ(cart_pole_lqr_gain(p), lqr.k);
}

TEST(CartPole, BalanceFlowIsTheLinearisedClosedLoopNearTheUpright) {
  // The automaton's own "balance" flow, differentiated at z = 0, is A − BK (so it applies u = −Kz).
  const CartPoleParameters p;
  const HybridAutomaton h = make_cart_pole(p);
  const Location& balance = h.location(h.location_id("balance"));
  const CartPoleLqr lqr = cart_pole_lqr(p);
  const StateVector no_discrete(0);
  const double step = 1e-7;
  Eigen::Matrix4d jac;
  for (int j = 0; j < 4; ++j) {
    StateVector plus = StateVector::Zero(4), minus = StateVector::Zero(4), f_plus(4), f_minus(4);
    plus[j] = step;
    minus[j] = -step;
    balance.flow(0.0, plus, no_discrete, f_plus);
    balance.flow(0.0, minus, no_discrete, f_minus);
    jac.col(j) = (f_plus - f_minus) / (2.0 * step);
  }
  const Eigen::Matrix4d a_cl = lqr.a - lqr.b * lqr.k;
  EXPECT_LT((jac - a_cl).norm(), 1e-6 * a_cl.norm()) << jac << "\nA − BK\n" << a_cl;
}

TEST(CartPole, PushJumpConservesMomentumAndAngularMomentumAboutThePivot) {
  // An impulse J on the cart in an instant: (1) the horizontal momentum of cart and pole,
  // P_x = M v + m ẋ_c (ẋ_c: the pole's centre of mass), grows by J; (2) the pole's angular
  // momentum about the pivot point, H = −I_c ω + m (r × ṙ_c)_z with r = l (sin θ, cos θ) from the
  // pivot to the centre of mass, is kept (the pivot's reaction passes through that point; gravity
  // and the bounded control force give no impulse). I_c = m l²/3; positive θ is clockwise, so the
  // pole's z-rate is −ω.
  const CartPoleParameters p;
  const HybridAutomaton h = make_cart_pole(p);
  const int input = h.declarations().input_index("push");
  ASSERT_GE(input, 0);
  const InputSpec& push = h.declarations().inputs[static_cast<std::size_t>(input)];
  const double big_m = p.cart_mass_kg;
  const double m = p.pole_mass_kg;
  const double l = p.pole_length_m;
  const double i_c = m * l * l / 3.0;
  auto momentum = [&](const StateVector& s) {
    const double c = std::cos(s[2]);
    return big_m * s[1] + m * (s[1] + l * c * s[3]);
  };
  auto angular_momentum = [&](const StateVector& s) {
    const double sn = std::sin(s[2]);
    const double c = std::cos(s[2]);
    const double rx = l * sn, ry = l * c;                        // pivot → centre of mass [m]
    const double vx = s[1] + l * c * s[3], vy = -l * sn * s[3];  // centre-of-mass velocity [m/s]
    return -i_c * s[3] + m * (rx * vy - ry * vx);
  };
  std::mt19937_64 random(0);
  std::any abstract_state;
  StateVector discrete(0);
  for (double theta : {0.0, 0.4, -1.2, 2.5, kPi}) {
    for (double impulse : {1.0, -3.0, 7.5}) {
      const StateVector before = (StateVector(4) << 0.3, -0.7, theta, 1.1).finished();
      StateVector after = before;
      Tick tick{1.0, h.location_id("balance"), after, discrete, random, abstract_state};
      const double args[] = {impulse};
      push.apply(tick, args);
      const double scale = std::abs(impulse);
      EXPECT_EQ(after[0], before[0]);
      EXPECT_EQ(after[2], before[2]);
      EXPECT_NEAR(momentum(after) - momentum(before), impulse, 1e-12 * scale) << "θ = " << theta;
      EXPECT_NEAR(angular_momentum(after), angular_momentum(before), 1e-12 * scale) << "θ = " << theta;
      const Eigen::Vector2d jump = cart_pole_push_velocity_change(p, theta, impulse);
      EXPECT_NEAR(after[1] - before[1], jump[0], 1e-12 * scale);
      EXPECT_NEAR(after[3] - before[3], jump[1], 1e-12 * scale);
    }
  }
}

TEST(CartPole, CaptureImpulseMatchesAnEigenDecompositionOfTheClosedLoop) {
  // θ(t) = J Σ_i (e_θᵀ v_i)(w_iᵀ B) e^{λ_i t} with A_cl = V Λ V⁻¹ (the closed loop has four
  // distinct eigenvalues), sampled on a 10 µs grid: an independent evaluation of max_t |θ(t)|/J.
  const CartPoleParameters p;
  const CartPoleLqr lqr = cart_pole_lqr(p);
  const Eigen::Matrix4d a_cl = lqr.a - lqr.b * lqr.k;
  const Eigen::EigenSolver<Eigen::Matrix4d> eig(a_cl);
  const Eigen::Matrix4cd v = eig.eigenvectors();
  const Eigen::Vector4cd coefficients = v.inverse() * lqr.b.cast<std::complex<double>>();
  auto theta_per_impulse = [&](double t) {
    std::complex<double> sum = 0.0;
    for (int i = 0; i < 4; ++i) sum += v(2, i) * coefficients[i] * std::exp(eig.eigenvalues()[i] * t);
    return sum.real();
  };
  double best = 0.0, best_t = 0.0;
  for (int k = 0; k <= 500'000; ++k) {  // 0 … 5 s; the slowest mode has |Re λ| ≈ 0.4 /s, the peak is early
    const double t = 1e-5 * k;
    const double value = std::abs(theta_per_impulse(t));
    if (value > best) best = value, best_t = t;
  }
  const CartPoleImpulseAnalysis a = cart_pole_impulse_analysis(p);
  EXPECT_NEAR(a.peak_angle_per_impulse, best, 1e-9 * best);
  EXPECT_NEAR(a.peak_angle_time_s, best_t, 2e-5);
  EXPECT_NEAR(a.capture_impulse_ns, p.fall_angle_rad / best, 1e-8 * a.capture_impulse_ns);
  EXPECT_EQ(cart_pole_capture_impulse(p), a.capture_impulse_ns);
  // The impulse's velocity jump at the upright is B per N s.
  const Eigen::Vector2d jump = cart_pole_push_velocity_change(p, 0.0, 1.0);
  EXPECT_NEAR(jump[0], lqr.b[1], 1e-14);
  EXPECT_NEAR(jump[1], lqr.b[3], 1e-14);
  // u = −K z jumps at the push to −K B J and then decays: its peak is at t = 0⁺.
  EXPECT_NEAR(a.peak_force_per_impulse, std::abs((lqr.k * lqr.b)(0)), 1e-12 * a.peak_force_per_impulse);
  EXPECT_EQ(a.peak_force_time_s, 0.0);
  EXPECT_NEAR(a.saturation_impulse_ns, p.force_limit_n / a.peak_force_per_impulse, 1e-12);
  // By design the saturation does not bind at J* (nor at 1.3 J*): the linear analysis is the whole story.
  EXPECT_FALSE(a.saturates_at_capture_impulse);
  EXPECT_GT(a.saturation_impulse_ns, 1.3 * a.capture_impulse_ns);
}

TEST(CartPole, PushBelowTheCaptureImpulseIsHeldAndAboveItTopplesThePole) {
  const CartPoleParameters p;
  const double j_star = cart_pole_capture_impulse(p);
  // 0.8 J*: the linear peak is 0.8 θ_fall = 0.40 rad (the nonlinear run reaches about 0.41 rad).
  const SimulationResult held = push_run(p, 0.8 * j_star);
  ASSERT_TRUE(held.ok()) << held.message;
  EXPECT_EQ(count_events(held, "fall"), 0) << "J = " << 0.8 * j_star << " N s";
  EXPECT_EQ(held.events.size(), 0u);
  EXPECT_LT(peak_angle(held, 1.0).value_rad, p.fall_angle_rad);
  // 1.3 J*: the linear peak is 0.65 rad; the pole passes θ_fall and "fall" hands over to the swing-up.
  const SimulationResult toppled = push_run(p, 1.3 * j_star);
  ASSERT_TRUE(toppled.ok()) << toppled.message;
  ASSERT_GE(count_events(toppled, "fall"), 1) << "J = " << 1.3 * j_star << " N s";
  EXPECT_EQ(toppled.events.front().label, "fall");
  EXPECT_NEAR(std::abs(toppled.events.front().pre_state[2]), p.fall_angle_rad, 1e-9);
  // Negative pushes mirror (the model is symmetric under x → −x, θ → −θ).
  EXPECT_EQ(count_events(push_run(p, -0.8 * j_star), "fall"), 0);
  EXPECT_GE(count_events(push_run(p, -1.3 * j_star), "fall"), 1);
}

TEST(CartPole, NonlinearToppleThresholdLiesJustBelowTheLinearCaptureImpulse) {
  // Bisection on the nonlinear automaton: the smallest J with a "fall", to 0.1 % of J*. The
  // nonlinear pole falls a little earlier than the linear prediction (the peak grows faster than
  // linearly: 1.03× the linear peak at 0.8 J*), so the threshold lies in [0.93, 1.0] J*.
  const CartPoleParameters p;
  const double j_star = cart_pole_capture_impulse(p);
  double lo = 0.8, hi = 1.3;  // held at lo, toppled at hi (previous test)
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    (count_events(push_run(p, mid * j_star), "fall") > 0 ? hi : lo) = mid;
  }
  RecordProperty("nonlinear_threshold_over_j_star", std::to_string(0.5 * (lo + hi)));
  std::cout << "nonlinear topple threshold: " << std::setprecision(4) << 0.5 * (lo + hi)
            << " J* = " << 0.5 * (lo + hi) * j_star << " N s\n";
  EXPECT_GT(lo, 0.93);
  EXPECT_LT(hi, 1.0);
}

TEST(CartPole, SmallPushesPeakAsTheLinearisedClosedLoopPredicts) {
  // Peak |θ| after J = f J*: linear prediction f θ_fall at t_peak after the push. The nonlinear
  // terms grow with the amplitude (sin θ and cos θ in the model): measured 1.0004× at f = 0.1 and
  // 1.011× at f = 0.5. Bounds: 0.5 % at f = 0.1, 2 % at f = 0.5; peak times within 5 ms.
  const CartPoleParameters p;
  const CartPoleImpulseAnalysis a = cart_pole_impulse_analysis(p);
  for (const auto& [fraction, tolerance] : {std::pair{0.05, 0.005}, std::pair{0.1, 0.005}, std::pair{0.5, 0.02}}) {
    const double impulse = fraction * a.capture_impulse_ns;
    const SimulationResult r = push_run(p, impulse, 1e-3);
    ASSERT_TRUE(r.ok()) << r.message;
    const PeakAngle peak = peak_angle(r, 1.0);
    const double predicted = impulse * a.peak_angle_per_impulse;
    std::cout << "push " << fraction << " J*: peak " << std::setprecision(6) << peak.value_rad
              << " rad = " << peak.value_rad / predicted << " × the linear prediction, " << peak.time_s - 1.0
              << " s after it\n";
    EXPECT_NEAR(peak.value_rad / predicted, 1.0, tolerance) << "f = " << fraction;
    EXPECT_NEAR(peak.time_s - 1.0, a.peak_angle_time_s, 5e-3) << "f = " << fraction;
  }
}

TEST(CartPole, CaptureBoxVerticesAreHeld) {
  // The capture box |θ| ≤ θ_c, |ω| ≤ ω_c, with the cart within |x| ≤ 1 m, |v| ≤ 1 m/s (where the
  // swing-up brings it, first test): for the linearised loop the peak |θ| is a convex function of
  // the initial state, so its worst case over the box is at one of the 16 vertices. From each, the
  // nonlinear saturated loop stays below θ_fall (worst 0.38 rad) and settles.
  const CartPoleParameters p;
  const HybridAutomaton h = make_cart_pole(p);
  const Eigen::RowVector4d k = cart_pole_lqr_gain(p);
  SimulationOptions o = cart_pole_options(p);
  o.end_time_s = 15.0;
  double worst = 0.0;
  for (int corner = 0; corner < 16; ++corner) {
    auto sign = [corner](int bit) { return (corner >> bit) & 1 ? 1.0 : -1.0; };
    ExecutionContext c = ExecutionContext::initial(h);
    c.location = h.location_id("balance");
    c.state =
        (StateVector(4) << sign(0) * 1.0, sign(1) * 1.0, sign(2) * p.capture_angle_rad, sign(3) * p.capture_rate_radps)
            .finished();
    const StateVector start = c.state;
    const SimulationResult r = Simulator(h, o).run(c);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.events.size(), 0u) << "from " << start.transpose();
    const PeakAngle peak = peak_angle(r, 0.0);
    worst = std::max(worst, peak.value_rad);
    EXPECT_LT(peak.value_rad, 0.4) << "from " << start.transpose();
    EXPECT_LT(std::abs(r.final_state[2]), 0.01) << "from " << start.transpose();
    for (const TraceSample& s : r.trace) EXPECT_LT(std::abs((k * s.state)(0)), p.force_limit_n);
  }
  RecordProperty("worst_vertex_peak_rad", std::to_string(worst));
}

TEST(CartPole, SwingsUpAtEveryCornerOfTheDeclaredParameterRanges) {
  // M ∈ {0.5, 2} kg, m ∈ {0.05, 0.5} kg, l ∈ {0.25, 1} m, u_max ∈ {20, 100} N, from hanging down:
  // one capture, no fall, balanced at the end of the 20 s run (the slowest, a light short pole,
  // captures at about 14.8 s).
  int corner = 0;
  for (double cart : {0.5, 2.0}) {
    for (double pole : {0.05, 0.5}) {
      for (double length : {0.25, 1.0}) {
        for (double limit : {20.0, 100.0}) {
          CartPoleParameters p;
          p.cart_mass_kg = cart;
          p.pole_mass_kg = pole;
          p.pole_length_m = length;
          p.force_limit_n = limit;
          const HybridAutomaton h = make_cart_pole(p);
          const SimulationResult r = Simulator(h, cart_pole_options(p)).run();
          const std::string where = "corner " + std::to_string(corner++) + ": M " + std::to_string(cart) + " m " +
                                    std::to_string(pole) + " l " + std::to_string(length) + " u_max " +
                                    std::to_string(limit);
          ASSERT_TRUE(r.ok()) << where << ": " << r.message;
          EXPECT_EQ(count_events(r, "capture"), 1) << where;
          EXPECT_EQ(count_events(r, "fall"), 0) << where;
          EXPECT_EQ(h.location(r.final_location).name, "balance") << where;
          EXPECT_LT(std::abs(r.final_state[2]), 0.01) << where;
        }
      }
    }
  }
}

TEST(CartPole, DeclaresItsNamesUnitsAndParameters) {
  const CartPoleParameters p;
  const HybridAutomaton h = make_cart_pole(p);
  EXPECT_EQ(h.name(), "cart_pole");
  for (const char* location : {"swing_up", "balance"}) {
    const Location& loc = h.location(h.location_id(location));
    EXPECT_EQ(loc.state_names(), (std::vector<std::string>{"x", "v", "theta", "omega"})) << location;
    EXPECT_EQ(loc.layout.unit_of(0), "m");
    EXPECT_EQ(loc.layout.unit_of(1), "m/s");
    EXPECT_EQ(loc.layout.unit_of(2), "rad");
    EXPECT_EQ(loc.layout.unit_of(3), "rad/s");
  }
  ASSERT_EQ(h.edge_count(), 2u);
  EXPECT_EQ(h.edge(0).label, "capture");
  EXPECT_EQ(h.edge(1).label, "fall");
  const AutomatonInterface& d = h.declarations();
  ASSERT_EQ(d.inputs.size(), 1u);
  EXPECT_EQ(d.inputs[0].name, "push");
  ASSERT_EQ(d.inputs[0].parameters.size(), 1u);
  EXPECT_EQ(d.inputs[0].parameters[0].name, "impulse_ns");
  EXPECT_EQ(d.inputs[0].parameters[0].unit, "N s");
  EXPECT_EQ(d.inputs[0].parameters[0].default_value, 0.0);
  const std::vector<std::pair<std::string, double>> parameters{{"theta0_rad", p.theta0_rad},
                                                               {"cart_mass_kg", p.cart_mass_kg},
                                                               {"pole_mass_kg", p.pole_mass_kg},
                                                               {"pole_length_m", p.pole_length_m},
                                                               {"force_limit_n", p.force_limit_n}};
  for (const auto& [name, value] : parameters) {
    const int i = d.parameter_index(name);
    ASSERT_GE(i, 0) << name;
    EXPECT_EQ(d.parameters[static_cast<std::size_t>(i)].default_value, value) << name;
  }
  // A push outside the declared range is refused by the timeline check.
  EXPECT_THROW((void)Simulator(h, cart_pole_options(p)).run(InputTimeline{{1.0, "push", {25.0}}}),
               std::invalid_argument);
}

TEST(CartPole, RejectsBadParametersNamingTheField) {
  auto message_of = [](CartPoleParameters p) {
    try {
      (void)make_cart_pole(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  CartPoleParameters p;
  p.pole_mass_kg = -0.1;
  EXPECT_NE(message_of(p).find("pole_mass_kg"), std::string::npos) << message_of(p);
  p = {};
  p.force_limit_n = 10.0;
  EXPECT_NE(message_of(p).find("force_limit_n"), std::string::npos) << message_of(p);
  p = {};
  p.fall_angle_rad = 0.2;  // below capture_angle_rad
  EXPECT_NE(message_of(p).find("fall_angle_rad"), std::string::npos) << message_of(p);
  p = {};
  p.theta0_rad = 4.0;
  EXPECT_NE(message_of(p).find("theta0_rad"), std::string::npos) << message_of(p);
  p = {};
  p.lqr_weight_u = 0.0;
  EXPECT_NE(message_of(p).find("lqr_weight_u"), std::string::npos) << message_of(p);
  p = {};
  p.energy_gain = std::nan("");
  EXPECT_NE(message_of(p).find("energy_gain"), std::string::npos) << message_of(p);
  EXPECT_THROW((void)cart_pole_capture_impulse(p), std::invalid_argument);
}

TEST(CartPole, QuotedFigures) {
  // The figures docs/cart_pole.md quotes, to the digits it quotes them.
  const CartPoleParameters p;
  const CartPoleLqr lqr = cart_pole_lqr(p);
  const CartPoleImpulseAnalysis a = cart_pole_impulse_analysis(p);
  const SimulationResult run = Simulator(make_cart_pole(p), cart_pole_options(p)).run();
  ASSERT_FALSE(run.events.empty());
  std::ostringstream out;
  out << std::setprecision(6) << "K = [" << lqr.k << "]\n"
      << "J* = " << a.capture_impulse_ns << " N s, peak " << a.peak_angle_per_impulse << " rad per N s at "
      << a.peak_angle_time_s << " s after the push\n"
      << "|u| peak " << a.peak_force_per_impulse << " N per N s at t = " << a.peak_force_time_s
      << " s; J_sat = " << a.saturation_impulse_ns << " N s; saturates at J*: " << a.saturates_at_capture_impulse
      << "\ncapture at " << run.events.front().time_s << " s\n";
  std::cout << out.str();
  EXPECT_NEAR(lqr.k[0], -0.3162, 1e-4);
  EXPECT_NEAR(lqr.k[1], -1.053, 1e-3);
  EXPECT_NEAR(lqr.k[2], -26.45, 1e-2);
  EXPECT_NEAR(lqr.k[3], -6.702, 1e-3);
  EXPECT_NEAR(a.capture_impulse_ns, 4.223, 1e-3);
  EXPECT_NEAR(a.peak_angle_time_s, 0.211, 1e-3);
  EXPECT_NEAR(a.peak_force_per_impulse, 8.781, 1e-3);
  EXPECT_NEAR(a.saturation_impulse_ns, 5.694, 1e-3);
  EXPECT_NEAR(run.events.front().time_s, 5.50, 1e-2);
}

}  // namespace
}  // namespace trady::examples
