#pragma once
// Questions about the discrete structure, answered by Boost.Graph algorithms.

#include <string>
#include <vector>

#include "trady/automata/hybrid_automaton.hpp"

namespace trady {

struct GraphAnalysis {
  std::vector<LocationId> reachable;    ///< from the initial location, ascending
  std::vector<LocationId> unreachable;  ///< ascending
  /// Locations with no outgoing edge that are not marked terminal.
  std::vector<LocationId> deadlocks;
  /// Strongly connected components (each ascending; components ordered by smallest member).
  std::vector<std::vector<LocationId>> strongly_connected_components;
  /// Elementary cycles every edge of which can fire without time passing: the edge is urgent or its
  /// guard is trivially true. Such a cycle can jump forever at one instant (a Zeno candidate).
  std::vector<std::vector<EdgeId>> zeno_candidate_cycles;
};

/// Runs every analysis.
GraphAnalysis analyze_graph(const HybridAutomaton& automaton);

/// Graphviz DOT of the automaton; with an analysis, unreachable locations are greyed, deadlocks
/// drawn red and Zeno-candidate edges dashed.
std::string to_dot(const HybridAutomaton& automaton, const GraphAnalysis* analysis = nullptr);
/// JSON: locations (name, dimension, states, invariant, terminal, entry actions), edges (label,
/// source, target, guard, priority, urgent, actions), initial location and the analysis.
std::string to_json(const HybridAutomaton& automaton, const GraphAnalysis& analysis);

}  // namespace trady
