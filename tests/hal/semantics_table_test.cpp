// One table of cases, one per rule of the discrete semantics (docs/architecture.md, "Event
// semantics"), run against every driver: the Simulator in continuous and in sampled guard
// semantics, and the HAL's AutomatonExecutor (sampled, on a FlowWorld). Each case states its
// expected jumps from the model's closed form (ẋ = 1 from x = 0, so x = t); the executor must
// moreover take exactly the simulator's sampled jumps, bit for bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "trady/automata/builder.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/hal/automaton_executor.hpp"
#include "trady/hal/clocks.hpp"
#include "trady/hal/flow_world.hpp"

namespace trady {
namespace {

constexpr double kSamplePeriod = 0.1;

void unit_speed(double, ConstStateRef, StateRef xdot) {
  xdot.setZero();
  xdot[0] = 1.0;
}
void backwards(double, ConstStateRef, StateRef xdot) {
  xdot.setZero();
  xdot[0] = -1.0;
}
StateVector zero(int n) { return StateVector::Zero(n); }
Predicate at_least(double v) { return Predicate::component_at_least("x ≥ " + std::to_string(v), 0, v); }
Predicate at_most(double v) { return Predicate::component_at_most("x ≤ " + std::to_string(v), 0, v); }
StateVector constant(double v) { return StateVector::Constant(1, v); }

struct Jump {
  std::string label;
  double time_s;
};

struct Expected {
  RunStatus status = RunStatus::kCompleted;
  std::vector<Jump> jumps;
  std::string final_location;         ///< empty: not checked
  std::vector<std::string> warnings;  ///< kinds, in order
  std::string message_contains;       ///< for a stopped run
  bool jumps_checked = true;          ///< false: the jumps before the stop are not listed
};

struct Case {
  std::string rule;
  std::function<HybridAutomaton()> make;
  double end_time_s = 1.0;
  Expected continuous;
  Expected sampled;  ///< the simulator in sampled semantics and the executor
  InputTimeline inputs = {};
};

std::vector<Case> cases() {
  std::vector<Case> table;
  table.push_back({"a guard crossing fires its edge",
                   [] {
                     AutomatonBuilder b("crossing");
                     b.location("a").states({"x"}).flow(unit_speed);
                     b.location("b").states({"x"}).flow(unit_speed);
                     b.edge("a", "b").on("go").when(at_least(0.25));
                     b.initial("a", zero(1));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kCompleted, {{"go", 0.25}}, "b", {}, ""},
                   {RunStatus::kCompleted, {{"go", 0.3}}, "b", {}, ""}});
  table.push_back({"the highest priority wins",
                   [] {
                     AutomatonBuilder b("priority");
                     b.location("a").states({"x"}).flow(unit_speed);
                     b.location("b").states({"x"}).flow(unit_speed);
                     b.location("c").states({"x"}).flow(unit_speed);
                     b.edge("a", "b").on("low").when(at_least(0.25)).priority(1);
                     b.edge("a", "c").on("high").when(at_least(0.25)).priority(2);
                     b.initial("a", zero(1));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kCompleted, {{"high", 0.25}}, "c", {}, ""},
                   {RunStatus::kCompleted, {{"high", 0.3}}, "c", {}, ""}});
  table.push_back({"declaration order breaks a tie, counted and warned",
                   [] {
                     AutomatonBuilder b("tie");
                     b.location("a").states({"x"}).flow(unit_speed);
                     b.location("b").states({"x"}).flow(unit_speed);
                     b.location("c").states({"x"}).flow(unit_speed);
                     b.edge("a", "b").on("first").when(at_least(0.25));
                     b.edge("a", "c").on("second").when(at_least(0.25));
                     b.initial("a", zero(1));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kCompleted, {{"first", 0.25}}, "b", {"nondeterministic_choice"}, ""},
                   {RunStatus::kCompleted, {{"first", 0.3}}, "b", {"nondeterministic_choice"}, ""}});
  table.push_back({"a reset may change the dimension",
                   [] {
                     AutomatonBuilder b("merge");
                     b.location("two").states({"x", "y"}).flow(unit_speed);
                     b.location("one").states({"s"}).flow(unit_speed);
                     b.edge("two", "one").on("merge").when(at_least(0.25)).reset([](double, ConstStateRef x) {
                       return StateVector::Constant(1, x[0] + x[1]);
                     });
                     StateVector x0(2);
                     x0 << 0.0, 5.0;
                     b.initial("two", x0);
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kCompleted, {{"merge", 0.25}}, "one", {}, ""},
                   {RunStatus::kCompleted, {{"merge", 0.3}}, "one", {}, ""}});
  table.push_back({"a jump emits the edge's actions, then the target's entry actions",
                   [] {
                     AutomatonBuilder b("actions");
                     b.location("a").states({"x"}).flow(unit_speed);
                     b.location("b").states({"x"}).flow(unit_speed).on_entry("arrived");
                     b.edge("a", "b").on("go").when(at_least(0.25)).action("leave");
                     b.action("leave", "the edge's command").action("arrived", "the entry command");
                     b.initial("a", zero(1));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kCompleted, {{"go", 0.25}}, "b", {}, ""},
                   {RunStatus::kCompleted, {{"go", 0.3}}, "b", {}, ""}});
  table.push_back({"urgent edges settle at the same instant",
                   [] {
                     AutomatonBuilder b("settle");
                     b.location("a").states({"x"}).flow(unit_speed);
                     b.location("b").states({"x"}).flow(unit_speed);
                     b.location("c").states({"x"}).flow(unit_speed);
                     b.edge("a", "b").on("go").when(at_least(0.25));
                     b.edge("b", "c").on("on").urgent();
                     b.initial("a", zero(1));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kCompleted, {{"go", 0.25}, {"on", 0.25}}, "c", {}, ""},
                   {RunStatus::kCompleted, {{"go", 0.3}, {"on", 0.3}}, "c", {}, ""}});
  table.push_back({"an urgent cycle is bounded per instant",
                   [] {
                     AutomatonBuilder b("cycle");
                     b.location("a").states({"x"}).flow(unit_speed);
                     b.location("b").states({"x"}).flow(unit_speed);
                     b.location("c").states({"x"}).flow(unit_speed);
                     b.edge("a", "b").on("go").when(at_least(0.25));
                     b.edge("b", "c").on("there").urgent();
                     b.edge("c", "b").on("back").urgent();
                     b.initial("a", zero(1));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kEventIterationLimit, {}, "", {}, "max_event_iterations", false},
                   {RunStatus::kEventIterationLimit, {}, "", {}, "max_event_iterations", false}});
  table.push_back({"an invariant left with no enabled edge stops the run",
                   [] {
                     AutomatonBuilder b("left");
                     b.location("a").states({"x"}).flow(unit_speed).invariant(at_most(0.25));
                     b.initial("a", zero(1));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kInvariantViolation, {}, "a", {}, "left its invariant"},
                   {RunStatus::kInvariantViolation, {}, "a", {}, "was found outside its invariant"}});
  table.push_back({"an invariant being left makes every enabled edge eligible",
                   [] {
                     AutomatonBuilder b("exit");
                     b.location("a").states({"x"}).flow(unit_speed).invariant(at_most(0.55));
                     b.location("b").states({"x"}).flow(unit_speed);
                     b.edge("a", "b").on("exit");  // trivially true, not urgent: no root function
                     b.initial("a", zero(1));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kCompleted, {{"exit", 0.55}}, "b", {}, ""},
                   // level-triggered: the first sample fires any enabled edge
                   {RunStatus::kCompleted, {{"exit", 0.0}}, "b", {}, ""}});
  table.push_back({"a location entered outside its invariant stops the run",
                   [] {
                     AutomatonBuilder b("entered");
                     b.location("a").states({"x"}).flow(unit_speed);
                     b.location("b").states({"x"}).flow(unit_speed).invariant(at_most(0.1));
                     b.edge("a", "b").on("go").when(at_least(0.25));
                     b.initial("a", zero(1));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kInvariantViolation, {{"go", 0.25}}, "b", {}, "was entered outside its invariant"},
                   {RunStatus::kInvariantViolation, {{"go", 0.3}}, "b", {}, "was entered outside its invariant"}});
  table.push_back(
      {"a location entered on its invariant's boundary, flow pointing out, stops the run",
       [] {
         AutomatonBuilder b("boundary");
         b.location("a").states({"x"}).flow(unit_speed);
         b.location("b").states({"x"}).flow(unit_speed).invariant(at_most(0.5));
         b.edge("a", "b").on("go").when(at_least(0.25)).reset([](double, ConstStateRef) { return constant(0.5); });
         b.initial("a", zero(1));
         return b.build();
       },
       1.0,
       {RunStatus::kInvariantViolation, {{"go", 0.25}}, "b", {}, "is left from the boundary of its invariant"},
       {RunStatus::kInvariantViolation, {{"go", 0.3}}, "b", {}, "is left from the boundary of its invariant"}});
  table.push_back(
      {"leaving from the boundary takes an enabled edge instead",
       [] {
         AutomatonBuilder b("boundary_exit");
         b.location("a").states({"x"}).flow(unit_speed);
         b.location("b").states({"x"}).flow(unit_speed).invariant(at_most(0.5));
         b.location("c").states({"x"}).flow(unit_speed);
         b.edge("a", "b").on("go").when(at_least(0.25)).reset([](double, ConstStateRef) { return constant(0.5); });
         b.edge("b", "c").on("out");
         b.initial("a", zero(1));
         return b.build();
       },
       1.0,
       {RunStatus::kCompleted, {{"go", 0.25}, {"out", 0.25}}, "c", {}, ""},
       {RunStatus::kCompleted, {{"go", 0.3}, {"out", 0.3}}, "c", {}, ""}});
  table.push_back(
      {"a boundary the flow points into is no violation",
       [] {
         AutomatonBuilder b("boundary_in");
         b.location("a").states({"x"}).flow(unit_speed);
         b.location("b").states({"x"}).flow(unit_speed).invariant(at_least(0.5));
         b.edge("a", "b").on("go").when(at_least(0.25)).reset([](double, ConstStateRef) { return constant(0.5); });
         b.initial("a", zero(1));
         return b.build();
       },
       1.0,
       {RunStatus::kCompleted, {{"go", 0.25}}, "b", {}, ""},
       {RunStatus::kCompleted, {{"go", 0.3}}, "b", {}, ""}});
  table.push_back({"an initial state on the boundary, flow pointing out, stops the run at once",
                   [] {
                     AutomatonBuilder b("initial_boundary");
                     b.location("a").states({"x"}).flow(backwards).invariant(at_least(0.0));
                     b.initial("a", zero(1));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kInvariantViolation, {}, "a", {}, "is left from the boundary of its invariant"},
                   {RunStatus::kInvariantViolation, {}, "a", {}, "is left from the boundary of its invariant"}});
  table.push_back({"a time event that enables an urgent edge fires it at its tick",
                   [] {
                     AutomatonBuilder b("tick");
                     b.location("a").states({"x", "k"}).flow(unit_speed);
                     b.location("b").states({"x", "k"}).flow(unit_speed);
                     b.edge("a", "b").on("kicked").when(Predicate::component_at_least("k ≥ 1", 1, 1.0)).urgent();
                     b.every(
                         "kick", 0.2,
                         [](double t, LocationId, StateRef x, StateRef) {
                           if (t > 0.45) x[1] = 1.0;
                         },
                         0.1);
                     b.initial("a", zero(2));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kCompleted, {{"kicked", 0.5}}, "b", {}, ""},
                   {RunStatus::kCompleted, {{"kicked", 0.5}}, "b", {}, ""}});
  table.push_back({"at one instant the guard sample comes before the time events",
                   [] {
                     AutomatonBuilder b("order");
                     b.location("a").states({"x", "k"}).flow(unit_speed);
                     b.location("b").states({"x", "k"}).flow(unit_speed);
                     // not urgent: only a sample (or a crossing) fires it
                     b.edge("a", "b").on("seen").when(Predicate::component_at_least("k ≥ 1", 1, 1.0));
                     b.every(
                         "kick", 0.2,
                         [](double t, LocationId, StateRef x, StateRef) {
                           if (t > 0.45) x[1] = 2.0;
                         },
                         0.1);
                     b.initial("a", zero(2));
                     return b.build();
                   },
                   1.0,
                   // a jump of k by a time event is no crossing: the continuous semantics never fires
                   {RunStatus::kCompleted, {}, "a", {}, ""},
                   {RunStatus::kCompleted, {{"seen", 0.6}}, "b", {}, ""}});
  table.push_back({"a non-urgent guard that holds on entry earns a warning",
                   [] {
                     AutomatonBuilder b("holds_on_entry");
                     b.location("a").states({"x"}).flow(unit_speed);
                     b.location("b").states({"x"}).flow(unit_speed);
                     b.location("c").states({"x"}).flow(unit_speed);
                     b.edge("a", "b").on("go").when(at_least(0.25));
                     b.edge("b", "c").on("late").when(at_least(0.1));
                     b.initial("a", zero(1));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kCompleted, {{"go", 0.25}}, "b", {"guard_holds_on_entry"}, ""},
                   {RunStatus::kCompleted, {{"go", 0.3}, {"late", 0.4}}, "c", {}, ""}});
  table.push_back({"an input applies at its own instant and an urgent edge it enables fires there",
                   [] {
                     AutomatonBuilder b("input");
                     b.location("a").states({"x", "k"}).flow(unit_speed);
                     b.location("b").states({"x", "k"}).flow(unit_speed).on_entry("kicked");
                     b.input("kick")
                         .parameter("amount", "", 1.0, 0.0, 5.0, "what k becomes")
                         .apply([](Tick& tick, std::span<const double> args) { tick.state[1] = args[0]; });
                     b.action("kicked", "the kick arrived");
                     b.edge("a", "b").on("react").when(Predicate::component_at_least("k ≥ 1", 1, 1.0)).urgent();
                     b.initial("a", zero(2));
                     return b.build();
                   },
                   1.0,
                   {RunStatus::kCompleted, {{"react", 0.45}}, "b", {}, ""},
                   {RunStatus::kCompleted, {{"react", 0.45}}, "b", {}, ""},
                   {{0.2, "kick", {0.5}}, {0.45, "kick", {2.0}}}});
  // A discrete variable d[0] set by an input: an urgent guard reading it fires at the input's
  // instant in both semantics.
  const auto armed = [](bool urgent) {
    return [urgent] {
      AutomatonBuilder b("armed");
      b.location("a").states({"x"}).flow(unit_speed);
      b.location("b").states({"x"}).flow(unit_speed);
      b.discrete(StateLayout{}.scalar("armed", "1", "set by the arm input"), StateVector::Zero(1));
      b.input("arm").apply([](Tick& tick, std::span<const double>) { tick.discrete[0] = 1.0; });
      Predicate guard = Predicate::discrete_at_least("armed", 0, 0.5) && at_least(0.1);
      b.edge("a", "b").on("fire").when(guard).urgent(urgent);
      b.initial("a", zero(1));
      return b.build();
    };
  };
  table.push_back({"an urgent guard reading a discrete variable fires at the instant an input sets it",
                   armed(true),
                   1.0,
                   {RunStatus::kCompleted, {{"fire", 0.45}}, "b", {}, ""},
                   {RunStatus::kCompleted, {{"fire", 0.45}}, "b", {}, ""},
                   {{0.45, "arm", {}}}});
  // Non-urgent: continuous semantics sees the guard become true at the input's instant (as a
  // crossing would make it); sampled semantics at the next sample.
  table.push_back({"a non urgent guard made true by a discrete change fires then, or at the next sample",
                   armed(false),
                   1.0,
                   {RunStatus::kCompleted, {{"fire", 0.45}}, "b", {}, ""},
                   {RunStatus::kCompleted, {{"fire", 0.5}}, "b", {}, ""},
                   {{0.45, "arm", {}}}});
  return table;
}

enum class Driver { kSimulatorContinuous, kSimulatorSampled, kExecutor };

std::string driver_name(Driver d) {
  switch (d) {
    case Driver::kSimulatorContinuous:
      return "SimulatorContinuous";
    case Driver::kSimulatorSampled:
      return "SimulatorSampled";
    case Driver::kExecutor:
      return "Executor";
  }
  return "unknown";
}

SimulationOptions options_for(const Case& c, GuardSemantics semantics) {
  SimulationOptions o;
  o.end_time_s = c.end_time_s;
  o.output_period_s = 0.0;
  o.guard_semantics = semantics;
  o.sample_period_s = kSamplePeriod;
  o.max_event_iterations = 8;  // below the Zeno window's 20 jumps, so the urgent cycle meets this bound first
  return o;
}

struct Driven {
  SimulationResult record;
  std::vector<std::string> dispatched;  ///< actions the executor sent to their bindings, in order
};

Driven drive(const Case& c, const HybridAutomaton& h, Driver driver) {
  if (driver != Driver::kExecutor) {
    const auto semantics =
        driver == Driver::kSimulatorContinuous ? GuardSemantics::kContinuous : GuardSemantics::kSampled;
    return {Simulator(h, options_for(c, semantics)).run(c.inputs), {}};
  }
  hal::FlowWorld world(h, options_for(c, GuardSemantics::kSampled));
  hal::SimulatedClock clock;
  hal::AutomatonExecutorConfig config;
  config.semantics = options_for(c, GuardSemantics::kSampled);
  config.inputs = c.inputs;
  hal::AutomatonExecutor executor(h, config, world, clock);
  Driven out;
  for (const std::string& action : executor.emitted_actions()) {
    executor.bind(action, [&out](const EventRecord&, const std::string& a) {
      out.dispatched.push_back(a);
      return hal::HalStatus::kOk;
    });
  }
  hal::AutomatonExecutorReport report = executor.run();
  out.record = std::move(report.record);
  return out;
}

class SemanticsTable : public ::testing::TestWithParam<std::tuple<std::size_t, Driver>> {};

TEST_P(SemanticsTable, RuleHolds) {
  const auto [index, driver] = GetParam();
  const Case c = cases()[index];
  SCOPED_TRACE(c.rule + " — " + driver_name(driver));
  const HybridAutomaton h = c.make();
  const Expected& want = driver == Driver::kSimulatorContinuous ? c.continuous : c.sampled;
  const Driven got = drive(c, h, driver);
  const SimulationResult& r = got.record;

  EXPECT_EQ(r.status, want.status) << r.message;
  if (!want.message_contains.empty()) {
    EXPECT_NE(r.message.find(want.message_contains), std::string::npos) << r.message;
  }
  if (want.jumps_checked) {
    ASSERT_EQ(r.events.size(), want.jumps.size()) << r.message;
  }
  for (std::size_t i = 0; want.jumps_checked && i < want.jumps.size(); ++i) {
    EXPECT_EQ(r.events[i].label, want.jumps[i].label) << "jump " << i;
    EXPECT_NEAR(r.events[i].time_s, want.jumps[i].time_s, 1e-9) << "jump " << i;
  }
  if (!want.final_location.empty()) {
    EXPECT_EQ(h.location(r.final_location).name, want.final_location);
  }
  std::vector<std::string> kinds;
  for (const RunWarning& w : r.warnings) kinds.push_back(w.kind);
  EXPECT_EQ(kinds, want.warnings);

  // Jumps at one instant are numbered; actions are the edge's, then the target's entry actions.
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    const EventRecord& e = r.events[i];
    const bool same_instant = i > 0 && r.events[i - 1].time_s == e.time_s;
    EXPECT_EQ(e.iteration, same_instant ? r.events[i - 1].iteration + 1 : 0);
    std::vector<std::string> actions = h.edge(e.edge).actions;
    for (const std::string& a : h.location(e.to).entry_actions) actions.push_back(a);
    EXPECT_EQ(e.actions, actions);
    EXPECT_EQ(e.post_state.size(), h.location(e.to).dimension);
  }

