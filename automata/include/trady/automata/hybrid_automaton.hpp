#pragma once
// The immutable hybrid automaton H = (Loc, X, Flow, Inv, Edge, Guard, Reset, Init).

#include <any>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <boost/graph/adjacency_list.hpp>

#include "trady/automata/automaton_spec.hpp"
#include "trady/automata/edge.hpp"
#include "trady/automata/location.hpp"
#include "trady/automata/time_event.hpp"

namespace trady {

/// The discrete structure: vertices are locations, edges are transitions (parallel edges and
/// self-loops allowed).
using AutomatonGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, Location, Edge>;

/// A validated hybrid automaton. It never changes after construction; runs keep their mutable data
/// in an ExecutionContext, so one automaton can drive many runs at once.
class HybridAutomaton {
 public:
  /// Validates `spec` and builds the automaton.
  /// @throws InvalidAutomaton listing every problem.
  static HybridAutomaton from_spec(AutomatonSpec spec);

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const AutomatonGraph& graph() const { return graph_; }

  [[nodiscard]] std::size_t location_count() const { return boost::num_vertices(graph_); }
  [[nodiscard]] const Location& location(LocationId id) const { return graph_[id]; }
  /// @throws std::out_of_range naming the unknown location and listing the known ones.
  [[nodiscard]] LocationId location_id(std::string_view name) const;
  [[nodiscard]] std::optional<LocationId> find_location(std::string_view name) const;

  [[nodiscard]] std::size_t edge_count() const { return edges_.size(); }
  [[nodiscard]] const Edge& edge(EdgeId id) const { return graph_[edges_.at(id)]; }
  [[nodiscard]] LocationId source(EdgeId id) const { return boost::source(edges_.at(id), graph_); }
  [[nodiscard]] LocationId target(EdgeId id) const { return boost::target(edges_.at(id), graph_); }
  /// Edges leaving `id`, highest priority first (declaration order among equal priorities).
  [[nodiscard]] const std::vector<EdgeId>& out_edges(LocationId id) const { return out_edges_.at(id); }
  /// "label (source → target)".
  [[nodiscard]] std::string describe_edge(EdgeId id) const;

  [[nodiscard]] LocationId initial_location() const { return initial_location_; }
  [[nodiscard]] const StateVector& initial_state() const { return initial_state_; }
  /// The discrete variables' layout (their names, units, segments).
  [[nodiscard]] const StateLayout& discrete_layout() const { return discrete_layout_; }
  [[nodiscard]] std::vector<std::string> discrete_names() const { return discrete_layout_.component_names(); }
  [[nodiscard]] const StateVector& initial_discrete() const { return initial_discrete_; }
  [[nodiscard]] const std::vector<TimeEvent>& time_events() const { return time_events_; }
  /// The declared inputs, actions and parameters.
  [[nodiscard]] const AutomatonInterface& declarations() const { return declarations_; }
  /// The plain description this automaton was built from (edges in declaration order): to derive
  /// a variant (instrumented flows, a plant without the FSM) and build it again.
  [[nodiscard]] AutomatonSpec to_spec() const;
  /// A fresh abstract state for a run (empty std::any when the automaton declares none).
  [[nodiscard]] std::any make_abstract_state() const {
    return abstract_state_factory_ ? abstract_state_factory_() : std::any{};
  }
  /// Largest location dimension (width of trace tables).
  [[nodiscard]] int max_dimension() const;

  // Copies and moves re-index the edges: an edge descriptor points into its own graph's storage,
  // and boost::adjacency_list copies (it has no move constructor), so copied descriptors would
  // point into the source's graph.
  HybridAutomaton(const HybridAutomaton& other);
  HybridAutomaton(HybridAutomaton&& other) noexcept;
  HybridAutomaton& operator=(const HybridAutomaton& other);
  HybridAutomaton& operator=(HybridAutomaton&& other) noexcept;
  ~HybridAutomaton() = default;

 private:
  HybridAutomaton() = default;
  void reindex_edges();

  std::string name_;
  AutomatonGraph graph_;
  std::vector<AutomatonGraph::edge_descriptor> edges_;
  std::vector<std::vector<EdgeId>> out_edges_;
  LocationId initial_location_ = 0;
  StateVector initial_state_;
  StateLayout discrete_layout_;
  StateVector initial_discrete_;
  std::vector<TimeEvent> time_events_;
  AutomatonInterface declarations_;
  std::function<std::any()> abstract_state_factory_;
};

}  // namespace trady
