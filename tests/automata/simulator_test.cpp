// Event semantics of the simulator on small automata whose answers are known exactly.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "trady/automata/builder.hpp"
#include "trady/automata/simulator.hpp"

namespace trady {
namespace {

void unit_speed(double, ConstStateRef, StateRef xdot) { xdot.setConstant(1.0); }
StateVector zero(int n) { return StateVector::Zero(n); }

SimulationOptions short_run(double end) {
  SimulationOptions o;
  o.end_time_s = end;
  o.output_period_s = 0.0;
  return o;
}

TEST(Simulator, AStopRequestEndsTheRunThereAndKeepsWhatItHas) {
  // GIVEN ẋ = 1 crossing x ≥ 1 at t = 1, steps of at most 0.05 s, and a stop asked for at the 60th
  // solver step WHEN it runs to 10 s THEN it ends there with status interrupted, x = t at the stop,
  // the crossing if it came before, and the trace up to the stop.
  AutomatonBuilder b("stop");
  b.location("a").states({"x"}).flow(unit_speed);
  b.edge("a", "a").on("cross").when(Predicate::component_at_least("x ≥ 1", 0, 1.0));
  b.initial("a", zero(1));
  const HybridAutomaton h = b.build();
  SimulationOptions o = short_run(10.0);
  o.output_period_s = 0.1;
  o.max_step_s = 0.05;
  int calls = 0;
  o.stop_requested = [&] { return ++calls >= 60; };
  const SimulationResult r = Simulator(h, o).run();
  EXPECT_EQ(r.status, RunStatus::kInterrupted) << r.message;
  EXPECT_EQ(calls, 60);
  EXPECT_NE(r.message.find("stopped on request at t = "), std::string::npos) << r.message;
  EXPECT_GT(r.final_time_s, 0.0);
  EXPECT_LE(r.final_time_s, 60 * 0.05 + 1e-9);
  EXPECT_NEAR(r.final_state[0], r.final_time_s, 1e-9);  // x = t at the stop
  EXPECT_EQ(r.events.size(), r.final_time_s > 1.0 ? 1u : 0u);
  ASSERT_FALSE(r.trace.empty());
  EXPECT_EQ(r.trace.back().time_s, r.final_time_s);
  EXPECT_LE(r.trace.size(), static_cast<std::size_t>(r.final_time_s / 0.1) + 5);
}

TEST(Simulator, RootJustHandledIsNotFoundAgain) {
  // GIVEN ẋ = 1 and a self-loop with identity reset on the rising guard x ≥ 1
  AutomatonBuilder b("self_loop");
  b.location("a").states({"x"}).flow(unit_speed);
  b.edge("a", "a").on("cross").when(Predicate::component_at_least("x ≥ 1", 0, 1.0));
  b.initial("a", zero(1));
  const HybridAutomaton h = b.build();
  // WHEN it runs past the crossing
  const SimulationResult r = Simulator(h, short_run(3.0)).run();
  // THEN the crossing is reported once, at t = 1
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].time_s, 1.0, 1e-12);
}

// A copied or moved automaton owns its edges: Boost's adjacency_list copies its edge storage, and
// edge descriptors copied along with it would point into the source (which may be gone).
TEST(Simulator, CopiedAndMovedAutomataKeepTheirOwnEdges) {
  std::optional<HybridAutomaton> copy;
  std::optional<HybridAutomaton> moved;
  {
    AutomatonBuilder b("copied");
    b.location("a").states({"x"}).flow(unit_speed);
    b.location("b").states({"x"}).flow(unit_speed).terminal();
    b.edge("a", "b").on("go").when(Predicate::component_at_least("x ≥ 1", 0, 1.0)).priority(2);
    b.initial("a", zero(1));
    HybridAutomaton original = b.build();
    copy.emplace(original);
    HybridAutomaton temporary = original;
    moved.emplace(std::move(temporary));
  }  // the original and the temporary are gone
  for (const HybridAutomaton* h : {&*copy, &*moved}) {
    EXPECT_EQ(h->edge(0).label, "go");
    EXPECT_EQ(h->edge(0).priority, 2);
    const SimulationResult r = Simulator(*h, short_run(3.0)).run();
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_NEAR(r.events[0].time_s, 1.0, 1e-10);
  }
  HybridAutomaton assigned = *copy;
  assigned = *moved;
  EXPECT_EQ(assigned.edge(0).label, "go");
  EXPECT_EQ(assigned.location(assigned.target(0)).name, "b");
}

