#pragma once
// The mutable data of one run: time, location, state, discrete variables, random stream.

#include <any>
#include <cstdint>
#include <random>

#include "trady/automata/hybrid_automaton.hpp"

namespace trady {

/// Run data kept apart from the immutable HybridAutomaton (Drake's System/Context split). One
/// automaton can drive many contexts in parallel.
struct ExecutionContext {
  double time_s = 0.0;
  LocationId location = 0;
  StateVector state;       ///< dim n(location)
  StateVector discrete;    ///< the automaton's discrete variables
  std::mt19937_64 random;  ///< the run's own random stream (seeded, never global)
  /// Run data that is not a vector of doubles — e.g. a sampled controller's memory (integrators,
  /// gains scheduled at a switch) — read and written by time events (Drake's abstract state).
  std::any abstract_state;
  std::uint64_t seed = 0;

  /// The automaton's initial condition at t = 0, with a random stream seeded by `seed`.
  static ExecutionContext initial(const HybridAutomaton& automaton, std::uint64_t seed = 0);
};

}  // namespace trady
