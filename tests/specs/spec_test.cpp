// STL specs: hand-computed robustness on small runs, the parser's errors, and specs on the shipped
// examples against their closed forms.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "spec_fixture.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/examples/bouncing_ball.hpp"
#include "trady/examples/thermostat.hpp"

namespace trady::specs {
namespace {

using testing::HandRun;
using testing::two_locations;
using testing::vec;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Location a, x = 1, 3, −2, 0.5, 2 at t = 0, 1, 2, 3, 4 (y = 0.25).
class SingleLocationRun : public ::testing::Test {
 protected:
  SingleLocationRun() {
    const double xs[] = {1.0, 3.0, -2.0, 0.5, 2.0};
    for (int i = 0; i < 5; ++i) run_.add(i, 0, vec({xs[i], 0.25}));
    run_.finish();
  }
  std::vector<double> rho(const char* text) { return robustness_signal(Spec::parse(text, automaton_), run_.samples); }

  HybridAutomaton automaton_ = two_locations();
  HandRun run_;
};

TEST_F(SingleLocationRun, AtomsAndAlwaysByHand) {
  EXPECT_EQ(rho("x > 0"), (std::vector<double>{1, 3, -2, 0.5, 2}));
  EXPECT_EQ(rho("x < 0")[0], -1.0);
  EXPECT_EQ(rho("abs(x - 1) <= 0.5")[1], 0.5 - 2.0);
  EXPECT_EQ(rho("G(x > 0)"), (std::vector<double>{-2, -2, -2, 0.5, 2}));
  EXPECT_EQ(rho("G[0, 1](x > 0)"), (std::vector<double>{1, -2, -2, 0.5, 2}));
}

TEST_F(SingleLocationRun, WindowsAheadAreClippedAtTheEnd) {
  // F[1,2] at t = 0 sees t = 1, 2; at t = 1 sees t = 2, 3; at t = 3 only t = 4; at t = 4 nothing (false, −∞).
  EXPECT_EQ(rho("F[1, 2](x > 0)"), (std::vector<double>{3, 0.5, 2, 2, -kInf}));
  EXPECT_EQ(rho("G[1, 2](x > 0)")[4], kInf);
}

TEST_F(SingleLocationRun, UntilByHand) {
  // j = 1: min(ψ = 3 − 2.5, φ at t = 0 = 1) = 0.5 is the best witness.
  EXPECT_EQ(rho("x > 0 U[0, 3] x > 2.5")[0], 0.5);
  // Unbounded, at t = 3: ψ never > 0 after; best is j = 4: min(−0.5, φ(3) = 0.5) = −0.5.
  EXPECT_EQ(rho("x > 0 U x > 2.5")[3], -0.5);
}

TEST_F(SingleLocationRun, PastOperatorsByHand) {
  EXPECT_EQ(rho("H(x > 0)")[4], -2.0);
  EXPECT_EQ(rho("H(x > 0)")[1], 1.0);
  EXPECT_EQ(rho("O[0, 1](x > 2.5)")[2], 0.5);
  EXPECT_EQ(rho("O[0, 1](x > 2.5)")[4], -0.5);
  EXPECT_EQ(rho("O[2, 3](x > 2.5)")[1], -kInf);  // nothing 2 s back yet
  // j = 1: min(ψ = 0.5, φ over (1, 3] = min(3, 5.5)) = 0.5; j = 2: min(−4.5, 5.5).
  EXPECT_EQ(rho("x > -5 S[1, 2] x > 2.5")[3], 0.5);
  EXPECT_EQ(rho("x > 0 S x > 2.5"), (std::vector<double>{-1.5, 0.5, -2, -2, -0.5}));
}

TEST_F(SingleLocationRun, BooleanConnectives) {
  EXPECT_EQ(rho("x > 0 & y > 0")[1], 0.25);
  EXPECT_EQ(rho("x > 0 | y > 0")[1], 3.0);
  EXPECT_EQ(rho("x > 0 -> y > 1")[2], 2.0);  // max(−(−2), 0.25 − 1)
  EXPECT_EQ(rho("!(x > 0)")[0], -1.0);
  EXPECT_EQ(rho("x > 0 <-> y > 0")[2], -0.25);  // min(max(2, 0.25), max(−2, −0.25))
  EXPECT_EQ(rho("true")[0], kInf);
  EXPECT_EQ(rho("false & x > 0")[0], -kInf);
}

// a: x = 0 at t = 0; the jump "go" at t = 1 (pre in a, post in b, both x = 1); b: x = 2 at t = 2.
class JumpRun : public ::testing::Test {
 protected:
  JumpRun() {
    run_.add(0.0, 0, vec({0.0, 0.5}));
    run_.add(1.0, 0, vec({1.0, 0.5}), 0.0, 0);
    run_.add(1.0, 1, vec({1.0}), 2.0, 0);
    run_.add(2.0, 1, vec({2.0}), 2.0);
    run_.finish();
  }
  std::vector<double> rho(const char* text) { return robustness_signal(Spec::parse(text, automaton_), run_.samples); }