// The fixed-point Adams method integrates a non-stiff flow like the Newton-based methods.
TEST(Simulator, FixedPointAdamsLocatesTheSameCrossing) {
  AutomatonBuilder b("fixed_point");
  b.location("a").states({"x", "v"}).flow([](double, ConstStateRef x, StateRef xdot) { xdot << x[1], -9.81; });
  b.location("b").states({"x", "v"}).flow(unit_speed).terminal();
  b.edge("a", "b").on("ground").when(Predicate::component_at_most("x ≤ 0", 0, 0.0));
  StateVector x0(2);
  x0 << 10.0, 0.0;
  b.initial("a", x0);
  const HybridAutomaton h = b.build();
  SimulationOptions o = short_run(3.0);
  o.integrator = Integrator::kAdamsFixedPoint;
  const SimulationResult r = Simulator(h, o).run();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].time_s, std::sqrt(2.0 * 10.0 / 9.81), 1e-7);
  EXPECT_EQ(r.statistics.jacobian_evaluations, 0);
}

TEST(Simulator, GuardFiresWhenTheLastConjunctBecomesTrue) {
  AutomatonBuilder b("conjunction");
  b.location("a").states({"x", "y"}).flow([](double, ConstStateRef, StateRef xdot) { xdot << 1.0, 0.5; });
  b.location("b").states({"x", "y"}).flow(unit_speed).terminal();
  b.edge("a", "b").on("both").when(Predicate::component_at_least("x ≥ 1", 0, 1.0) &&
                                   Predicate::component_at_least("y ≥ 1", 1, 1.0));
  b.initial("a", zero(2));
  const SimulationResult r = Simulator(b.build(), short_run(5.0)).run();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].time_s, 2.0, 1e-10);  // x crossed at 1 (y = 0.5), y crosses at 2
}

TEST(Simulator, HighestPriorityWinsAndTiesAreCounted) {
  AutomatonBuilder b("priorities");
  b.location("a").states({"x"}).flow(unit_speed);
  b.location("low").states({"x"}).flow(unit_speed).terminal();
  b.location("high").states({"x"}).flow(unit_speed).terminal();
  b.edge("a", "low").on("low").when(Predicate::component_at_least("x ≥ 1", 0, 1.0)).priority(1);
  b.edge("a", "high").on("high").when(Predicate::component_at_least("x ≥ 1", 0, 1.0)).priority(3);
  b.initial("a", zero(1));
  const HybridAutomaton h = b.build();
  const SimulationResult r = Simulator(h, short_run(2.0)).run();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].label, "high");
  EXPECT_EQ(r.statistics.nondeterministic_choices, 0);

  AutomatonBuilder tie("tie");
  tie.location("a").states({"x"}).flow(unit_speed);
  tie.location("b").states({"x"}).flow(unit_speed).terminal();
  tie.edge("a", "b").on("first").when(Predicate::component_at_least("x ≥ 1", 0, 1.0));
  tie.edge("a", "b").on("second").when(Predicate::component_at_least("x ≥ 1", 0, 1.0));
  tie.initial("a", zero(1));
  const SimulationResult rt = Simulator(tie.build(), short_run(2.0)).run();
  ASSERT_EQ(rt.events.size(), 1u);
  EXPECT_EQ(rt.events[0].label, "first");
  EXPECT_EQ(rt.statistics.nondeterministic_choices, 1);
}

