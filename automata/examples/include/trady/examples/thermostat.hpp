#pragma once
// Thermostat: "off" (ẋ = −a x) and "on" (ẋ = h − a x), switching at the low and high thresholds.

#include <vector>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/model.hpp"
#include "trady/automata/simulation_options.hpp"

namespace trady::examples {

struct ThermostatParameters {
  double initial_temperature = 20.0;  ///< starts "off"; must lie in (low, high]
  double low_threshold = 18.0;        ///< off → on when x falls to it
  double high_threshold = 22.0;       ///< on → off when x rises to it
  double decay_rate_per_s = 0.1;      ///< a
  double heating_rate = 5.0;          ///< h; needs h/a > high_threshold
};

/// Two locations of dimension 1 with invariants x ≥ low (off) and x ≤ high (on).
/// @throws std::invalid_argument when the parameters admit no periodic switching.
HybridAutomaton make_thermostat(const ThermostatParameters& parameters = {});
/// The parameters for values in the order the automaton declares them (none: the defaults).
ThermostatParameters thermostat_parameters(const ParameterValues& values);

/// Closed form: off from x0 reaches low after (1/a) ln(x0/low); on from low reaches high after
/// (1/a) ln((h/a − low)/(h/a − high)); off from high reaches low after (1/a) ln(high/low).
std::vector<double> thermostat_switch_times(const ThermostatParameters& parameters, int count);
/// Adams, rtol 1e-10, atol 1e-12, long enough for 21 switches.
SimulationOptions thermostat_options(const ThermostatParameters& parameters = {});

}  // namespace trady::examples
