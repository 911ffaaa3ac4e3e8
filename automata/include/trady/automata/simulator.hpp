#pragma once
// Event-accurate simulation of a hybrid automaton with SUNDIALS (CVODE or ARKODE's ERKStep).

#include <memory>

#include "trady/automata/execution_context.hpp"
#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/simulation_options.hpp"
#include "trady/automata/trace.hpp"

namespace trady {

namespace detail {
struct SolverCarryState;
}

/// The integrator a run leaves for the next run of the same context, which continues from its end
/// (a plant advanced cycle by cycle, a harness that runs a mission in segments). A one-step method
/// then keeps its step size across the segments, so a run in segments takes the steps one run takes.
/// Without a carry every run starts a fresh integrator (for CVODE, which restarts at every time
/// event anyway, that is the same). A carry whose integrator, tolerances or dimension do not match
/// the next run's is discarded. Not for concurrent runs.
class SolverCarry {
 public:
  SolverCarry();
  ~SolverCarry();
  SolverCarry(SolverCarry&&) noexcept;
  SolverCarry& operator=(SolverCarry&&) noexcept;
  [[nodiscard]] detail::SolverCarryState& state() { return *state_; }

 private:
  std::unique_ptr<detail::SolverCarryState> state_;
};

/// Runs a HybridAutomaton. Continuous modes are integrated with CVODE (BDF + dense linear solver
/// by default) or ARKODE's explicit Runge–Kutta stepper (SimulationOptions::integrator); guard
/// conjuncts are root functions with their directions; time events are hit exactly with the
/// integrator's stop time. The simulator keeps no run data: run() may be called from several
/// threads at once with different contexts.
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
  /// Continuing with the integrator `carry` holds from the previous run of this context.
  [[nodiscard]] SimulationResult run(ExecutionContext& context, const InputTimeline& inputs, SolverCarry& carry) const;

  [[nodiscard]] const SimulationOptions& options() const { return options_; }
  [[nodiscard]] const HybridAutomaton& automaton() const { return automaton_; }

 private:
  const HybridAutomaton& automaton_;
  SimulationOptions options_;
};

}  // namespace trady