  HybridAutomaton automaton_ = two_locations();
  HandRun run_;
};

TEST_F(JumpRun, TheJumpInstantIsSeenOnBothSides) {
  EXPECT_EQ(rho("event(go)"), (std::vector<double>{-kInf, kInf, kInf, -kInf}));
  EXPECT_EQ(rho("in(b)"), (std::vector<double>{-kInf, -kInf, kInf, kInf}));
  // At the pre-jump sample, G[0,0] holds both samples of the instant; at the post-jump one only itself.
  EXPECT_EQ(rho("G[0, 0] in(a)")[1], -kInf);
  EXPECT_EQ(rho("G[0, 0] in(b)")[2], kInf);
  EXPECT_EQ(rho("H[0, 0] in(b)")[2], -kInf);
  EXPECT_EQ(rho("F[0, 0.5] event(go)")[0], -kInf);
  EXPECT_EQ(rho("F[0, 1] event(go)")[0], kInf);
  // The discrete variable changes with the reset.
  EXPECT_EQ(rho("d < 1"), (std::vector<double>{1, 1, -1, -1}));
}

TEST_F(JumpRun, AbsentComponentsMakeAnAtomFalse) {
  EXPECT_EQ(rho("y >= 0"), (std::vector<double>{0.5, 0.5, -kInf, -kInf}));
  EXPECT_EQ(rho("G(in(a) -> y >= 0)")[0], 0.5);
  EXPECT_EQ(rho("max(x, y) > 0")[3], -kInf);
}

TEST_F(JumpRun, ZeroRobustnessIsDecidedByTheRelation) {
  const Spec weak = Spec::parse("G(event(go) -> x >= 1)", automaton_);
  const Spec strict = Spec::parse("G(event(go) -> x > 1)", automaton_);
  EXPECT_EQ(robustness_signal(weak, run_.samples)[0], 0.0);
  EXPECT_EQ(robustness_signal(strict, run_.samples)[0], 0.0);
  EXPECT_TRUE(satisfaction_signal(weak, run_.samples)[0]);
  EXPECT_FALSE(satisfaction_signal(strict, run_.samples)[0]);
}

TEST(SpecRunSamples, ARecordWithoutJumpSamplesGetsThemFromItsEvents) {
  const HybridAutomaton automaton = two_locations();
  SimulationResult with;
  with.trace.push_back({0.0, 0, SampleKind::kInitial, vec({0.0, 0.0}), vec({0.0})});
  with.trace.push_back({1.0, 0, SampleKind::kPreJump, vec({1.0, 0.0}), vec({0.0})});
  with.trace.push_back({1.0, 1, SampleKind::kPostJump, vec({1.0}), vec({0.0})});
  with.trace.push_back({2.0, 1, SampleKind::kFinal, vec({2.0}), vec({0.0})});
  EventRecord e;
  e.time_s = 1.0;
  e.edge = 0;
  e.from = 0;
  e.to = 1;
  e.label = "go";
  e.pre_state = vec({1.0, 0.0});
  e.post_state = vec({1.0});
  e.pre_discrete = e.post_discrete = vec({0.0});
  with.events.push_back(e);
  SimulationResult without = with;
  without.trace.erase(without.trace.begin() + 1, without.trace.begin() + 3);
  const auto a = run_samples(with);
  const auto b = run_samples(without);
  ASSERT_EQ(a.size(), 4U);
  ASSERT_EQ(b.size(), 4U);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].time_s, b[i].time_s) << i;
    EXPECT_EQ(a[i].location, b[i].location) << i;
    EXPECT_EQ(a[i].edge, b[i].edge) << i;
    EXPECT_EQ(*a[i].state, *b[i].state) << i;
  }
}

