#pragma once
// An edge (discrete transition) of a hybrid automaton.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "trady/guards/predicate.hpp"
#include "trady/guards/state.hpp"

namespace trady {

/// Index of an edge in its automaton, in the order edges were declared.
using EdgeId = std::size_t;

/// The reset x' = r(t, x, d) of an edge: maps the source state (dim n(source)) to the target state
/// (dim n(target)); may update the discrete variables d in place. An empty function is the identity
/// (allowed only between locations of equal dimension).
using ResetFunction = std::function<StateVector(double t, ConstStateRef x, StateRef discrete)>;

/// A transition source → target.
///
/// Firing rule (continuous semantics): an edge fires when its guard becomes true along the flow
/// (one of its conjuncts crosses zero in its direction while the others hold), or when the
/// invariant is about to be left while the guard holds. An *urgent* edge also fires at once
/// whenever it is enabled on entry to its source location (zero time passes). Among enabled edges
/// the highest priority wins.
struct Edge {
  EdgeId id = 0;
  std::string label;    ///< event name, e.g. "bounce"
  Predicate guard;      ///< default: true
  ResetFunction reset;  ///< default: identity
  int priority = 0;     ///< larger wins
  bool urgent = false;
  std::vector<std::string> actions;  ///< discrete actions emitted when the edge fires
};

}  // namespace trady