  EXPECT_EQ(r.statistics.inputs, static_cast<long>(c.inputs.size()));

  if (driver == Driver::kExecutor) {
    // The executor takes the simulator's sampled jumps exactly, and sends every emitted action.
    const SimulationResult sim = drive(c, h, Driver::kSimulatorSampled).record;
    ASSERT_EQ(r.events.size(), sim.events.size());
    std::vector<std::string> emitted;
    for (std::size_t i = 0; i < sim.events.size(); ++i) {
      EXPECT_EQ(r.events[i].time_s, sim.events[i].time_s);
      EXPECT_EQ(r.events[i].edge, sim.events[i].edge);
      EXPECT_TRUE((r.events[i].pre_state.array() == sim.events[i].pre_state.array()).all()) << "jump " << i;
      EXPECT_TRUE((r.events[i].post_state.array() == sim.events[i].post_state.array()).all()) << "jump " << i;
      for (const std::string& a : sim.events[i].actions) emitted.push_back(a);
    }
    EXPECT_EQ(got.dispatched, emitted);
    EXPECT_EQ(r.status, sim.status);
    EXPECT_EQ(r.statistics.nondeterministic_choices, sim.statistics.nondeterministic_choices);
    if (r.status == RunStatus::kCompleted) {
      EXPECT_EQ(r.final_time_s, sim.final_time_s);
      EXPECT_TRUE((r.final_state.array() == sim.final_state.array()).all());
    }
  }
}

std::string case_name(const ::testing::TestParamInfo<SemanticsTable::ParamType>& info) {
  std::string rule = cases()[std::get<0>(info.param)].rule;
  std::string name;
  bool upper = true;
  for (char ch : rule) {
    if (std::isalnum(static_cast<unsigned char>(ch))) {
      name += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
      upper = false;
    } else {
      upper = true;
    }
  }
  return name + "_" + driver_name(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(AllDrivers, SemanticsTable,
                         ::testing::Combine(::testing::Range<std::size_t>(0, cases().size()),
                                            ::testing::Values(Driver::kSimulatorContinuous, Driver::kSimulatorSampled,
                                                              Driver::kExecutor)),
                         case_name);

TEST(AutomatonExecutor, RefusesToArmWithAnUnboundAction) {
  // GIVEN an automaton whose jump emits "release" and an executor with nothing bound
  const HybridAutomaton h = cases()[4].make();  // emits "leave" and "arrived"
  Case c = cases()[4];
  hal::FlowWorld world(h, options_for(c, GuardSemantics::kSampled));
  hal::SimulatedClock clock;
  hal::AutomatonExecutorConfig config;
  config.semantics = options_for(c, GuardSemantics::kSampled);
  hal::AutomatonExecutor executor(h, config, world, clock);
  bool safe = false;
  executor.set_safe_state([&] { safe = true; });
  executor.bind("leave", [](const EventRecord&, const std::string&) { return hal::HalStatus::kOk; });
  // WHEN it is asked to run
  const hal::AutomatonExecutorReport report = executor.run();
  // THEN it refuses, names the action, takes no jump and ends in the safe state
  EXPECT_EQ(report.outcome, hal::AutomatonExecutorOutcome::kArmingRefused);
  EXPECT_NE(report.message.find("'arrived'"), std::string::npos) << report.message;
  EXPECT_TRUE(report.record.events.empty());
  EXPECT_TRUE(safe);
  // AND binding an action the automaton never emits is an error that lists the ones it does
  try {
    executor.bind("launch", [](const EventRecord&, const std::string&) { return hal::HalStatus::kOk; });
    FAIL() << "bind accepted an action the automaton never emits";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("arrived, leave"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace trady