// --- errors ---------------------------------------------------------------------------------------

void expect_error(const char* text, std::size_t column, const char* fragment) {
  const HybridAutomaton automaton = two_locations();
  try {
    (void)Spec::parse(text, automaton);
    ADD_FAILURE() << "no error for " << text;
  } catch (const SpecError& e) {
    EXPECT_EQ(e.column(), column) << text << "\n" << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << text << "\n" << e.what();
  }
}

TEST(SpecErrors, SayWhereAndWhatWasExpected) {
  expect_error("G(x >= )", 8, "expected an expression");
  expect_error("G(x >= 1", 9, "expected ')'");
  expect_error("x > 1 y", 7, "expected an operator");
  expect_error("F[2, 1] x > 0", 6, "below its lower bound");
  expect_error("F[-1, 1] x > 0", 3, "≥ 0");
  expect_error("x == 1", 3, "abs(a - b) <= tolerance");
  expect_error("G(x)", 5, "expected a comparison (<, <=, >, >=) after the expression '(x)'");
  expect_error("x > 1 $", 7, "unexpected character '$'");
  expect_error("`x > 1", 1, "not closed");
  expect_error("min(x) > 0", 1, "two or more arguments");
}

TEST(SpecErrors, UnknownNamesListTheKnownOnes) {
  expect_error("G(z > 0)", 3, "unknown signal 'z' (did you mean 'd'?); the signals of pair are: d, x, y");
  expect_error("G(xx > 0)", 3, "did you mean 'x'?");
  expect_error("in(c) & x > 0", 1, "the locations of pair are: a, b");
  expect_error("F event(went)", 3, "no edge is labelled 'went'; the edge labels of pair are: go");
}

TEST(SpecErrors, UnboundedExistenceInsideATemporalOperatorIsRefused) {
  expect_error("G(x > 0 -> F(y > 0))", 12, "an unbounded F inside G");
  expect_error("G(!G(x > 0))", 4, "an unbounded G (negated) inside G");
  expect_error("H(x > 0 U y > 0)", 3, "an unbounded U inside H");
  const HybridAutomaton automaton = two_locations();
  EXPECT_NO_THROW((void)Spec::parse("G(x > 0 -> F[0, 5](y > 0))", automaton));
  EXPECT_NO_THROW((void)Spec::parse("F(G(x > 0))", automaton));  // G inside F: truncation only weakens it
  EXPECT_NO_THROW((void)Spec::parse("G(!F(x > 0))", automaton));
  EXPECT_NO_THROW((void)Spec::parse("F(x > 0)", automaton));
}

TEST(SpecErrors, AnOnlineMonitorRefusesTheFuture) {
  const HybridAutomaton automaton = two_locations();
  try {
    OnlineMonitor monitor(Spec::parse("H(x > 0) & F[0, 1](y > 0)", automaton));
    ADD_FAILURE() << "no error";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.column(), 12U) << e.what();
  }
}

TEST(SpecParser, PrecedenceAndSynonyms) {
  EXPECT_EQ(parse_formula("G x > 0 & y > 0"), parse_formula("(G(x > 0)) & (y > 0)"));
  EXPECT_EQ(parse_formula("a > 0 -> b > 0 -> c > 0"), parse_formula("a > 0 -> (b > 0 -> c > 0)"));
  EXPECT_EQ(parse_formula("a > 0 | b > 0 & c > 0"), parse_formula("a > 0 | (b > 0 & c > 0)"));
  EXPECT_EQ(parse_formula("always[0, 1] (not x > 0 and y > 0)"), parse_formula("G[0, 1](!(x > 0) & y > 0)"));
  EXPECT_EQ(parse_formula("(x + 1) * 2 > -3"), parse_formula("((x + 1) * 2) > -3"));
  EXPECT_EQ(parse_formula("x > 0 until[0, 2] y > 0"), parse_formula("x > 0 U[0, 2] y > 0"));
  EXPECT_EQ(to_string(parse_formula("G(h >= -1e-9)")), "G((h >= -1e-09))");
  EXPECT_EQ(to_string(parse_formula("rotor_thrust_n[3] > `G`")), "(rotor_thrust_n[3] > `G`)");
  EXPECT_EQ(signal_names(parse_formula("G(a.b > 0 & c < a.b)")), (std::vector<std::string>{"a.b", "c"}));
  EXPECT_DOUBLE_EQ(future_horizon_s(parse_formula("G[0, 2] F[1, 3] x > 0")), 5.0);
  EXPECT_TRUE(is_past_time(parse_formula("H[0, 1](x > 0) S y > 0")));
}