TEST(Simulator, UrgentEdgesFireAtTheSameInstantInOrder) {
  AutomatonBuilder b("chain");
  b.location("a").states({"x"}).flow(unit_speed);
  b.location("b").states({"x"}).flow(unit_speed);
  b.location("c").states({"x"}).flow(unit_speed).terminal();
  b.edge("a", "b").on("ab").when(Predicate::component_at_least("x ≥ 1", 0, 1.0));
  b.edge("b", "c").on("bc").urgent();
  b.initial("a", zero(1));
  const SimulationResult r = Simulator(b.build(), short_run(2.0)).run();
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[0].time_s, r.events[1].time_s);
  EXPECT_EQ(r.events[0].iteration, 0);
  EXPECT_EQ(r.events[1].iteration, 1);
  EXPECT_EQ(r.events[1].label, "bc");
}

TEST(Simulator, UrgentCycleHitsTheEventIterationBoundWithTheLocationsNamed) {
  AutomatonBuilder b("ping_pong");
  b.location("ping").states({"x"}).flow(unit_speed);
  b.location("pong").states({"x"}).flow(unit_speed);
  b.edge("ping", "pong").on("hit").urgent();
  b.edge("pong", "ping").on("back").urgent();
  b.initial("ping", zero(1));
  SimulationOptions o = short_run(1.0);
  o.max_event_iterations = 5;
  const SimulationResult r = Simulator(b.build(), o).run();
  ASSERT_EQ(r.status, RunStatus::kEventIterationLimit) << r.message;
  EXPECT_NE(r.message.find("ping → pong → ping"), std::string::npos) << r.message;
  EXPECT_EQ(r.events.size(), 5u);
}

TEST(Simulator, InvariantExitWithoutEnabledEdgeStopsWithLocationTimeAndState) {
  AutomatonBuilder b("leaky");
  b.location("bounded").states({"x"}).flow(unit_speed).invariant(Predicate::component_at_most("x ≤ 1", 0, 1.0));
  b.initial("bounded", zero(1));
  const SimulationResult r = Simulator(b.build(), short_run(3.0)).run();
  ASSERT_EQ(r.status, RunStatus::kInvariantViolation);
  EXPECT_NEAR(r.final_time_s, 1.0, 1e-10);
  EXPECT_NE(r.message.find("location 'bounded' left its invariant 'x ≤ 1'"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("at t = 1"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("state [1"), std::string::npos) << r.message;
  // The trace is complete up to the failure.
  EXPECT_EQ(r.trace.back().kind, SampleKind::kFinal);
  EXPECT_NEAR(r.trace.back().time_s, 1.0, 1e-10);
}

TEST(Simulator, InvariantExitFiresAnEnabledTimeoutEdge) {
  // A timer τ with invariant τ ≤ 2 and an always-true edge: the edge fires when the invariant ends.
  AutomatonBuilder b("timeout");
  b.location("waiting").states({"tau"}).flow(unit_speed).invariant(Predicate::component_at_most("τ ≤ 2", 0, 2.0));
  b.location("done").states({"tau"}).flow(unit_speed).terminal();
  b.edge("waiting", "done").on("timeout");
  b.initial("waiting", zero(1));
  const SimulationResult r = Simulator(b.build(), short_run(5.0)).run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].time_s, 2.0, 1e-10);
}

TEST(Simulator, EnteringALocationOutsideItsInvariantIsAnError) {
  AutomatonBuilder b("bad_entry");
  b.location("a").states({"x"}).flow(unit_speed);
  b.location("b").states({"x"}).flow(unit_speed).invariant(Predicate::component_at_most("x ≤ 0.5", 0, 0.5));
  b.edge("a", "b").on("go").when(Predicate::component_at_least("x ≥ 1", 0, 1.0));
  b.initial("a", zero(1));
  const SimulationResult r = Simulator(b.build(), short_run(3.0)).run();
  ASSERT_EQ(r.status, RunStatus::kInvariantViolation);
  EXPECT_NE(r.message.find("location 'b' was entered outside its invariant"), std::string::npos) << r.message;
}

