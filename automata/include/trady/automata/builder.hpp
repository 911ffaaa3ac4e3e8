#pragma once
// A builder that reads like the automaton's diagram:
//
//   AutomatonBuilder b("thermostat");
//   b.location("off").states({"x"}).flow(...).invariant(...);
//   b.location("on").states({"x"}).flow(...);
//   b.edge("off", "on").on("heat").when(x_at_most_18);
//   b.edge("on", "off").on("rest").when(x_at_least_22);
//   b.initial("off", x0);
//   HybridAutomaton h = b.build();

#include <any>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "trady/automata/automaton_spec.hpp"
#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/validation.hpp"

namespace trady {

class AutomatonBuilder;

/// Fluent setter for one location; obtained from AutomatonBuilder::location.
class LocationBuilder {
 public:
  /// Names the state components (one scalar each); sets the dimension to their count.
  /// @throws std::invalid_argument for a name StateLayout rejects.
  LocationBuilder& states(std::vector<std::string> names);
  /// The state as named segments with units; sets the dimension to the layout's.
  LocationBuilder& layout(StateLayout layout);
  /// Sets the dimension with default names x0, x1, …
  LocationBuilder& dimension(int n);
  LocationBuilder& flow(FlowFunction f);
  /// Flow that does not read the discrete variables.
  LocationBuilder& flow(std::function<void(double t, ConstStateRef x, StateRef xdot)> f);
  LocationBuilder& invariant(Predicate p);
  LocationBuilder& on_entry(std::string action);
  LocationBuilder& terminal(bool is_terminal = true);

 private:
  friend class AutomatonBuilder;
  explicit LocationBuilder(Location* location) : location_(location) {}
  Location* location_;
};

/// Fluent setter for one edge; obtained from AutomatonBuilder::edge.
class EdgeBuilder {
 public:
  /// The event label.
  EdgeBuilder& on(std::string label);
  EdgeBuilder& when(Predicate guard);
  EdgeBuilder& reset(ResetFunction r);
  /// Reset that does not touch the discrete variables.
  EdgeBuilder& reset(std::function<StateVector(double t, ConstStateRef x)> r);
  EdgeBuilder& priority(int p);
  EdgeBuilder& urgent(bool is_urgent = true);
  EdgeBuilder& action(std::string name);

 private:
  friend class AutomatonBuilder;
  explicit EdgeBuilder(EdgeSpec* spec) : spec_(spec) {}
  EdgeSpec* spec_;
};

/// Collects an AutomatonSpec; build() validates it.
/// Declares one input: its parameters (in the order a timeline gives the arguments) and what it does.
class InputBuilder {
 public:
  /// A parameter [unit] with its default and closed range [min, max].
  InputBuilder& parameter(std::string name, std::string unit, double default_value, double min, double max,
                          std::string description = "");
  InputBuilder& apply(InputAction action);
  InputBuilder& describe(std::string description);

 private:
  friend class AutomatonBuilder;
  explicit InputBuilder(InputSpec* spec) : spec_(spec) {}
  InputSpec* spec_;
};

class AutomatonBuilder {
 public:
  explicit AutomatonBuilder(std::string name);

  /// Declares a location (declaring a name twice is reported by build()).
  LocationBuilder location(std::string name);
  /// Declares an edge source → target (names are resolved by build()).
  EdgeBuilder edge(std::string source, std::string target);
  AutomatonBuilder& initial(std::string location, StateVector x0);
  /// The discrete variables, one scalar per name, and their initial values.
  AutomatonBuilder& discrete(std::vector<std::string> names, StateVector initial_values);
  /// The discrete variables as named segments, and their initial values.
  AutomatonBuilder& discrete(StateLayout layout, StateVector initial_values);
  /// Declares an input event (see trady/automata/declarations.hpp).
  InputBuilder input(std::string name);
  /// Declares an action that edges and entry actions may emit (and a deployment must bind).
  AutomatonBuilder& action(std::string name, std::string description = "");
  /// Declares a parameter of the automaton [unit] with its default and range.
  AutomatonBuilder& parameter(std::string name, std::string unit, double default_value, double min, double max,
                              std::string description = "");
  /// How each run makes its initial abstract state (ExecutionContext::abstract_state).
  AutomatonBuilder& abstract_state(std::function<std::any()> factory);
  /// A periodic time event at phase_s + k·period_s.
  AutomatonBuilder& every(std::string name, double period_s, TimeEventAction action, double phase_s = 0.0);
  AutomatonBuilder& every(std::string name, double period_s, SimpleTimeEventAction action, double phase_s = 0.0);

  /// The description collected so far.
  [[nodiscard]] AutomatonSpec spec() const;
  /// Problems build() would report.
  [[nodiscard]] std::vector<ValidationProblem> problems() const;
  /// @throws InvalidAutomaton listing every problem.
  [[nodiscard]] HybridAutomaton build() const;

 private:
  // Deques keep element addresses stable for the fluent sub-builders.
  std::string name_;
  std::deque<Location> locations_;
  std::deque<EdgeSpec> edges_;
  std::optional<std::string> initial_location_;
  StateVector initial_state_;
  StateLayout discrete_layout_;
  StateVector initial_discrete_;
  std::vector<TimeEvent> time_events_;
  std::deque<InputSpec> inputs_;
  AutomatonInterface declarations_;  ///< actions and parameters (inputs live in inputs_ while building)
  std::function<std::any()> abstract_state_factory_;
};

}  // namespace trady
