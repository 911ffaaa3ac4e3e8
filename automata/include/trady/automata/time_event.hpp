#pragma once
// Periodic time events: sampled controllers and other clocked updates.

#include <functional>
#include <string>

#include "trady/automata/location.hpp"
#include "trady/guards/state.hpp"

namespace trady {

/// Updates state and discrete variables in place at a tick; `location` is the current location.
using TimeEventAction = std::function<void(double t, LocationId location, StateRef x, StateRef discrete)>;

/// An event at t = phase + k·period, k = 0, 1, … (hit exactly with CVODE's stop time).
struct TimeEvent {
  std::string name;
  double period_s = 0.0;
  double phase_s = 0.0;
  TimeEventAction action;
};

}  // namespace trady