TEST(Simulator, TimeEventsAreHitExactly) {
  std::vector<double> ticks;
  AutomatonBuilder b("clock");
  b.location("a").states({"x"}).flow(unit_speed);
  b.every(
      "tick", 0.1, [&ticks](double t, LocationId, StateRef, StateRef) { ticks.push_back(t); }, 0.05);
  b.initial("a", zero(1));
  const SimulationResult r = Simulator(b.build(), short_run(1.0)).run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  ASSERT_EQ(ticks.size(), 10u);  // 0.05, 0.15, …, 0.95
  for (std::size_t k = 0; k < ticks.size(); ++k) EXPECT_EQ(ticks[k], 0.05 + static_cast<double>(k) * 0.1);
  EXPECT_EQ(r.statistics.time_events, 10);
}

TEST(Simulator, SampledControllerMatchesTheDiscreteClosedForm) {
  // ẋ = u with u held between ticks and u ← −x at every tick T: x_{k+1} = (1 − T) x_k exactly.
  const double period = 0.1;
  AutomatonBuilder b("zero_order_hold");
  b.location("a").states({"x"}).flow([](double, ConstStateRef, ConstStateRef u, StateRef xdot) { xdot[0] = u[0]; });
  b.discrete({"u"}, StateVector::Zero(1));
  b.every("control", period, [](double, LocationId, StateRef x, StateRef u) { u[0] = -x[0]; });
  b.initial("a", StateVector::Ones(1));
  // Ticks at 0, 0.1, …, 0.9 (a tick at end_time is not processed).
  const SimulationResult r = Simulator(b.build(), short_run(1.0)).run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_EQ(r.statistics.time_events, 10);
  EXPECT_NEAR(r.final_state[0], std::pow(1.0 - period, 10), 1e-12);
  EXPECT_NEAR(r.final_discrete[0], -std::pow(1.0 - period, 9), 1e-12);
}

TEST(Simulator, ExceptionsInFlowsStopTheRunWithAModelError) {
  AutomatonBuilder b("throwing");
  b.location("a").states({"x"}).flow([](double t, ConstStateRef, StateRef xdot) {
    if (t > 0.5) throw std::runtime_error("flow undefined after 0.5 s");
    xdot[0] = 1.0;
  });
  b.initial("a", zero(1));
  const SimulationResult r = Simulator(b.build(), short_run(1.0)).run();
  ASSERT_EQ(r.status, RunStatus::kModelError);
  EXPECT_NE(r.message.find("flow undefined after 0.5 s"), std::string::npos) << r.message;
}

