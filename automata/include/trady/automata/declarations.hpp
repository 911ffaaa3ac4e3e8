#pragma once
// What an automaton declares about its boundary: the inputs it accepts (external events with typed
// parameters: an operator command, a push, a fault), the actions its edges and entry actions may
// emit (what a deployment binds to device commands), and its parameters (what a campaign draws and
// a falsifier searches). A run takes an InputTimeline of declared inputs; a property test generates
// one from the declarations' ranges.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "trady/automata/time_event.hpp"

namespace trady {

/// A named real value with its unit, default and closed range [min, max].
struct ParameterSpec {
  std::string name;
  std::string unit;  ///< e.g. "N", "s", "" for a dimensionless value or an index
  double default_value = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::string description;
};

/// What an input does when it arrives: it may change the state (same dimension) and the discrete
/// variables in place, like a time event; `arguments` are its parameters in declaration order.
using InputAction = std::function<void(Tick& tick, std::span<const double> arguments)>;

/// A declared input event.
struct InputSpec {
  std::string name;
  std::vector<ParameterSpec> parameters;
  InputAction apply;
  std::string description;
};

/// A declared action (a name edges and entry actions may emit).
struct ActionSpec {
  std::string name;
  std::string description;
};

/// The declarations of one automaton.
struct AutomatonInterface {
  std::vector<InputSpec> inputs;
  std::vector<ActionSpec> actions;
  std::vector<ParameterSpec> parameters;

  /// Index into inputs / actions / parameters by name, or −1.
  [[nodiscard]] int input_index(const std::string& name) const;
  [[nodiscard]] int action_index(const std::string& name) const;
  [[nodiscard]] int parameter_index(const std::string& name) const;
};

/// One input arriving at a time, with its arguments (one per declared parameter, in order).
struct InputEvent {
  double time_s = 0.0;
  std::string input;
  std::vector<double> arguments;
};

/// Inputs in time order (events at the same time keep their order).
using InputTimeline = std::vector<InputEvent>;

/// Checks a timeline against the declarations: known inputs (the nearest declared name is
/// suggested), one argument per parameter, each within its range, finite, non-decreasing times.
/// @throws std::invalid_argument naming the event (index, time, input) and what to fix.
void check_timeline(const AutomatonInterface& declarations, const InputTimeline& timeline);

}  // namespace trady
