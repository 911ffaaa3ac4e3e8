#pragma once
// Settings of one simulation run.

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace trady {

/// The integrator of the continuous phases: one of CVODE's linear multistep methods, or an
/// explicit adaptive Runge–Kutta method of ARKODE's ERKStep (named by its Butcher table).
enum class Integrator {
  kBdf,    ///< CVODE: backward differentiation formulas, Newton iteration with a dense linear solver
  kAdams,  ///< CVODE: Adams–Moulton (non-stiff problems), also with Newton iteration and the dense solver
  /// CVODE: Adams–Moulton with fixed-point iteration: no Jacobian and no linear algebra, the cheapest
  /// multistep choice for non-stiff problems whose steps are short anyway.
  kAdamsFixedPoint,
  /// ERKStep, Bogacki–Shampine 3(2), 4 stages: cheap per step at loose tolerances.
  kErkBogackiShampine,
  /// ERKStep, Dormand–Prince 5(4), 7 stages (first same as last).
  kErkDormandPrince,
  /// ERKStep, Verner 6(5), 8 stages: for tight tolerances.
  kErkVerner,
};

/// Every integrator, in declaration order (for parsers and help texts).
inline constexpr std::array<Integrator, 6> kIntegrators{Integrator::kBdf,
                                                        Integrator::kAdams,
                                                        Integrator::kAdamsFixedPoint,
                                                        Integrator::kErkBogackiShampine,
                                                        Integrator::kErkDormandPrince,
                                                        Integrator::kErkVerner};

/// A one-step explicit Runge–Kutta method (ARKODE), as opposed to CVODE's multistep methods.
constexpr bool is_explicit_runge_kutta(Integrator i) {
  return i == Integrator::kErkBogackiShampine || i == Integrator::kErkDormandPrince || i == Integrator::kErkVerner;
}

/// How guards are evaluated.
enum class GuardSemantics {
  kContinuous,  ///< guard conjuncts are CVODE root functions; jumps at the located crossing time
  kSampled,     ///< guards (and invariants) are checked at ticks of sample_period_s, as on hardware
};

/// Zeno detection; either rule stops the run with status kZeno.
///  1. sliding window: more than max_jumps jumps within the last window_s seconds;
///  2. accumulation: the last geometric_jumps inter-jump intervals shrink strictly and their
///     geometric extrapolation puts the accumulation time less than accumulation_horizon_s ahead.
/// Rule 2 stops fast-converging cascades (a ball with low restitution) before their states fall
/// below the solver's absolute tolerance, where the integration would be meaningless.
struct ZenoOptions {
  double window_s = 0.02;
  int max_jumps = 20;
  int geometric_jumps = 8;
  double accumulation_horizon_s = 2.5e-4;
};

struct SimulationOptions {
  double start_time_s = 0.0;  ///< used only by Simulator::run() without a context
  double end_time_s = 10.0;
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;
  Integrator integrator = Integrator::kBdf;
  double max_step_s = 0.0;      ///< 0: no limit
  long max_steps = 10'000'000;  ///< over the whole run; exceeded → status kSolverFailure
  /// Asked after every solver step (when set): true stops the run there with status kInterrupted,
  /// its trace and events up to that time kept (a Ctrl-C that loses nothing). Must be cheap.
  std::function<bool()> stop_requested;

  /// Samples of the trace every output_period_s from CVODE's dense output (0: events only).
  double output_period_s = 0.01;

  /// A conjunct holds when g ≥ −guard_tolerance (absolute, in the conjunct's own unit). A conjunct
  /// whose root CVODE has just located counts as holding whatever its residual.
  double guard_tolerance = 1e-12;
  /// After a jump, root functions of the new location with |g| ≤ root_hysteresis at the jump
  /// state are shifted by that value so they read exactly zero there: CVODE keeps them inactive
  /// until they move away, so a root just handled is not found again at the same instant.
  double root_hysteresis = 1e-10;
  /// Bound on jumps at one instant (urgent edges enabled on entry).
  int max_event_iterations = 32;
  ZenoOptions zeno;

  GuardSemantics guard_semantics = GuardSemantics::kContinuous;
  double sample_period_s = 0.025;  ///< tick of the sampled semantics (40 Hz)
  /// Once a terminal location is entered, the run ends this long after (status kCompleted), so a
  /// mission that finished or aborted early does not integrate to end_time_s. +∞: run to end_time_s.
  double terminal_dwell_s = std::numeric_limits<double>::infinity();
};

constexpr std::string_view to_string(Integrator i) {
  switch (i) {
    case Integrator::kBdf:
      return "bdf";
    case Integrator::kAdams:
      return "adams";
    case Integrator::kAdamsFixedPoint:
      return "adams_fixed_point";
    case Integrator::kErkBogackiShampine:
      return "erk_bogacki_shampine";
    case Integrator::kErkDormandPrince:
      return "erk_dormand_prince";
    case Integrator::kErkVerner:
      return "erk_verner";
  }
  return "?";
}
/// The integrator named `name` (to_string's names), or nothing.
constexpr std::optional<Integrator> parse_integrator(std::string_view name) {
  for (Integrator i : kIntegrators) {
    if (to_string(i) == name) return i;
  }
  return std::nullopt;
}
/// "bdf, adams, …" for messages.
inline std::string integrator_names() {
  std::string names;
  for (Integrator i : kIntegrators) names += (names.empty() ? "" : ", ") + std::string(to_string(i));
  return names;
}
constexpr std::string_view to_string(GuardSemantics s) {
  return s == GuardSemantics::kContinuous ? "continuous" : "sampled";
}

}  // namespace trady