TEST(Simulator, ResetErrorsAreReportedWithTheEdge) {
  AutomatonBuilder b("bad_reset");
  b.location("a").states({"x"}).flow(unit_speed);
  b.edge("a", "a")
      .on("explode")
      .when(Predicate::component_at_least("x ≥ 1", 0, 1.0))
      .reset([](double, ConstStateRef x) {
        if (x[0] > 0.5) throw std::domain_error("cannot reset beyond 0.5");
        return StateVector(x);
      });
  b.initial("a", zero(1));
  const SimulationResult r = Simulator(b.build(), short_run(2.0)).run();
  ASSERT_EQ(r.status, RunStatus::kResetError);
  EXPECT_NE(r.message.find("explode (a → a)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("cannot reset beyond 0.5"), std::string::npos) << r.message;
}

TEST(Simulator, OutputSamplesComeAtTheOutputRateAndEventsCarryExactStates) {
  AutomatonBuilder b("ramp");
  b.location("a").states({"x"}).flow(unit_speed);
  b.edge("a", "a").on("wrap").when(Predicate::component_at_least("x ≥ 1", 0, 1.0)).reset([](double, ConstStateRef) {
    return StateVector::Zero(1).eval();
  });
  b.initial("a", zero(1));
  SimulationOptions o = short_run(2.5);
  o.output_period_s = 0.25;
  const SimulationResult r = Simulator(b.build(), o).run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  ASSERT_EQ(r.events.size(), 2u);
  int outputs = 0;
  for (const auto& s : r.trace) {
    if (s.kind != SampleKind::kOutput) continue;
    ++outputs;
    // x(t) = t − ⌊t⌋ (sawtooth); at the wrap instants the dense output is the pre-jump value 1.
    const double expected = s.time_s - std::floor(s.time_s);
    const double alt = expected == 0.0 ? 1.0 : expected;
    EXPECT_TRUE(std::abs(s.state[0] - expected) < 1e-9 || std::abs(s.state[0] - alt) < 1e-9)
        << "t = " << s.time_s << " x = " << s.state[0];
  }
  EXPECT_EQ(outputs, 10);  // 0.25 … 2.5
  EXPECT_NEAR(r.events[0].pre_state[0], 1.0, 1e-12);
  EXPECT_EQ(r.events[0].post_state[0], 0.0);
}

TEST(Simulator, RunContinuesFromAContext) {
  AutomatonBuilder b("ramp");
  b.location("a").states({"x"}).flow(unit_speed);
  b.initial("a", zero(1));
  const HybridAutomaton h = b.build();
  ExecutionContext context = ExecutionContext::initial(h, 7);
  SimulationOptions o = short_run(1.0);
  (void)Simulator(h, o).run(context);
  EXPECT_NEAR(context.time_s, 1.0, 1e-15);
  o.end_time_s = 2.0;
  const SimulationResult r = Simulator(h, o).run(context);
  EXPECT_NEAR(r.final_state[0], 2.0, 1e-9);
  EXPECT_EQ(context.seed, 7u);
}

TEST(Simulator, RejectsBadOptionsByName) {
  AutomatonBuilder b("ramp");
  b.location("a").states({"x"}).flow(unit_speed);
  b.initial("a", zero(1));
  const HybridAutomaton h = b.build();
  SimulationOptions o;
  o.relative_tolerance = 0.0;
  try {
    (void)Simulator(h, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("relative_tolerance"), std::string::npos);
  }
  SimulationOptions s;
  s.guard_semantics = GuardSemantics::kSampled;
  s.sample_period_s = 0.0;
  EXPECT_THROW((void)Simulator(h, s), std::invalid_argument);
}

TEST(Simulator, SolverFailureIsReportedNotThrown) {
  // ẋ = x² from 1 blows up at t = 1.
  AutomatonBuilder b("blow_up");
  b.location("a").states({"x"}).flow([](double, ConstStateRef x, StateRef xdot) { xdot[0] = x[0] * x[0]; });
  b.initial("a", StateVector::Ones(1));
  const SimulationResult r = Simulator(b.build(), short_run(2.0)).run();
  ASSERT_EQ(r.status, RunStatus::kSolverFailure);
  EXPECT_NE(r.message.find("CVode failed"), std::string::npos) << r.message;
  EXPECT_LT(r.final_time_s, 1.0 + 1e-3);
}

}  // namespace
}  // namespace trady

namespace trady {
namespace {

TEST(Simulator, TimeEventsDrawFromTheRunsOwnSeededStream) {
  // A random walk kicked at every tick: the same seed gives the same run, another seed another.
  AutomatonBuilder b("random_walk");
  b.location("a").states({"x"}).flow([](double, ConstStateRef, StateRef xdot) { xdot[0] = 0.0; });
  b.every("kick", 0.1, [](Tick& tick) {
    std::normal_distribution<double> kick(0.0, 1.0);
    tick.state[0] += kick(tick.random);
  });
  b.initial("a", StateVector::Zero(1));
  const HybridAutomaton h = b.build();
  SimulationOptions o;
  o.end_time_s = 1.0;
  o.output_period_s = 0.0;
  const Simulator sim(h, o);
  auto final_x = [&](std::uint64_t seed) {
    ExecutionContext c = ExecutionContext::initial(h, seed);
    return sim.run(c).final_state[0];
  };
  EXPECT_EQ(final_x(42), final_x(42));
  EXPECT_NE(final_x(42), final_x(43));
}

}  // namespace
}  // namespace trady

