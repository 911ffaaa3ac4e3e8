// Structural checks of the mission graph: the shipped mission passes every one; variants built from
// mission_spec() with edges removed or flags changed fail the intended check, naming the culprits.

#include "trady/verification/graph_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>

#include "trady/automata/builder.hpp"
#include "trady/robot/mission.hpp"

namespace trady {
namespace {

namespace loc = mission_location;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const AutomatonSpec& shipped_spec() {
  static const AutomatonSpec spec = mission_spec(MissionConfig::paper_default());
  return spec;
}

/// The mission without the edges `drop` selects.
HybridAutomaton mission_without(const std::function<bool(const EdgeSpec&)>& drop) {
  AutomatonSpec spec = shipped_spec();
  const auto removed = std::remove_if(spec.edges.begin(), spec.edges.end(), drop);
  EXPECT_NE(removed, spec.edges.end()) << "the variant removes no edge";
  spec.edges.erase(removed, spec.edges.end());
  return HybridAutomaton::from_spec(std::move(spec));
}

Location& location_in(AutomatonSpec& spec, const std::string& name) {
  auto it =
      std::find_if(spec.locations.begin(), spec.locations.end(), [&](const Location& l) { return l.name == name; });
  if (it == spec.locations.end()) throw std::out_of_range("no location " + name);
  return *it;
}

/// The checks other than `failing` all pass.
void expect_only_failure(const GraphCheckReport& report, const std::vector<std::string>& failing) {
  for (const GraphCheckRow& row : report.rows) {
    const bool expected_to_fail = std::find(failing.begin(), failing.end(), row.check) != failing.end();
    EXPECT_EQ(row.passed, !expected_to_fail) << row.check << ": " << row.detail;
  }
}

TEST(GraphChecks, ShippedMissionPassesEveryCheck) {
  // GIVEN the mission as shipped
  const HybridAutomaton mission = make_mission(MissionConfig::paper_default());
  // WHEN its graph is checked with the default options
  const GraphCheckReport report = check_graph(mission);
  // THEN every row passes, and the rows say what they found
  ASSERT_EQ(report.rows.size(), 6u);
  EXPECT_TRUE(report.all_passed()) << format_graph_check_table(report);
  EXPECT_TRUE(report.failures().empty());
  EXPECT_TRUE(has(report.row(graph_check::kReachable).detail, "12 of 12 locations reachable from separated"))
      << report.row(graph_check::kReachable).detail;
  EXPECT_TRUE(has(report.row(graph_check::kTimeoutExit).detail, "{standby, approach, docking}"))
      << report.row(graph_check::kTimeoutExit).detail;
  EXPECT_TRUE(has(report.row(graph_check::kAbortReachable).detail, "9 non-terminal locations"))
      << report.row(graph_check::kAbortReachable).detail;
  EXPECT_TRUE(has(report.row(graph_check::kNoDeadlock).detail, "complete, abort, abort_docked"))
      << report.row(graph_check::kNoDeadlock).detail;
}

TEST(GraphChecks, RemovingTimeoutsOutOfApproachAndStandbyBreaksTheCycleCheck) {
  // GIVEN the mission without any timeout edge out of approach and standby
  const HybridAutomaton variant = mission_without([](const EdgeSpec& e) {
    return (e.source == loc::kApproach || e.source == loc::kStandby) &&
           (e.edge.label == "timeout" || e.edge.label == "assembly_timeout");
  });
  // WHEN checked
  const GraphCheckReport report = check_graph(variant);
  // THEN both cycle checks fail, naming the component and the two locations without an exit
  expect_only_failure(report, {graph_check::kTimeoutExit, graph_check::kCycleTimeout});
  const std::string& detail = report.row(graph_check::kTimeoutExit).detail;
  EXPECT_TRUE(has(detail, "cycle {standby, approach, docking}")) << detail;
  // docking keeps its timeouts, so it is not listed
  EXPECT_TRUE(detail.ends_with("from standby, approach")) << detail;
  EXPECT_TRUE(has(report.row(graph_check::kCycleTimeout).detail, "from standby, approach"))
      << report.row(graph_check::kCycleTimeout).detail;
}

TEST(GraphChecks, RemovingTheAssemblyTimeoutOutOfApproachLeavesTheCycleUnbounded) {
  // GIVEN the mission whose approach keeps its location timeout but loses the assembly timeout
  const HybridAutomaton variant = mission_without(
      [](const EdgeSpec& e) { return e.source == loc::kApproach && e.edge.label == "assembly_timeout"; });
  // WHEN checked
  const GraphCheckReport report = check_graph(variant);
  // THEN a location timeout still leaves every location, but nothing bounds the time spent
  // chattering standby ↔ approach (the location clock restarts on every jump)
  expect_only_failure(report, {graph_check::kCycleTimeout});
  const std::string& detail = report.row(graph_check::kCycleTimeout).detail;
  EXPECT_TRUE(has(detail,
                  "cycle {standby, approach, docking}: no cycle-wide timeout exit (assembly_timeout) from "
                  "approach"))
      << detail;
}

TEST(GraphChecks, RemovingTheAssembleCommandMakesTheDockingPartUnreachable) {
  // GIVEN the mission without separated → standby
  const HybridAutomaton variant =
      mission_without([](const EdgeSpec& e) { return e.source == loc::kSeparated && e.target == loc::kStandby; });
  // WHEN checked
  const GraphCheckReport report = check_graph(variant);
  // THEN reachability fails naming every location behind the missing edge
  expect_only_failure(report, {graph_check::kReachable});
  const std::string& detail = report.row(graph_check::kReachable).detail;
  EXPECT_TRUE(has(detail,
                  "unreachable from separated: standby, approach, docking, to_assembled, assembled, to_unit, "
                  "undocking, separation, complete, abort_docked"))
      << detail;
}

TEST(GraphChecks, NonTerminalAbortIsADeadlock) {
  // GIVEN the mission whose abort is no longer marked terminal (and has no outgoing edge)
  AutomatonSpec spec = shipped_spec();
  location_in(spec, loc::kAbort).terminal = false;
  const HybridAutomaton variant = HybridAutomaton::from_spec(std::move(spec));
  // WHEN checked
  const GraphCheckReport report = check_graph(variant);
  // THEN the deadlock check fails, naming abort
  expect_only_failure(report, {graph_check::kNoDeadlock});
  EXPECT_TRUE(has(report.row(graph_check::kNoDeadlock).detail, "not marked terminal: abort;"))
      << report.row(graph_check::kNoDeadlock).detail;
}

TEST(GraphChecks, SeparationWithoutHazardsCannotAbort) {
  // GIVEN the mission whose separation lost every hazard and its timeout
  const HybridAutomaton variant =
      mission_without([](const EdgeSpec& e) { return e.source == loc::kSeparation && e.target == loc::kAbort; });
  // WHEN checked
  const GraphCheckReport report = check_graph(variant);
  // THEN abort is no longer reachable from separation (its only way out is complete)
  expect_only_failure(report, {graph_check::kAbortReachable});
  EXPECT_TRUE(has(report.row(graph_check::kAbortReachable).detail, "no path to abort or abort_docked from: separation"))
      << report.row(graph_check::kAbortReachable).detail;
}

TEST(GraphChecks, TerminalLocationWithAnOutgoingEdgeIsReported) {
  // GIVEN the mission with an edge out of the terminal complete
  AutomatonSpec spec = shipped_spec();
  EdgeSpec late;
  late.source = loc::kComplete;
  late.target = loc::kAbort;
  late.edge.label = "late_floor";
  late.edge.guard = Predicate::component_at_most("female below floor",
                                                 mission_separate_layout().component("female.position_m.z"), 0.3);
  spec.edges.push_back(late);
  const HybridAutomaton variant = HybridAutomaton::from_spec(std::move(spec));
  // WHEN checked
  const GraphCheckReport report = check_graph(variant);
  // THEN the terminal-sink check fails, naming the location and the edge
  expect_only_failure(report, {graph_check::kTerminalSinks});
  const std::string& detail = report.row(graph_check::kTerminalSinks).detail;
  EXPECT_TRUE(has(detail, "complete has 1 outgoing edge (late_floor (complete")) << detail;
}

TEST(GraphChecks, UnknownAbortLocationIsNamed) {
  GraphCheckOptions options;
  options.abort_locations = {"abort", "bail_out"};
  const GraphCheckReport report = check_graph(make_mission(MissionConfig::paper_default()), options);
  const GraphCheckRow& row = report.row(graph_check::kAbortReachable);
  EXPECT_FALSE(row.passed);
  EXPECT_TRUE(has(row.detail, "no location named 'bail_out' (known: separated, standby")) << row.detail;
}

TEST(GraphChecks, EmptyCycleTimeoutLabelsOmitTheRow) {
  GraphCheckOptions options;
  options.cycle_timeout_labels.clear();
  const GraphCheckReport report = check_graph(make_mission(MissionConfig::paper_default()), options);
  EXPECT_EQ(report.rows.size(), 5u);
  EXPECT_THROW((void)report.row(graph_check::kCycleTimeout), std::out_of_range);
  EXPECT_TRUE(report.all_passed());
}

// A small automaton of our own: a self-loop is a cycle; an acyclic chain has none.
HybridAutomaton chain(bool self_loop, bool timeout_out_of_loop) {
  AutomatonBuilder b("chain");
  auto still = [](double, ConstStateRef, StateRef xdot) { xdot.setZero(); };
  b.location("a").states({"x"}).flow(still);
  b.location("b").states({"x"}).flow(still);
  b.location("abort").states({"x"}).flow(still).terminal();
  b.edge("a", "b").on("go").when(Predicate::component_at_least("x ≥ 1", 0, 1.0));
  b.edge("b", "abort").on("fail").when(Predicate::component_at_least("x ≥ 2", 0, 2.0));
  b.edge("a", "abort").on("fail").when(Predicate::component_at_least("x ≥ 3", 0, 3.0));
  if (self_loop) b.edge("b", "b").on("retry").when(Predicate::component_at_most("x ≤ 0", 0, 0.0));
  if (timeout_out_of_loop) b.edge("b", "abort").on("timeout").when(Predicate::component_at_least("x ≥ 9", 0, 9.0));
  b.initial("a", StateVector::Zero(1));
  return b.build();
}

TEST(GraphChecks, SelfLoopCountsAsACycle) {
  GraphCheckOptions options;
  options.abort_locations = {"abort"};
  const GraphCheckReport acyclic = check_graph(chain(false, false), options);
  EXPECT_TRUE(acyclic.all_passed()) << format_graph_check_table(acyclic);
  EXPECT_EQ(acyclic.row(graph_check::kTimeoutExit).detail, "the graph has no cycles");

  const GraphCheckReport looping = check_graph(chain(true, false), options);
  EXPECT_FALSE(looping.row(graph_check::kTimeoutExit).passed);
  EXPECT_TRUE(has(looping.row(graph_check::kTimeoutExit).detail,
                  "cycle {b}: no timeout exit (timeout or assembly_timeout) from b"))
      << looping.row(graph_check::kTimeoutExit).detail;

  options.cycle_timeout_labels.clear();
  const GraphCheckReport with_timeout = check_graph(chain(true, true), options);
  EXPECT_TRUE(with_timeout.all_passed()) << format_graph_check_table(with_timeout);
}

TEST(GraphChecks, TableHasOneLinePerCheckAndASummary) {
  const GraphCheckReport report = check_graph(make_mission(MissionConfig::paper_default()));
  const std::string table = format_graph_check_table(report);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), static_cast<long>(report.rows.size()) + 3) << table;
  EXPECT_EQ(table.rfind("check", 0), 0u) << table;
  for (const GraphCheckRow& row : report.rows) {
    EXPECT_TRUE(has(table, row.check)) << table;
    EXPECT_TRUE(has(table, row.detail)) << table;
  }
  EXPECT_TRUE(has(table, "\n6 checks, 0 failed\n")) << table;

  // A failing row is marked in the table.
  const HybridAutomaton variant = mission_without(
      [](const EdgeSpec& e) { return e.source == loc::kApproach && e.edge.label == "assembly_timeout"; });
  const std::string failing = format_graph_check_table(check_graph(variant));
  EXPECT_TRUE(has(failing, "FAIL")) << failing;
  EXPECT_TRUE(has(failing, "6 checks, 1 failed")) << failing;
}

}  // namespace
}  // namespace trady
