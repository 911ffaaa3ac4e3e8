#pragma once
// The plain description of a hybrid automaton before validation: locations and edges by name.

#include <any>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "trady/automata/declarations.hpp"
#include "trady/automata/edge.hpp"
#include "trady/automata/location.hpp"
#include "trady/automata/time_event.hpp"

namespace trady {

/// An edge whose endpoints are still names (resolved by validation).
struct EdgeSpec {
  std::string source;
  std::string target;
  Edge edge;
};

/// Everything a HybridAutomaton is made of. Built by AutomatonBuilder or by hand (tests generate
/// malformed ones); checked by validate() before an automaton is made from it.
struct AutomatonSpec {
  std::string name;
  std::vector<Location> locations;
  std::vector<EdgeSpec> edges;
  std::optional<std::string> initial_location;
  StateVector initial_state;
  StateLayout discrete_layout;  ///< names of the discrete variables (dimension = initial_discrete.size())
  StateVector initial_discrete;
  std::vector<TimeEvent> time_events;
  /// Declared inputs, actions and parameters. Every action an edge or an entry action emits must
  /// be declared here.
  AutomatonInterface declarations;
  /// Makes a run's initial abstract state (see ExecutionContext::abstract_state); may be empty.
  std::function<std::any()> abstract_state_factory;
};

}  // namespace trady