namespace trady {
namespace {

TEST(Simulator, AnUrgentEdgeMadeTrueByATimeEventFiresAtThatTick) {
  // A counter d incremented every 0.25 s; the urgent edge "done" requires d ≥ 3 (a state copy).
  AutomatonBuilder b("counter");
  b.location("counting").states({"c"}).flow([](double, ConstStateRef, StateRef xdot) { xdot[0] = 0.0; });
  b.location("done").states({"c"}).flow([](double, ConstStateRef, StateRef xdot) { xdot[0] = 0.0; }).terminal();
  b.edge("counting", "done").on("enough").urgent().when(Predicate::component_at_least("c ≥ 3", 0, 3.0));
  b.every(
      "count", 0.25, [](double, LocationId, StateRef x, StateRef) { x[0] += 1.0; }, 0.25);
  b.initial("counting", StateVector::Zero(1));
  SimulationOptions o;
  o.end_time_s = 2.0;
  o.output_period_s = 0.0;
  const SimulationResult r = Simulator(b.build(), o).run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].time_s, 0.75);
}

}  // namespace
}  // namespace trady

namespace trady {
namespace {

TEST(Simulator, EachRunGetsItsOwnAbstractState) {
  // A controller memory (here a tick counter in a struct) lives in the run's context, not in the
  // automaton: two runs of one automaton do not share it.
  struct Memory {
    int ticks = 0;
  };
  AutomatonBuilder b("memory");
  b.location("a").states({"x"}).flow([](double, ConstStateRef, StateRef xdot) { xdot[0] = 0.0; });
  b.abstract_state([] { return std::any(Memory{}); });
  b.every("tick", 0.1, [](Tick& tick) {
    auto& memory = std::any_cast<Memory&>(tick.abstract_state);
    tick.state[0] = ++memory.ticks;
  });
  b.initial("a", StateVector::Zero(1));
  const HybridAutomaton h = b.build();
  SimulationOptions o;
  o.end_time_s = 1.0;
  o.output_period_s = 0.0;
  ExecutionContext first = ExecutionContext::initial(h);
  ExecutionContext second = ExecutionContext::initial(h);
  EXPECT_EQ(Simulator(h, o).run(first).final_state[0], 10.0);
  EXPECT_EQ(Simulator(h, o).run(second).final_state[0], 10.0);
  EXPECT_EQ(std::any_cast<Memory&>(first.abstract_state).ticks, 10);
}

}  // namespace
}  // namespace trady

namespace trady {
namespace {

TEST(Simulator, TickWithinRoundingOfTheEndTimeIsReachedWithoutASolverFailure) {
  // 2400 ticks of a period a little under 1/120 s: the last lands 7e-15 s before end_time_s = 20,
  // closer than CVODE can step (CV_TOO_CLOSE).
  AutomatonBuilder b("fine_clock");
  b.location("a").states({"x"}).flow([](double, ConstStateRef, StateRef xdot) { xdot[0] = 1.0; });
  b.every("tick", 0.00833333333333333, [](double, LocationId, StateRef, StateRef) {});  // 1/120 rounded down
  b.initial("a", StateVector::Zero(1));
  SimulationOptions o;
  o.end_time_s = 20.0;
  o.output_period_s = 0.5;
  const SimulationResult r = Simulator(b.build(), o).run();
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_NEAR(r.final_state[0], 20.0, 1e-8);
  EXPECT_EQ(r.final_time_s, 20.0);
}

// Entering an invariant's boundary with the flow pointing out is a violation at that instant, in
// both guard semantics (closed form: ẋ = −x from 1 crosses 1/e at t = 1).
TEST(Simulator, EnteringAnInvariantBoundaryWithTheFlowOutStopsAtThatInstant) {
  const double boundary = std::exp(-1.0);
  AutomatonBuilder b("decay");
  b.location("decaying").states({"x"}).flow([](double, ConstStateRef x, StateRef xdot) { xdot[0] = -x[0]; });
  // Held above 1/e, but still decaying: the flow leaves the invariant from its boundary at once.
  b.location("held")
      .states({"x"})
      .flow([](double, ConstStateRef x, StateRef xdot) { xdot[0] = -x[0]; })
      .invariant(Predicate::component_at_least("x ≥ 1/e", 0, boundary));
  b.edge("decaying", "held").on("reach").when(Predicate::component_at_most("x ≤ 1/e", 0, boundary));
  b.initial("decaying", StateVector::Constant(1, 1.0));
  const HybridAutomaton h = b.build();
  SimulationOptions o = short_run(3.0);
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  const SimulationResult r = Simulator(h, o).run();
  ASSERT_EQ(r.status, RunStatus::kInvariantViolation) << r.message;
  EXPECT_NE(r.message.find("is left from the boundary of its invariant"), std::string::npos) << r.message;
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].time_s, 1.0, 1e-8);
  EXPECT_NEAR(r.final_time_s, 1.0, 1e-8);  // stopped there, not at the end time
  EXPECT_EQ(h.location(r.final_location).name, "held");

