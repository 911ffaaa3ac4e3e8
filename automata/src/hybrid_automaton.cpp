#include "trady/automata/hybrid_automaton.hpp"

#include <algorithm>
#include <stdexcept>

#include "trady/automata/validation.hpp"

namespace trady {

HybridAutomaton HybridAutomaton::from_spec(AutomatonSpec spec) {
  if (auto problems = validate(spec); !problems.empty()) throw InvalidAutomaton(spec.name, std::move(problems));

  HybridAutomaton h;
  h.name_ = spec.name;
  for (auto& loc : spec.locations) {
    if (loc.layout.empty()) loc.layout = StateLayout::unnamed(loc.dimension);
    boost::add_vertex(std::move(loc), h.graph_);
  }
  h.out_edges_.resize(boost::num_vertices(h.graph_));
  for (auto& e : spec.edges) {
    const LocationId s = h.location_id(e.source);
    const LocationId t = h.location_id(e.target);
    e.edge.id = h.edges_.size();
    if (e.edge.label.empty()) e.edge.label = e.source + "->" + e.target;
    auto [descriptor, added] = boost::add_edge(s, t, std::move(e.edge), h.graph_);
    (void)added;
    h.out_edges_[s].push_back(h.edges_.size());
    h.edges_.push_back(descriptor);
  }
  for (auto& ids : h.out_edges_) {
    std::stable_sort(ids.begin(), ids.end(),
                     [&](EdgeId a, EdgeId b) { return h.edge(a).priority > h.edge(b).priority; });
  }
  h.initial_location_ = h.location_id(*spec.initial_location);
  h.initial_state_ = std::move(spec.initial_state);
  h.discrete_layout_ = std::move(spec.discrete_layout);
  h.initial_discrete_ = std::move(spec.initial_discrete);
  h.time_events_ = std::move(spec.time_events);
  h.declarations_ = std::move(spec.declarations);
  h.abstract_state_factory_ = std::move(spec.abstract_state_factory);
  return h;
}

AutomatonSpec HybridAutomaton::to_spec() const {
  AutomatonSpec spec;
  spec.name = name_;
  for (LocationId v = 0; v < location_count(); ++v) spec.locations.push_back(location(v));
  for (EdgeId e = 0; e < edge_count(); ++e) {
    spec.edges.push_back(EdgeSpec{location(source(e)).name, location(target(e)).name, edge(e)});
  }
  spec.initial_location = location(initial_location_).name;
  spec.initial_state = initial_state_;
  spec.discrete_layout = discrete_layout_;
  spec.initial_discrete = initial_discrete_;
  spec.time_events = time_events_;
  spec.declarations = declarations_;
  spec.abstract_state_factory = abstract_state_factory_;
  return spec;
}

HybridAutomaton::HybridAutomaton(const HybridAutomaton& other)
    : name_(other.name_),
      graph_(other.graph_),
      out_edges_(other.out_edges_),
      initial_location_(other.initial_location_),
      initial_state_(other.initial_state_),
      discrete_layout_(other.discrete_layout_),
      initial_discrete_(other.initial_discrete_),
      time_events_(other.time_events_),
      declarations_(other.declarations_),
      abstract_state_factory_(other.abstract_state_factory_) {
  reindex_edges();
}

HybridAutomaton::HybridAutomaton(HybridAutomaton&& other) noexcept
    : name_(std::move(other.name_)),
      graph_(std::move(other.graph_)),
      out_edges_(std::move(other.out_edges_)),
      initial_location_(other.initial_location_),
      initial_state_(std::move(other.initial_state_)),
      discrete_layout_(std::move(other.discrete_layout_)),
      initial_discrete_(std::move(other.initial_discrete_)),
      time_events_(std::move(other.time_events_)),
      declarations_(std::move(other.declarations_)),
      abstract_state_factory_(std::move(other.abstract_state_factory_)) {
  reindex_edges();
}

HybridAutomaton& HybridAutomaton::operator=(const HybridAutomaton& other) {
  if (this != &other) *this = HybridAutomaton(other);
  return *this;
}

HybridAutomaton& HybridAutomaton::operator=(HybridAutomaton&& other) noexcept {
  if (this != &other) {
    name_ = std::move(other.name_);
    graph_ = std::move(other.graph_);
    out_edges_ = std::move(other.out_edges_);
    initial_location_ = other.initial_location_;
    initial_state_ = std::move(other.initial_state_);
    discrete_layout_ = std::move(other.discrete_layout_);
    initial_discrete_ = std::move(other.initial_discrete_);
    time_events_ = std::move(other.time_events_);
    declarations_ = std::move(other.declarations_);
    abstract_state_factory_ = std::move(other.abstract_state_factory_);
    reindex_edges();
  }
  return *this;
}

void HybridAutomaton::reindex_edges() {
  edges_.assign(boost::num_edges(graph_), AutomatonGraph::edge_descriptor{});
  for (auto [it, end] = boost::edges(graph_); it != end; ++it) edges_.at(graph_[*it].id) = *it;
}

std::optional<LocationId> HybridAutomaton::find_location(std::string_view name) const {
  for (LocationId v = 0; v < location_count(); ++v) {
    if (graph_[v].name == name) return v;
  }
  return std::nullopt;
}

LocationId HybridAutomaton::location_id(std::string_view name) const {
  if (auto id = find_location(name)) return *id;
  std::string known;
  for (LocationId v = 0; v < location_count(); ++v) known += (v ? ", " : "") + graph_[v].name;
  throw std::out_of_range("automaton '" + name_ + "' has no location '" + std::string(name) +
                          "'; known locations: " + known);
}

std::string HybridAutomaton::describe_edge(EdgeId id) const {
  return edge(id).label + " (" + location(source(id)).name + " → " + location(target(id)).name + ")";
}

int HybridAutomaton::max_dimension() const {
  int n = 0;
  for (LocationId v = 0; v < location_count(); ++v) n = std::max(n, graph_[v].dimension);
  return n;
}

}  // namespace trady
