#pragma once
// Event-accurate simulation of a hybrid automaton with SUNDIALS CVODE.

#include "trady/automata/execution_context.hpp"
#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/simulation_options.hpp"
#include "trady/automata/trace.hpp"

namespace trady {

/// Runs a HybridAutomaton. Continuous modes are integrated with CVODE (BDF + dense linear solver
/// by default); guard conjuncts are CVODE root functions with their directions; time events are hit
/// exactly with CVODE's stop time. The simulator keeps no run data: run() may be called from
/// several threads at once with different contexts.
class Simulator {
 public:
  /// @throws std::invalid_argument when an option is out of range (the message names it).
  Simulator(const HybridAutomaton& automaton, SimulationOptions options);

  /// From the automaton's initial condition at options.start_time_s.
  [[nodiscard]] SimulationResult run() const;
  /// From `context` (advanced in place to the final time, location and state).
  [[nodiscard]] SimulationResult run(ExecutionContext& context) const;
  /// With a timeline of the automaton's declared inputs (each applied at its time, after the guard
  /// sample and before the time events of that instant).
  /// @throws std::invalid_argument for a timeline check_timeline() rejects.
  [[nodiscard]] SimulationResult run(const InputTimeline& inputs) const;
  [[nodiscard]] SimulationResult run(ExecutionContext& context, const InputTimeline& inputs) const;

  [[nodiscard]] const SimulationOptions& options() const { return options_; }
  [[nodiscard]] const HybridAutomaton& automaton() const { return automaton_; }

 private:
  const HybridAutomaton& automaton_;
  SimulationOptions options_;
};

}  // namespace trady