  // Sampled at 0.1 s: the guard is seen at t = 1.1 (x < 1/e), the location entered outside.
  o.guard_semantics = GuardSemantics::kSampled;
  o.sample_period_s = 0.1;
  const SimulationResult s = Simulator(h, o).run();
  ASSERT_EQ(s.status, RunStatus::kInvariantViolation) << s.message;
  EXPECT_NEAR(s.final_time_s, 1.1, 1e-12);
}

TEST(Simulator, StartingOnAnInvariantBoundaryWithTheFlowOutStopsAtTheStart) {
  // ẋ = −x from x = 1 with the invariant x ≥ 1: on the boundary, leaving, no edge.
  AutomatonBuilder b("start");
  b.location("a")
      .states({"x"})
      .flow([](double, ConstStateRef x, StateRef xdot) { xdot[0] = -x[0]; })
      .invariant(Predicate::component_at_least("x ≥ 1", 0, 1.0));
  b.initial("a", StateVector::Constant(1, 1.0));
  const HybridAutomaton h = b.build();
  for (GuardSemantics semantics : {GuardSemantics::kContinuous, GuardSemantics::kSampled}) {
    SimulationOptions o = short_run(1.0);
    o.guard_semantics = semantics;
    const SimulationResult r = Simulator(h, o).run();
    EXPECT_EQ(r.status, RunStatus::kInvariantViolation) << r.message;
    EXPECT_EQ(r.final_time_s, 0.0);
    EXPECT_DOUBLE_EQ(r.final_state[0], 1.0);
  }
  // The same start with the flow pointing in (ẋ = +x) runs to the end.
  AutomatonBuilder in("start_in");
  in.location("a")
      .states({"x"})
      .flow([](double, ConstStateRef x, StateRef xdot) { xdot[0] = x[0]; })
      .invariant(Predicate::component_at_least("x ≥ 1", 0, 1.0));
  in.initial("a", StateVector::Constant(1, 1.0));
  const SimulationResult ok = Simulator(in.build(), short_run(1.0)).run();
  EXPECT_EQ(ok.status, RunStatus::kCompleted) << ok.message;
  EXPECT_NEAR(ok.final_state[0], std::exp(1.0), 1e-5);
}

TEST(Simulator, TwoGuardsCrossingWithinRoundingInDifferentReturnsEarnAWarning) {
  // GIVEN ẋ = 1 and two guards 5e-13 s apart in consecutive locations (root hysteresis off, so the
  // second is not shifted onto zero at the first jump and is located in a solver return of its own)
  AutomatonBuilder b("rounding");
  b.location("a").states({"x"}).flow(unit_speed);
  b.location("b").states({"x"}).flow(unit_speed);
  b.location("c").states({"x"}).flow(unit_speed);
  b.edge("a", "b").on("first").when(Predicate::component_at_least("x ≥ 0.5", 0, 0.5));
  b.edge("b", "c").on("second").when(Predicate::component_at_least("x ≥ 0.5 + 5e-13", 0, 0.5 + 5e-13));
  b.initial("a", zero(1));
  SimulationOptions o = short_run(1.0);
  o.root_hysteresis = 0.0;
  o.relative_tolerance = 1e-12;
  o.absolute_tolerance = 1e-14;
  const SimulationResult r = Simulator(b.build(), o).run();
  ASSERT_EQ(r.events.size(), 2u) << r.message;
  // THEN the run says that rounding, not the model, ordered them
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].kind, "rounding_tie");
  EXPECT_NE(r.warnings[0].message.find("first (a → b)"), std::string::npos) << r.warnings[0].message;
  EXPECT_NE(r.warnings[0].message.find("second (b → c)"), std::string::npos) << r.warnings[0].message;
}

}  // namespace
}  // namespace trady

