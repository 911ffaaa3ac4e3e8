#pragma once
// Structural checks of an automaton's discrete graph, as a pass/fail table: reachability, deadlocks,
// timeout exits from every cycle, a path to Abort from every non-terminal location, terminal sinks.
// Each check is a Boost.Graph question (the analyses of trady/automata/graph_analysis.hpp plus a
// breadth-first search on the reversed graph); nothing here runs the automaton.
//
// Cycles. The cycles of the discrete graph are covered by its strongly connected components: a
// location lies on a cycle iff its component has more than one location or a self-loop (a
// "non-trivial" component; in the mission, {standby, approach, docking}). The chosen definition of
// "every cycle has an exit by timeout" is the strongest of the usual ones: from EVERY location of
// every non-trivial component an edge labelled as a timeout leaves the component. Weaker variants
// ("some location of the component", "every elementary cycle touches one") would accept a run that
// dwells forever in a location with no timeout of its own while the rest of its cycle has one.
//
// Location timeouts versus cycle-wide timeouts. A location timeout ("timeout") reads the location
// clock, which every jump restarts: a run that chatters Standby ↔ Approach faster than the timeout
// never trips it, so it bounds each visit but not the time spent in the cycle. Only a timeout whose
// clock runs across the whole cycle (the mission's "assembly_timeout", its clock restarted by the
// "assemble" edge that enters the cycle from outside) bounds the cycle. A second row therefore asks,
// with the same every-location rule, for an exit labelled in `cycle_timeout_labels`. Which labels
// really read a cycle-wide clock is the caller's declaration: resets are opaque functions, so this
// check trusts the labels.

#include <string>
#include <string_view>
#include <vector>

#include "trady/automata/hybrid_automaton.hpp"

namespace trady {

/// Names of the rows check_graph() reports, in report order.
namespace graph_check {
inline constexpr const char* kReachable = "every location reachable";
inline constexpr const char* kNoDeadlock = "no deadlock";
inline constexpr const char* kTimeoutExit = "every cycle has a timeout exit";
inline constexpr const char* kCycleTimeout = "every cycle bounded by a cycle-wide timeout";
inline constexpr const char* kAbortReachable = "abort reachable";
inline constexpr const char* kTerminalSinks = "terminal locations are sinks";
}  // namespace graph_check

/// What check_graph() looks for. The defaults are the TRADY mission's labels and locations.
struct GraphCheckOptions {
  /// Edge labels that count as an exit by timeout (location or cycle-wide).
  std::vector<std::string> timeout_labels{"timeout", "assembly_timeout"};
  /// Edge labels of timeouts whose clock is not restarted inside a cycle (see the file comment).
  /// Empty: the row graph_check::kCycleTimeout is left out of the report.
  std::vector<std::string> cycle_timeout_labels{"assembly_timeout"};
  /// Locations that count as Abort: every non-terminal location must have a path to one of them.
  /// A name the automaton does not have makes that row fail (naming it).
  std::vector<std::string> abort_locations{"abort", "abort_docked"};
};

/// One line of the table.
struct GraphCheckRow {
  std::string check;  ///< one of the graph_check names
  bool passed = false;
  std::string detail;  ///< what was found; on failure names the locations (and components) at fault
};

/// The result of check_graph().
struct GraphCheckReport {
  std::vector<GraphCheckRow> rows;

  /// True when every row passed.
  [[nodiscard]] bool all_passed() const;
  /// The rows that failed, in report order.
  [[nodiscard]] std::vector<const GraphCheckRow*> failures() const;
  /// The row of one check.
  /// @throws std::out_of_range naming the unknown check and listing the reported ones.
  [[nodiscard]] const GraphCheckRow& row(std::string_view check) const;
};

/// Runs every structural check (see the file comment for their definitions):
///  - graph_check::kReachable: every location is reachable from the initial one;
///  - graph_check::kNoDeadlock: every location without an outgoing edge is terminal;
///  - graph_check::kTimeoutExit: from every location of every non-trivial strongly connected
///    component an edge labelled in `timeout_labels` leaves the component;
///  - graph_check::kCycleTimeout: the same for `cycle_timeout_labels` (omitted when empty);
///  - graph_check::kAbortReachable: every non-terminal location has a path to an Abort location;
///  - graph_check::kTerminalSinks: terminal locations have no outgoing edges.
[[nodiscard]] GraphCheckReport check_graph(const HybridAutomaton& automaton, const GraphCheckOptions& options = {});

/// The report as a plain-text table (columns check, result, detail; one row per check and a summary
/// line), ready to print. Column widths count UTF-8 characters, not bytes.
[[nodiscard]] std::string format_graph_check_table(const GraphCheckReport& report);

}  // namespace trady
