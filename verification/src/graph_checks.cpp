#include "trady/verification/graph_checks.hpp"

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <stdexcept>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/reverse_graph.hpp>
#include <boost/pending/queue.hpp>
#include <boost/property_map/property_map.hpp>

#include "trady/automata/graph_analysis.hpp"

namespace trady {
namespace {

using Vertex = AutomatonGraph::vertex_descriptor;

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string join(const std::vector<std::string>& parts, const std::string& separator = ", ") {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i == 0 ? "" : separator) + parts[i];
  return out;
}

std::vector<std::string> names_of(const HybridAutomaton& automaton, const std::vector<LocationId>& ids) {
  std::vector<std::string> names;
  names.reserve(ids.size());
  for (LocationId id : ids) names.push_back(automaton.location(id).name);
  return names;
}

std::string component_name(const HybridAutomaton& automaton, const std::vector<LocationId>& component) {
  return "{" + join(names_of(automaton, component)) + "}";
}

std::string plural(std::size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

/// A component lies on a cycle when it has two or more locations or a self-loop.
bool is_cyclic(const AutomatonGraph& graph, const std::vector<LocationId>& component) {
  return component.size() > 1 || boost::edge(component.front(), component.front(), graph).second;
}

/// Every location from which one of `targets` can be reached (targets included): a multi-source
/// breadth-first search on the reversed graph.
std::vector<bool> can_reach(const AutomatonGraph& graph, const std::vector<Vertex>& targets) {
  const std::size_t n = boost::num_vertices(graph);
  std::vector<boost::default_color_type> colors(n, boost::white_color);
  if (targets.empty()) return std::vector<bool>(n, false);
  const auto reversed = boost::make_reverse_graph(graph);
  auto color_map = boost::make_iterator_property_map(colors.begin(), boost::get(boost::vertex_index, reversed));
  boost::queue<Vertex> queue;
  boost::breadth_first_search(reversed, targets.begin(), targets.end(), queue, boost::default_bfs_visitor(), color_map);
  std::vector<bool> reached(n);
  for (std::size_t v = 0; v < n; ++v) reached[v] = colors[v] != boost::white_color;
  return reached;
}

GraphCheckRow check_reachable(const HybridAutomaton& automaton, const GraphAnalysis& analysis) {
  const std::string& initial = automaton.location(automaton.initial_location()).name;
  GraphCheckRow row{graph_check::kReachable, analysis.unreachable.empty(), ""};
  if (row.passed) {
    row.detail = std::to_string(analysis.reachable.size()) + " of " + std::to_string(automaton.location_count()) +
                 " locations reachable from " + initial;
  } else {
    row.detail = "unreachable from " + initial + ": " + join(names_of(automaton, analysis.unreachable));
  }
  return row;
}

GraphCheckRow check_deadlocks(const HybridAutomaton& automaton, const GraphAnalysis& analysis) {
  GraphCheckRow row{graph_check::kNoDeadlock, analysis.deadlocks.empty(), ""};
  if (row.passed) {
    std::vector<std::string> terminal;
    for (LocationId id = 0; id < automaton.location_count(); ++id) {
      if (automaton.location(id).terminal) terminal.push_back(automaton.location(id).name);
    }
    row.detail = "every non-terminal location has an outgoing edge (terminal: " +
                 (terminal.empty() ? std::string("none") : join(terminal)) + ")";
  } else {
    row.detail = "no outgoing edge and not marked terminal: " + join(names_of(automaton, analysis.deadlocks)) +
                 "; add an edge out of it or mark it terminal";
  }
  return row;
}

/// From every location of every cyclic component, an edge labelled in `labels` that leaves it.
GraphCheckRow check_cycle_exits(const HybridAutomaton& automaton, const GraphAnalysis& analysis,
                                const std::vector<std::string>& labels, const std::string& check,
                                const std::string& kind) {
  const AutomatonGraph& graph = automaton.graph();
  std::vector<std::size_t> component_of(automaton.location_count(), 0);
  for (std::size_t c = 0; c < analysis.strongly_connected_components.size(); ++c) {
    for (LocationId id : analysis.strongly_connected_components[c]) component_of[id] = c;
  }
  std::vector<std::string> problems;
  std::vector<std::string> cycles;
  for (std::size_t c = 0; c < analysis.strongly_connected_components.size(); ++c) {
    const std::vector<LocationId>& component = analysis.strongly_connected_components[c];
    if (!is_cyclic(graph, component)) continue;
    cycles.push_back(component_name(automaton, component));
    std::vector<std::string> missing;
    for (LocationId id : component) {
      bool has_exit = false;
      for (EdgeId e : automaton.out_edges(id)) {
        if (component_of[automaton.target(e)] != c && contains(labels, automaton.edge(e).label)) has_exit = true;
      }
      if (!has_exit) missing.push_back(automaton.location(id).name);
    }
    if (!missing.empty()) {
      problems.push_back("cycle " + component_name(automaton, component) + ": no " + kind + " exit (" +
                         join(labels, " or ") + ") from " + join(missing));
    }
  }
  GraphCheckRow row{check, problems.empty(), ""};
  if (!row.passed) {
    row.detail = join(problems, "; ");
  } else if (cycles.empty()) {
    row.detail = "the graph has no cycles";
  } else {
    row.detail = "every location of " + join(cycles) + " has a " + kind + " exit (" + join(labels, " or ") + ")";
  }
  return row;
}

GraphCheckRow check_abort_reachable(const HybridAutomaton& automaton, const GraphCheckOptions& options) {
  GraphCheckRow row{graph_check::kAbortReachable, false, ""};
  std::vector<Vertex> aborts;
  std::vector<std::string> unknown;
  for (const std::string& name : options.abort_locations) {
    if (auto id = automaton.find_location(name)) {
      aborts.push_back(*id);
    } else {
      unknown.push_back("'" + name + "'");
    }
  }
  if (options.abort_locations.empty()) {
    row.detail = "no abort location configured (GraphCheckOptions::abort_locations is empty)";
    return row;
  }
  if (!unknown.empty()) {
    std::vector<std::string> known;
    for (LocationId id = 0; id < automaton.location_count(); ++id) known.push_back(automaton.location(id).name);
    row.detail = "no location named " + join(unknown) + " (known: " + join(known) + ")";
    return row;
  }
  const std::vector<bool> reached = can_reach(automaton.graph(), aborts);
  std::vector<std::string> stuck;
  std::size_t non_terminal = 0;
  for (LocationId id = 0; id < automaton.location_count(); ++id) {
    if (automaton.location(id).terminal) continue;
    ++non_terminal;
    if (!reached[id]) stuck.push_back(automaton.location(id).name);
  }
  row.passed = stuck.empty();
  const std::string targets = join(options.abort_locations, " or ");
  row.detail = row.passed
                   ? "a path to " + targets + " from each of the " + plural(non_terminal, "non-terminal location")
                   : "no path to " + targets + " from: " + join(stuck);
  return row;
}

GraphCheckRow check_terminal_sinks(const HybridAutomaton& automaton) {
  std::vector<std::string> problems;
  std::size_t terminal = 0;
  for (LocationId id = 0; id < automaton.location_count(); ++id) {
    if (!automaton.location(id).terminal) continue;
    ++terminal;
    const std::vector<EdgeId>& out = automaton.out_edges(id);
    if (out.empty()) continue;
    std::vector<std::string> edges;
    for (EdgeId e : out) edges.push_back(automaton.describe_edge(e));
    problems.push_back(automaton.location(id).name + " has " + plural(out.size(), "outgoing edge") + " (" +
                       join(edges) + ")");
  }
  GraphCheckRow row{graph_check::kTerminalSinks, problems.empty(), ""};
  row.detail = row.passed ? plural(terminal, "terminal location") + ", none with an outgoing edge"
                          : join(problems, "; ") + "; a terminal location must be a deliberate end";
  return row;
}

/// Characters in a UTF-8 string (continuation bytes not counted).
std::size_t display_width(const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

std::string padded(const std::string& text, std::size_t width) {
  return text + std::string(width - std::min(width, display_width(text)), ' ');
}

}  // namespace

bool GraphCheckReport::all_passed() const {
  return std::all_of(rows.begin(), rows.end(), [](const GraphCheckRow& r) { return r.passed; });
}

std::vector<const GraphCheckRow*> GraphCheckReport::failures() const {
  std::vector<const GraphCheckRow*> out;
  for (const GraphCheckRow& r : rows) {
    if (!r.passed) out.push_back(&r);
  }
  return out;
}

const GraphCheckRow& GraphCheckReport::row(std::string_view check) const {
  for (const GraphCheckRow& r : rows) {
    if (r.check == check) return r;
  }
  std::vector<std::string> known;
  for (const GraphCheckRow& r : rows) known.push_back("'" + r.check + "'");
  throw std::out_of_range("GraphCheckReport: no check named '" + std::string(check) + "'; reported: " + join(known));
}

GraphCheckReport check_graph(const HybridAutomaton& automaton, const GraphCheckOptions& options) {
  const GraphAnalysis analysis = analyze_graph(automaton);
  GraphCheckReport report;
  report.rows.push_back(check_reachable(automaton, analysis));
  report.rows.push_back(check_deadlocks(automaton, analysis));
  report.rows.push_back(
      check_cycle_exits(automaton, analysis, options.timeout_labels, graph_check::kTimeoutExit, "timeout"));
  if (!options.cycle_timeout_labels.empty()) {
    report.rows.push_back(check_cycle_exits(automaton, analysis, options.cycle_timeout_labels,
                                            graph_check::kCycleTimeout, "cycle-wide timeout"));
  }
  report.rows.push_back(check_abort_reachable(automaton, options));
  report.rows.push_back(check_terminal_sinks(automaton));
  return report;
}

std::string format_graph_check_table(const GraphCheckReport& report) {
  const std::string check_header = "check";
  const std::string result_header = "result";
  std::size_t check_width = display_width(check_header);
  for (const GraphCheckRow& r : report.rows) check_width = std::max(check_width, display_width(r.check));
  const std::size_t result_width = display_width(result_header);

  std::ostringstream out;
  out << padded(check_header, check_width) << "  " << padded(result_header, result_width) << "  detail\n";
  out << std::string(check_width, '-') << "  " << std::string(result_width, '-') << "  " << std::string(6, '-') << '\n';
  for (const GraphCheckRow& r : report.rows) {
    out << padded(r.check, check_width) << "  " << padded(r.passed ? "pass" : "FAIL", result_width) << "  " << r.detail
        << '\n';
  }
  const std::size_t failed = report.failures().size();
  out << plural(report.rows.size(), "check") << ", " << failed << " failed\n";
  return out.str();
}

}  // namespace trady