namespace trady {
namespace {

// A sampled controller on a nonlinear plant (ẋ = u − x³, u ← 1 − x every 0.05 s), with ARKODE's
// Dormand–Prince: run in segments of one sample period with one SolverCarry, it takes the steps of
// one run bit for bit; without a carry each segment starts a fresh integrator and the steps differ.
HybridAutomaton controlled_cubic() {
  AutomatonBuilder b("controlled_cubic");
  b.location("a").states({"x"}).flow(
      [](double, ConstStateRef x, ConstStateRef u, StateRef xdot) { xdot[0] = u[0] - x[0] * x[0] * x[0]; });
  b.discrete({"u"}, StateVector::Zero(1));
  b.every("control", 0.05, [](double, LocationId, StateRef x, StateRef u) { u[0] = 1.0 - x[0]; });
  b.initial("a", StateVector::Constant(1, 2.0));
  return b.build();
}

SimulationOptions erk_options(double end_s) {
  SimulationOptions o;
  o.integrator = Integrator::kErkDormandPrince;
  o.relative_tolerance = 1e-6;
  o.absolute_tolerance = 1e-9;
  o.end_time_s = end_s;
  o.output_period_s = 0.0;
  return o;
}

TEST(SolverCarry, SegmentsWithOneCarryTakeTheStepsOfOneRun) {
  const HybridAutomaton h = controlled_cubic();
  ExecutionContext whole = ExecutionContext::initial(h);
  const SimulationResult one = Simulator(h, erk_options(2.0)).run(whole);
  ASSERT_EQ(one.status, RunStatus::kCompleted) << one.message;

  ExecutionContext carried = ExecutionContext::initial(h);
  ExecutionContext fresh = ExecutionContext::initial(h);
  SolverCarry carry;
  long carried_steps = 0;
  for (int k = 1; k <= 40; ++k) {
    const SimulationOptions o = erk_options(0.05 * k);
    const SimulationResult a = Simulator(h, o).run(carried, {}, carry);
    const SimulationResult b = Simulator(h, o).run(fresh);
    ASSERT_EQ(a.status, RunStatus::kCompleted) << a.message;
    ASSERT_EQ(b.status, RunStatus::kCompleted) << b.message;
    carried_steps += a.statistics.steps;
  }
  EXPECT_EQ(carried.state[0], whole.state[0]) << "carried " << carried.state[0] << ", one run " << whole.state[0];
  EXPECT_EQ(carried.discrete[0], whole.discrete[0]);
  EXPECT_EQ(carried_steps, one.statistics.steps);  // each step counted once, in the segment that took it
  EXPECT_NE(fresh.state[0], whole.state[0]) << "a fresh integrator per segment should take other steps";
  EXPECT_NEAR(fresh.state[0], whole.state[0], 1e-5);
}

TEST(SolverCarry, ACarryOfAnotherIntegratorIsDiscarded) {
  const HybridAutomaton h = controlled_cubic();
  ExecutionContext c = ExecutionContext::initial(h);
  SolverCarry carry;
  ASSERT_EQ(Simulator(h, erk_options(0.5)).run(c, {}, carry).status, RunStatus::kCompleted);
  SimulationOptions bdf = erk_options(1.0);
  bdf.integrator = Integrator::kBdf;
  const SimulationResult r = Simulator(h, bdf).run(c, {}, carry);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_GT(r.statistics.jacobian_evaluations + r.statistics.nonlinear_iterations, 0);  // CVODE BDF ran
}

}  // namespace
}  // namespace trady