// --- on the shipped examples ----------------------------------------------------------------------

TEST(SpecOnExamples, BouncingBallHeightAndFirstBounce) {
  const examples::BouncingBallParameters p;
  const HybridAutomaton ball = examples::make_bouncing_ball(p);
  const SimulationResult run = Simulator(ball, examples::bouncing_ball_options(p)).run();
  const double t1 = examples::bouncing_ball_bounce_times(p, 1)[0];  // √(2 h0 / g)

  const SpecEvaluation ground = evaluate(Spec::parse("G(h >= -1e-9)", ball), run);
  EXPECT_TRUE(ground.satisfied) << ground.robustness;

  // The ball is first below 0.5 m on its way to the first bounce; the worst sample is a bounce (h = 0).
  const SpecEvaluation high = evaluate(Spec::parse("G(h > 0.5)", ball), run);
  EXPECT_FALSE(high.satisfied);
  EXPECT_NEAR(high.robustness, -0.5, 1e-9);

  EXPECT_TRUE(evaluate(Spec::parse("F[0, " + std::to_string(t1 + 1e-6) + "] event(bounce)", ball), run).satisfied);
  EXPECT_FALSE(evaluate(Spec::parse("F[0, " + std::to_string(t1 - 1e-6) + "] event(bounce)", ball), run).satisfied);
  // At the bounce instant the pre-jump velocity is −√(2 g h0), the post-jump one e·√(2 g h0).
  const double v1 = std::sqrt(2.0 * p.gravity_mps2 * p.initial_height_m);
  const SpecEvaluation impact = evaluate(Spec::parse("G[0, 1.5](event(bounce) -> v >= -14.01)", ball), run);
  EXPECT_NEAR(impact.robustness, 14.01 - v1, 1e-6);
  EXPECT_NEAR(impact.witness_time_s, t1, 1e-9);
}

TEST(SpecOnExamples, ThermostatStaysInItsBand) {
  const examples::ThermostatParameters p;
  const HybridAutomaton thermostat = examples::make_thermostat(p);
  const SimulationResult run = Simulator(thermostat, examples::thermostat_options(p)).run();
  EXPECT_TRUE(evaluate(Spec::parse("G(x >= 18 - 1e-6 & x <= 22 + 1e-6)", thermostat), run).satisfied);
  // x falls from 20 to 18 first: the band [18.5, 22] is left at (1/a) ln(20/18.5) and the worst is 18.
  const SpecEvaluation narrow = evaluate(Spec::parse("G(x >= 18.5)", thermostat), run);
  EXPECT_FALSE(narrow.satisfied);
  EXPECT_NEAR(narrow.robustness, -0.5, 1e-6);
  // Every time it switches on it is at the low threshold.
  EXPECT_TRUE(evaluate(Spec::parse("G(event(heat) -> abs(x - 18) <= 1e-6)", thermostat), run).satisfied);
  EXPECT_TRUE(evaluate(Spec::parse("G(in(on) -> O[0, 100] event(heat))", thermostat), run).satisfied);
}

TEST(SpecOnExamples, DeclaredParametersAreTheRunsConstants) {
  examples::ThermostatParameters p;
  p.low_threshold = 16.0;
  p.high_threshold = 23.5;
  const HybridAutomaton thermostat = examples::make_thermostat(p);
  const SimulationResult run = Simulator(thermostat, examples::thermostat_options(p)).run();
  const Spec band = Spec::parse("G(x >= low_threshold - 1e-6 & x <= high_threshold + 1e-6)", thermostat);
  EXPECT_TRUE(evaluate(band, run).satisfied);
  // It reaches both thresholds: the band's robustness is the rounding margin.
  EXPECT_NEAR(evaluate(band, run).robustness, 1e-6, 1e-7);
  EXPECT_FALSE(evaluate(Spec::parse("G(x >= 18)", thermostat), run).satisfied);
  try {
    (void)Spec::parse("G(x < hgh_threshold)", thermostat);
    ADD_FAILURE();
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'high_threshold'?"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("its parameters: decay_rate_per_s, heating_rate"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace trady::specs
