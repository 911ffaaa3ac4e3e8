#pragma once
// Periodic time events: sampled controllers and other clocked updates.

#include <any>
#include <functional>
#include <random>
#include <string>

#include "trady/automata/location.hpp"
#include "trady/guards/state.hpp"

namespace trady {

/// What a time event sees at its tick: it may change the state (same dimension) and the discrete
/// variables in place, and draw from the run's own random stream (seeded per run, never global).
struct Tick {
  double time_s;
  LocationId location;  ///< the current location
  StateRef state;       ///< dim n(location)
  StateRef discrete;
  std::mt19937_64& random;
  std::any& abstract_state;  ///< the run's abstract state (ExecutionContext::abstract_state)
};

using TimeEventAction = std::function<void(Tick& tick)>;
/// The common case that needs neither the location's random stream nor a Tick.
using SimpleTimeEventAction = std::function<void(double t, LocationId location, StateRef x, StateRef discrete)>;

/// An event at t = phase + k·period, k = 0, 1, … (hit exactly with CVODE's stop time).
struct TimeEvent {
  std::string name;
  double period_s = 0.0;
  double phase_s = 0.0;
  TimeEventAction action;
};

}  // namespace trady
