#pragma once
// The shipped examples by name, for the command line and the benchmarks.

#include <string>
#include <string_view>
#include <vector>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/model.hpp"
#include "trady/automata/simulation_options.hpp"

namespace trady::examples {

/// "bouncing_ball", "thermostat", "merging_bodies".
std::vector<std::string> example_names();
/// The example with default parameters.
/// @throws std::invalid_argument naming the unknown example and listing the known ones.
HybridAutomaton make_example(std::string_view name);
/// Its recommended simulation options.
SimulationOptions example_options(std::string_view name);
/// Adds every example as a model (its declared parameters, its build and options per value).
void register_examples(ModelRegistry& registry);

}  // namespace trady::examples
