#include "trady/automata/execution_context.hpp"

namespace trady {

ExecutionContext ExecutionContext::initial(const HybridAutomaton& automaton, std::uint64_t seed) {
  ExecutionContext c;
  c.time_s = 0.0;
  c.location = automaton.initial_location();
  c.state = automaton.initial_state();
  c.discrete = automaton.initial_discrete();
  c.random.seed(seed);
  c.seed = seed;
  c.abstract_state = automaton.make_abstract_state();
  return c;
}

}  // namespace trady
