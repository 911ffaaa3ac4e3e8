#pragma once
// Software in the loop for any automaton: the world is the automaton's own continuous dynamics.
// Between two instants the state follows the flow of the location the executor is in (CVODE,
// through the Simulator, on a copy of the automaton that keeps its locations and flows and drops
// its edges, invariants and time events), starting from the executor's state after the instant; a
// measurement is that whole state. An executor run on this world and a Simulator run in sampled
// guard semantics integrate the same flows between the same instants.

#include <memory>
#include <optional>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/simulation_options.hpp"
#include "trady/hal/automaton_executor.hpp"

namespace trady::hal {

class FlowWorld final : public ExecutorWorld {
 public:
  /// `integration`: the solver settings (integrator, tolerances, max_step_s) of the simulator run
  /// this world stands in for. `automaton` must outlive the world.
  FlowWorld(const HybridAutomaton& automaton, SimulationOptions integration);

  bool measure(ExecutionContext& onboard, std::string& error) noexcept override;
  bool advance_to(const ExecutionContext& onboard, double time_s, std::string& error) noexcept override;

 private:
  std::shared_ptr<const HybridAutomaton> flows_;  ///< the automaton's locations and flows only
  SimulationOptions integration_;
  std::optional<ExecutionContext> world_;  ///< empty until the first advance: the onboard state is the world's
};

}  // namespace trady::hal
