#include "trady/automata/graph_analysis.hpp"

#include <algorithm>
#include <sstream>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/hawick_circuits.hpp>
#include <boost/graph/strong_components.hpp>
#include <boost/property_map/property_map.hpp>
#include <nlohmann/json.hpp>

namespace trady {
namespace {

using Vertex = AutomatonGraph::vertex_descriptor;
using GraphEdge = AutomatonGraph::edge_descriptor;

/// An edge can fire without time passing when it is urgent or its guard is always true.
bool is_zero_time(const Edge& edge) { return edge.urgent || edge.guard.is_trivial(); }

/// Edge filter for the zero-time subgraph.
struct ZeroTimeEdge {
  const AutomatonGraph* graph = nullptr;
  bool operator()(const GraphEdge& e) const { return is_zero_time((*graph)[e]); }
};

using ZeroTimeGraph = boost::filtered_graph<AutomatonGraph, ZeroTimeEdge>;

std::vector<LocationId> reachable_from(const AutomatonGraph& graph, Vertex start) {
  std::vector<boost::default_color_type> colors(boost::num_vertices(graph), boost::white_color);
  auto color_map = boost::make_iterator_property_map(colors.begin(), boost::get(boost::vertex_index, graph));
  boost::breadth_first_search(graph, start, boost::color_map(color_map));
  std::vector<LocationId> reachable;
  for (Vertex v : boost::make_iterator_range(boost::vertices(graph))) {
    if (colors[v] != boost::white_color) reachable.push_back(v);
  }
  return reachable;
}

std::vector<std::vector<LocationId>> strongly_connected(const AutomatonGraph& graph) {
  std::vector<std::size_t> component(boost::num_vertices(graph));
  const std::size_t count = boost::strong_components(
      graph, boost::make_iterator_property_map(component.begin(), boost::get(boost::vertex_index, graph)));
  // Renumber components by their smallest member: visiting vertices in ascending order, the first
  // vertex seen of a component is its smallest.
  std::vector<std::size_t> slot(count, count);
  std::vector<std::vector<LocationId>> components;
  for (Vertex v : boost::make_iterator_range(boost::vertices(graph))) {
    std::size_t& s = slot[component[v]];
    if (s == count) {
      s = components.size();
      components.emplace_back();
    }
    components[s].push_back(v);
  }
  return components;
}

/// Collects the vertex sequence of every elementary circuit hawick_unique_circuits reports.
struct CircuitRecorder {
  std::vector<std::vector<Vertex>>* circuits;
  template <typename Path, typename Graph>
  void cycle(const Path& path, const Graph&) {
    circuits->emplace_back(path.begin(), path.end());
  }
};

/// Every elementary cycle of the zero-time subgraph, as edge ids. hawick_unique_circuits gives each
/// vertex circuit once; each choice among parallel edges along it is then a distinct cycle.
std::vector<std::vector<EdgeId>> zero_time_cycles(const AutomatonGraph& graph) {
  const ZeroTimeGraph zero_time(graph, ZeroTimeEdge{&graph});
  std::vector<std::vector<Vertex>> circuits;
  boost::hawick_unique_circuits(zero_time, CircuitRecorder{&circuits});

  std::vector<std::vector<EdgeId>> cycles;
  for (const auto& circuit : circuits) {
    // choices[k]: the zero-time edges from circuit[k] to circuit[k + 1] (cyclically), ascending.
    std::vector<std::vector<EdgeId>> choices(circuit.size());
    for (std::size_t k = 0; k < circuit.size(); ++k) {
      const Vertex next = circuit[(k + 1) % circuit.size()];
      for (const GraphEdge& e : boost::make_iterator_range(boost::out_edges(circuit[k], zero_time))) {
        if (boost::target(e, zero_time) == next) choices[k].push_back(graph[e].id);
      }
      std::sort(choices[k].begin(), choices[k].end());
    }
    // Enumerate the Cartesian product of the choices like an odometer.
    std::vector<std::size_t> pick(circuit.size(), 0);
    while (true) {
      std::vector<EdgeId>& cycle = cycles.emplace_back();
      for (std::size_t k = 0; k < circuit.size(); ++k) cycle.push_back(choices[k][pick[k]]);
      std::size_t k = circuit.size();
      while (k > 0 && ++pick[k - 1] == choices[k - 1].size()) pick[--k] = 0;
      if (k == 0) break;
    }
  }
  return cycles;
}

bool contains(const std::vector<LocationId>& sorted, LocationId id) {
  return std::binary_search(sorted.begin(), sorted.end(), id);
}

/// A DOT double-quoted string body: quotes and backslashes escaped, newlines as \n.
std::string dot_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string quoted(const std::string& text) { return '"' + dot_escape(text) + '"'; }

std::string edge_label(const Edge& edge) {
  std::string label = edge.label + " [" + edge.guard.describe() + "]";
  if (edge.reset) label += " / reset";
  std::vector<std::string> notes;
  if (edge.priority != 0) notes.push_back("priority " + std::to_string(edge.priority));
  if (edge.urgent) notes.push_back("urgent");
  for (std::size_t i = 0; i < notes.size(); ++i) label += (i == 0 ? "\n" : ", ") + notes[i];
  return label;
}

}  // namespace

GraphAnalysis analyze_graph(const HybridAutomaton& automaton) {
  const AutomatonGraph& graph = automaton.graph();
  GraphAnalysis analysis;

  analysis.reachable = reachable_from(graph, automaton.initial_location());
  for (Vertex v : boost::make_iterator_range(boost::vertices(graph))) {
    if (!contains(analysis.reachable, v)) analysis.unreachable.push_back(v);
    if (boost::out_degree(v, graph) == 0 && !graph[v].terminal) analysis.deadlocks.push_back(v);
  }
  analysis.strongly_connected_components = strongly_connected(graph);
  analysis.zeno_candidate_cycles = zero_time_cycles(graph);
  return analysis;
}

std::string to_dot(const HybridAutomaton& automaton, const GraphAnalysis* analysis) {
  const AutomatonGraph& graph = automaton.graph();
  std::vector<bool> zeno_edge(automaton.edge_count(), false);
  if (analysis != nullptr) {
    for (const auto& cycle : analysis->zeno_candidate_cycles) {
      for (EdgeId id : cycle) {
        if (id < zeno_edge.size()) zeno_edge[id] = true;
      }
    }
  }

  std::ostringstream out;
  out << "digraph " << quoted(automaton.name()) << " {\n"
      << "  rankdir=LR;\n"
      << "  node [shape=circle, fontname=\"Helvetica\"];\n"
      << "  edge [fontname=\"Helvetica\"];\n"
      << "  __initial [shape=point, label=\"\"];\n";
  for (Vertex v : boost::make_iterator_range(boost::vertices(graph))) {
    const Location& loc = graph[v];
    out << "  L" << v << " [label=" << quoted(loc.name + "\n(dim " + std::to_string(loc.dimension) + ")");
    if (loc.terminal) out << ", shape=doublecircle";
    if (analysis != nullptr) {
      if (contains(analysis->unreachable, v)) {
        out << ", style=filled, fillcolor=\"lightgrey\", color=\"grey\", fontcolor=\"grey40\"";
      }
      if (std::find(analysis->deadlocks.begin(), analysis->deadlocks.end(), v) != analysis->deadlocks.end()) {
        out << ", color=\"red\", fontcolor=\"red\", penwidth=2";
      }
    }
    out << "];\n";
  }
  out << "  __initial -> L" << automaton.initial_location() << ";\n";
  for (EdgeId id = 0; id < automaton.edge_count(); ++id) {
    const Edge& edge = automaton.edge(id);
    out << "  L" << automaton.source(id) << " -> L" << automaton.target(id) << " [label=" << quoted(edge_label(edge));
    if (zeno_edge[id]) out << ", style=dashed";
    out << "];\n";
  }
  out << "}\n";
  return out.str();
}

std::string to_json(const HybridAutomaton& automaton, const GraphAnalysis& analysis) {
  using json = nlohmann::ordered_json;  // keeps the fields in the order written here
  const AutomatonGraph& graph = automaton.graph();
  auto names = [&](const std::vector<LocationId>& ids) {
    json list = json::array();
    for (LocationId id : ids) list.push_back(automaton.location(id).name);
    return list;
  };

  json locations = json::array();
  for (Vertex v : boost::make_iterator_range(boost::vertices(graph))) {
    const Location& loc = graph[v];
    locations.push_back({
        {"id", v},
        {"name", loc.name},
        {"dimension", loc.dimension},
        {"states", loc.state_names()},
        {"invariant", loc.invariant.describe()},
        {"terminal", loc.terminal},
        {"entry_actions", loc.entry_actions},
        {"reachable", contains(analysis.reachable, v)},
    });
  }

  json edges = json::array();
  for (EdgeId id = 0; id < automaton.edge_count(); ++id) {
    const Edge& edge = automaton.edge(id);
    edges.push_back({
        {"id", id},
        {"label", edge.label},
        {"source", automaton.location(automaton.source(id)).name},
        {"target", automaton.location(automaton.target(id)).name},
        {"guard", edge.guard.describe()},
        {"guard_trivial", edge.guard.is_trivial()},
        {"reset", static_cast<bool>(edge.reset)},
        {"priority", edge.priority},
        {"urgent", edge.urgent},
        {"actions", edge.actions},
    });
  }

  json components = json::array();
  for (const auto& component : analysis.strongly_connected_components) components.push_back(names(component));

  const json document = {
      {"name", automaton.name()},
      {"initial_location", automaton.location(automaton.initial_location()).name},
      {"locations", std::move(locations)},
      {"edges", std::move(edges)},
      {"analysis",
       {
           {"reachable", names(analysis.reachable)},
           {"unreachable", names(analysis.unreachable)},
           {"deadlocks", names(analysis.deadlocks)},
           {"strongly_connected_components", std::move(components)},
           {"zeno_candidate_cycles", analysis.zeno_candidate_cycles},
       }},
  };
  // Replace invalid UTF-8 in user-given names instead of throwing.
  return document.dump(2, ' ', false, json::error_handler_t::replace);
}

}  // namespace trady
