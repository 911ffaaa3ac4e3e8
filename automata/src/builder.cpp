#include "trady/automata/builder.hpp"

#include <stdexcept>

namespace trady {

LocationBuilder& LocationBuilder::states(std::vector<std::string> names) {
  location_->layout = StateLayout::scalars(names);
  location_->dimension = location_->layout.dimension();
  return *this;
}

LocationBuilder& LocationBuilder::layout(StateLayout layout) {
  location_->layout = std::move(layout);
  location_->dimension = location_->layout.dimension();
  return *this;
}

LocationBuilder& LocationBuilder::dimension(int n) {
  location_->dimension = n;
  location_->layout = StateLayout{};
  return *this;
}

LocationBuilder& LocationBuilder::flow(FlowFunction f) {
  location_->flow = std::move(f);
  return *this;
}

LocationBuilder& LocationBuilder::flow(std::function<void(double t, ConstStateRef x, StateRef xdot)> f) {
  if (!f) {
    location_->flow = nullptr;
    return *this;
  }
  location_->flow = [g = std::move(f)](double t, ConstStateRef x, ConstStateRef, StateRef xdot) { g(t, x, xdot); };
  return *this;
}

LocationBuilder& LocationBuilder::invariant(Predicate p) {
  location_->invariant = std::move(p);
  return *this;
}

LocationBuilder& LocationBuilder::on_entry(std::string action) {
  location_->entry_actions.push_back(std::move(action));
  return *this;
}

LocationBuilder& LocationBuilder::terminal(bool is_terminal) {
  location_->terminal = is_terminal;
  return *this;
}

EdgeBuilder& EdgeBuilder::on(std::string label) {
  spec_->edge.label = std::move(label);
  return *this;
}

EdgeBuilder& EdgeBuilder::when(Predicate guard) {
  spec_->edge.guard = std::move(guard);
  return *this;
}

EdgeBuilder& EdgeBuilder::reset(ResetFunction r) {
  spec_->edge.reset = std::move(r);
  return *this;
}

EdgeBuilder& EdgeBuilder::reset(std::function<StateVector(double t, ConstStateRef x)> r) {
  if (!r) {
    spec_->edge.reset = nullptr;
    return *this;
  }
  spec_->edge.reset = [g = std::move(r)](double t, ConstStateRef x, StateRef) { return g(t, x); };
  return *this;
}

EdgeBuilder& EdgeBuilder::priority(int p) {
  spec_->edge.priority = p;
  return *this;
}

EdgeBuilder& EdgeBuilder::urgent(bool is_urgent) {
  spec_->edge.urgent = is_urgent;
  return *this;
}

EdgeBuilder& EdgeBuilder::action(std::string name) {
  spec_->edge.actions.push_back(std::move(name));
  return *this;
}

AutomatonBuilder::AutomatonBuilder(std::string name) : name_(std::move(name)) {}

LocationBuilder AutomatonBuilder::location(std::string name) {
  Location& loc = locations_.emplace_back();
  loc.name = std::move(name);
  return LocationBuilder(&loc);
}

EdgeBuilder AutomatonBuilder::edge(std::string source, std::string target) {
  EdgeSpec& e = edges_.emplace_back();
  e.source = std::move(source);
  e.target = std::move(target);
  e.edge.label = e.source + "->" + e.target;
  return EdgeBuilder(&e);
}

AutomatonBuilder& AutomatonBuilder::initial(std::string location, StateVector x0) {
  initial_location_ = std::move(location);
  initial_state_ = std::move(x0);
  return *this;
}

AutomatonBuilder& AutomatonBuilder::discrete(std::vector<std::string> names, StateVector initial_values) {
  return discrete(StateLayout::scalars(names), std::move(initial_values));
}

AutomatonBuilder& AutomatonBuilder::discrete(StateLayout layout, StateVector initial_values) {
  discrete_layout_ = std::move(layout);
  initial_discrete_ = std::move(initial_values);
  return *this;
}

AutomatonBuilder& AutomatonBuilder::every(std::string name, double period_s, TimeEventAction action, double phase_s) {
  time_events_.push_back(TimeEvent{std::move(name), period_s, phase_s, std::move(action)});
  return *this;
}

AutomatonBuilder& AutomatonBuilder::every(std::string name, double period_s, SimpleTimeEventAction action,
                                          double phase_s) {
  TimeEventAction wrapped;
  if (action) {
    wrapped = [f = std::move(action)](Tick& tick) { f(tick.time_s, tick.location, tick.state, tick.discrete); };
  }
  return every(std::move(name), period_s, std::move(wrapped), phase_s);
}

InputBuilder& InputBuilder::parameter(std::string name, std::string unit, double default_value, double min, double max,
                                      std::string description) {
  spec_->parameters.push_back(
      ParameterSpec{std::move(name), std::move(unit), default_value, min, max, std::move(description)});
  return *this;
}

InputBuilder& InputBuilder::apply(InputAction action) {
  spec_->apply = std::move(action);
  return *this;
}

InputBuilder& InputBuilder::describe(std::string description) {
  spec_->description = std::move(description);
  return *this;
}

InputBuilder AutomatonBuilder::input(std::string name) {
  InputSpec& spec = inputs_.emplace_back();
  spec.name = std::move(name);
  return InputBuilder(&spec);
}

AutomatonBuilder& AutomatonBuilder::action(std::string name, std::string description) {
  declarations_.actions.push_back(ActionSpec{std::move(name), std::move(description)});
  return *this;
}

AutomatonBuilder& AutomatonBuilder::parameter(std::string name, std::string unit, double default_value, double min,
                                              double max, std::string description) {
  declarations_.parameters.push_back(
      ParameterSpec{std::move(name), std::move(unit), default_value, min, max, std::move(description)});
  return *this;
}

AutomatonBuilder& AutomatonBuilder::abstract_state(std::function<std::any()> factory) {
  abstract_state_factory_ = std::move(factory);
  return *this;
}

AutomatonSpec AutomatonBuilder::spec() const {
  AutomatonSpec s;
  s.name = name_;
  s.locations.assign(locations_.begin(), locations_.end());
  s.edges.assign(edges_.begin(), edges_.end());
  s.initial_location = initial_location_;
  s.initial_state = initial_state_;
  s.discrete_layout = discrete_layout_;
  s.initial_discrete = initial_discrete_;
  s.time_events = time_events_;
  s.declarations = declarations_;
  s.declarations.inputs.assign(inputs_.begin(), inputs_.end());
  s.abstract_state_factory = abstract_state_factory_;
  return s;
}

std::vector<ValidationProblem> AutomatonBuilder::problems() const { return validate(spec()); }

HybridAutomaton AutomatonBuilder::build() const { return HybridAutomaton::from_spec(spec()); }

}  // namespace trady
