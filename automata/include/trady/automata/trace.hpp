#pragma once
// What a run produces: trace samples, the event log, solver statistics and the outcome.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trady/automata/hybrid_automaton.hpp"

namespace trady {

enum class SampleKind {
  kOutput,    ///< a sample at the output rate (CVODE dense output)
  kPreJump,   ///< the exact state just before a jump
  kPostJump,  ///< the exact state just after a jump
  kInitial,
  kFinal,
};

struct TraceSample {
  double time_s = 0.0;
  LocationId location = 0;
  SampleKind kind = SampleKind::kOutput;
  StateVector state;     ///< dim n(location)
  StateVector discrete;  ///< the discrete variables held at time_s (after the jump for kPostJump)
};

/// One discrete jump.
struct EventRecord {
  double time_s = 0.0;
  EdgeId edge = 0;
  LocationId from = 0;
  LocationId to = 0;
  std::string label;
  double guard_robustness = 0.0;  ///< min_k g_k at the pre-jump state (+∞ for a trivial guard)
  int iteration = 0;              ///< index of this jump among jumps at the same instant
  StateVector pre_state;
  StateVector post_state;
  StateVector pre_discrete;          ///< the discrete variables before the reset
  StateVector post_discrete;         ///< and after it
  std::vector<std::string> actions;  ///< edge actions then entry actions of the target
};

/// Counters summed over every solver instance of the run.
struct SolverStatistics {
  long steps = 0;
  long rhs_evaluations = 0;
  long root_evaluations = 0;
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  long reinitializations = 0;  ///< CVodeReInit after a jump or tick (same dimension)
  long solver_rebuilds = 0;    ///< new CVODE instances (dimension changed)
  long time_events = 0;
  long inputs = 0;  ///< inputs of the run's timeline applied
  long jumps = 0;
  long nondeterministic_choices = 0;  ///< instants where several highest-priority edges were enabled
};

enum class RunStatus {
  kCompleted,            ///< reached end_time_s
  kZeno,                 ///< too many jumps in the sliding window
  kInvariantViolation,   ///< invariant left with no enabled edge
  kEventIterationLimit,  ///< more than max_event_iterations jumps at one instant
  kResetError,           ///< a reset returned the wrong dimension or threw
  kModelError,           ///< a flow, guard or time event threw
  kSolverFailure,        ///< CVODE failed (message carries its return code)
  kInterrupted,          ///< SimulationOptions::stop_requested asked to stop (the trace ends there)
};

std::string_view to_string(RunStatus status);

struct ZenoReport {
  double accumulation_time_estimate_s = 0.0;  ///< geometric extrapolation of the jump intervals
  int jumps_in_window = 0;
  std::vector<std::string> edges_involved;   ///< "label (from → to)" of the jumps in the window
  std::vector<std::string> guards_involved;  ///< the guards of those edges
};

/// Something a user should see although the run went on (merged by kind and subject, counted).
struct RunWarning {
  /// `guard_holds_on_entry`: a non-urgent edge's guard already held (by more than the root band,
  /// max(guard_tolerance, root_hysteresis)) when its location was entered
  /// (continuous semantics: it waits for a crossing that may never come); `nondeterministic_choice`:
  /// several highest-priority edges were enabled and declaration order chose; `rounding_tie`: two
  /// guards crossed within 1e-12 s of each other in different solver returns, so rounding ordered them.
  std::string kind;
  double time_s = 0.0;  ///< the first occurrence
  std::string message;  ///< of the first occurrence
  long count = 1;       ///< occurrences in the run
};

struct SimulationResult {
  RunStatus status = RunStatus::kCompleted;
  std::string message;  ///< empty when completed; otherwise what happened, where, when
  double final_time_s = 0.0;
  LocationId final_location = 0;
  StateVector final_state;
  StateVector final_discrete;
  std::vector<TraceSample> trace;
  std::vector<EventRecord> events;
  SolverStatistics statistics;
  std::optional<ZenoReport> zeno;
  std::vector<RunWarning> warnings;

  [[nodiscard]] bool ok() const { return status == RunStatus::kCompleted; }
};

}  // namespace trady
