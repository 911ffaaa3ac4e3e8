#pragma once
// Settings of one simulation run.

#include <string_view>

namespace trady {

/// CVODE's linear multistep method.
enum class Integrator {
  kBdf,    ///< backward differentiation formulas with Newton iteration and a dense linear solver
  kAdams,  ///< Adams–Moulton with fixed-point iteration (non-stiff problems)
};

/// How guards are evaluated.
enum class GuardSemantics {
  kContinuous,  ///< guard conjuncts are CVODE root functions; jumps at the located crossing time
  kSampled,     ///< guards (and invariants) are checked at ticks of sample_period_s, as on hardware
};

/// Sliding-window Zeno detection: more than max_jumps jumps within window_s stops the run.
struct ZenoOptions {
  double window_s = 0.02;
  int max_jumps = 20;
};

struct SimulationOptions {
  double start_time_s = 0.0;  ///< used only by Simulator::run() without a context
  double end_time_s = 10.0;
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;
  Integrator integrator = Integrator::kBdf;
  double max_step_s = 0.0;  ///< 0: no limit
  long max_steps = 10'000'000;  ///< over the whole run; exceeded → status kSolverFailure

  /// Samples of the trace every output_period_s from CVODE's dense output (0: events only).
  double output_period_s = 0.01;

  /// A conjunct holds when g ≥ −guard_tolerance.
  double guard_tolerance = 1e-9;
  /// After a jump, root functions of the new location with |g| ≤ root_hysteresis at the jump
  /// state are masked until they move farther away from zero, so a root just handled is not
  /// found again at the same instant.
  double root_hysteresis = 1e-10;
  /// Bound on jumps at one instant (urgent edges enabled on entry).
  int max_event_iterations = 32;
  ZenoOptions zeno;

  GuardSemantics guard_semantics = GuardSemantics::kContinuous;
  double sample_period_s = 0.025;  ///< tick of the sampled semantics (40 Hz)
};

constexpr std::string_view to_string(Integrator i) { return i == Integrator::kBdf ? "bdf" : "adams"; }
constexpr std::string_view to_string(GuardSemantics s) {
  return s == GuardSemantics::kContinuous ? "continuous" : "sampled";
}

}  // namespace trady
