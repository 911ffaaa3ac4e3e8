#pragma once
// A location (mode) of a hybrid automaton: its state space, flow, invariant and entry actions.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "trady/automata/state_layout.hpp"
#include "trady/guards/predicate.hpp"
#include "trady/guards/state.hpp"

namespace trady {

/// Index of a location in its automaton (a Boost.Graph vertex descriptor).
using LocationId = std::size_t;

/// The flow ẋ = f(t, x, d) of a location: writes ẋ (dim n(ℓ)) given time [s], the continuous
/// state x (dim n(ℓ)) and the automaton's discrete variables d (read-only during flow).
/// Must not throw for states the solver may visit; if it does, the run stops with an error.
using FlowFunction = std::function<void(double t, ConstStateRef x, ConstStateRef discrete, StateRef xdot)>;

/// A named mode with its own continuous state dimension.
struct Location {
  std::string name;
  int dimension = 0;   ///< n(ℓ) ≥ 1
  StateLayout layout;  ///< the named components (empty: x0, x1, … once the automaton is built)
  FlowFunction flow;
  Predicate invariant;                     ///< must hold while in the location (default: true)
  std::vector<std::string> entry_actions;  ///< discrete actions emitted on entry (HAL maps them)
  bool terminal = false;                   ///< a deliberate end: not reported as a deadlock

  /// One name per component, in state order.
  [[nodiscard]] std::vector<std::string> state_names() const { return layout.component_names(); }
};

}  // namespace trady
