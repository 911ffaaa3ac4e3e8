#pragma once
// The one discrete semantics of a hybrid automaton: which edge fires, what a jump does, how urgent
// edges settle at one instant, when an invariant is violated, which warnings a run earns, and on
// which instants the guard samples and time events fall. Every driver calls these rules and none
// keeps a copy: the Simulator between its solver returns, the HAL executor between its control
// cycles, the property checks when they ask which edges a state enables.
//
// The rules (docs/architecture.md, "Event semantics"):
//  - An edge is enabled when every conjunct of its guard holds within guard_tolerance; conjuncts
//    the driver reports as just located roots hold by construction.
//  - Choice: the first eligible, enabled edge in out_edges() order (priority, highest first, then
//    declaration order). A second enabled edge of the same priority is a tie: counted in
//    SolverStatistics::nondeterministic_choices and reported once as a warning.
//  - A jump applies the reset (dimension change allowed), records pre- and post-jump states and the
//    edge's actions followed by the target's entry actions. At most max_event_iterations jumps at
//    one instant; Zeno rules over the recent jumps.
//  - Settling: at an instant, urgent enabled edges fire until none is enabled. Then the location
//    must stay inside its invariant: if the invariant does not hold, or the state is on its boundary
//    with the flow pointing out, an enabled edge must leave; otherwise the run stops with
//    kInvariantViolation at that instant.
//  - The tick grid (TickGrid): sample instants origin + j·sample_period_s (sampled semantics), the
//    inputs of the run's timeline, and time-event ticks phase + k·period; instants within rounding
//    of each other are one instant, at which the guard sample comes first, then the inputs in
//    timeline order, then the time events in declaration order, then settling.
// The stepper's rules never throw: each returns a StepOutcome.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "trady/automata/declarations.hpp"
#include "trady/automata/execution_context.hpp"
#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/simulation_options.hpp"
#include "trady/automata/trace.hpp"

namespace trady {

/// Why a run stops (a status other than kCompleted, and what happened, where and when).
struct RunStop {
  RunStatus status = RunStatus::kModelError;
  std::string message;
};

/// What one rule application did: whether a jump happened, and whether the run must stop.
struct StepOutcome {
  bool jumped = false;
  std::optional<RunStop> stop;
  [[nodiscard]] bool ok() const { return !stop.has_value(); }
};

/// Conjunct `conjunct` of edge `edge`'s guard, located by the driver as a root crossed in its direction.
struct CrossedConjunct {
  EdgeId edge = 0;
  std::size_t conjunct = 0;
  friend bool operator<(const CrossedConjunct& a, const CrossedConjunct& b) {
    return std::pair(a.edge, a.conjunct) < std::pair(b.edge, b.conjunct);
  }
};

/// What falls on one instant of the tick grid.
struct DueAtInstant {
  double time_s = 0.0;
  bool sample = false;                    ///< a guard sample (sampled semantics)
  std::vector<const InputEvent*> inputs;  ///< inputs of the run's timeline, in timeline order
  std::vector<std::size_t> time_events;   ///< indices into time_events(), declaration order
  [[nodiscard]] bool empty() const { return !sample && inputs.empty() && time_events.empty(); }
};

/// The instants of guard samples, inputs and time events from a start time on, as one grid. Ticks
/// are counted (phase + k·period), never summed, so they do not drift; instants within
/// 4 ulp·max(1, |t|) of each other are one instant, at the earliest of them.
class TickGrid {
 public:
  /// All of the automaton's time events, and the guard samples when `options.guard_semantics` is
  /// kSampled (origin start_time_s). Ticks before start_time_s are skipped.
  TickGrid(const HybridAutomaton& automaton, const SimulationOptions& options, double start_time_s);
  /// Only the time events named in `events` (the others run elsewhere, e.g. in a simulated plant).
  /// @throws std::invalid_argument naming an event the automaton does not have.
  TickGrid(const HybridAutomaton& automaton, const SimulationOptions& options, double start_time_s,
           const std::vector<std::string>& events);

  /// Adds the inputs of `timeline` at or after the grid's start (the timeline must outlive the grid
  /// and be in time order: check_timeline()).
  void add_inputs(const InputTimeline& timeline);

  /// The next instant (+∞ when the grid is empty).
  [[nodiscard]] double next() const noexcept { return next_; }
  /// What is due at next(); advances past it.
  DueAtInstant take();
  /// The same into `due`, reusing its storage (no allocation once warm: the simulator's hot path).
  void take(DueAtInstant& due);

  /// Whether a and b are one instant (within rounding of each other). Inline: the spec monitors'
  /// windows ask it per sample.
  [[nodiscard]] static bool same_instant(double a, double b) noexcept {
    return std::abs(a - b) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max({1.0, std::abs(a), std::abs(b)});
  }

 private:
  struct Clock {
    std::size_t event = 0;  ///< index into time_events(); unused for the sample clock
    bool sample = false;
    double phase_s = 0.0;
    double period_s = 0.0;
    long index = 0;
    double tick_s = 0.0;
  };
  /// The sample clock (when sampled) and the time events, all or only those named.
  void init(const HybridAutomaton& automaton, const SimulationOptions& options, const std::vector<std::string>* only);
  void add(Clock clock);
  void update_next() noexcept;

  std::vector<Clock> clocks_;  ///< the sample clock first, then time events in declaration order
  const InputTimeline* inputs_ = nullptr;
  std::size_t next_input_ = 0;
  double start_s_ = 0.0;
  double next_ = 0.0;
};

/// The highest-priority edges out of `location` enabled at (t, x) within `guard_tolerance`, in
/// out_edges() order; empty when none is. More than one means a tie that declaration order decides.
/// @throws std::invalid_argument when x does not have the location's dimension; std::out_of_range
/// for an unknown location; whatever a guard throws.
[[nodiscard]] std::vector<EdgeId> highest_priority_enabled_edges(
    const HybridAutomaton& automaton, LocationId location, double t, ConstStateRef x, ConstStateRef discrete,
    double guard_tolerance = SimulationOptions{}.guard_tolerance);

/// The rate of change of g along the flow of the location at (t, x, d): a central difference
/// (g(t + δ, x + δẋ) − g(t − δ, x − δẋ)) / 2δ with δ = 1e-8·max(1, |t|).
[[nodiscard]] double slope_along_flow(const Location& location, const GuardFunction& g, double t, ConstStateRef x,
                                      ConstStateRef discrete);

/// The discrete semantics applied to one run's context, writing into one run record (events, warnings,
/// counters, Zeno report, and pre-/post-jump trace samples when `record_jump_samples`).
class DiscreteStepper {
 public:
  /// `automaton`, `options` and `record` must outlive the stepper.
  DiscreteStepper(const HybridAutomaton& automaton, const SimulationOptions& options, SimulationResult& record,
                  bool record_jump_samples = true);

  /// The first instant of a run, at context.time_s: urgent edges settle and the initial location
  /// must stay inside its invariant (its entry actions are not emitted: no edge led there).
  StepOutcome begin(ExecutionContext& context) noexcept;
  /// Continuous semantics: the driver located root crossings at context.time_s (context.state is
  /// the state there). `invariant_exit`: an invariant conjunct fell through zero. Eligible are the
  /// urgent edges and those with a crossed conjunct (every edge when the invariant is left); a
  /// jump is followed by settling.
  StepOutcome crossing(ExecutionContext& context, std::span<const CrossedConjunct> crossed,
                       bool invariant_exit) noexcept;
  /// Sampled semantics at a guard sample: level-triggered, the highest-priority enabled edge fires
  /// (urgent or not), then settling; no edge and the invariant false stops the run.
  StepOutcome sample(ExecutionContext& context) noexcept;
  /// The inputs `due` lists (timeline order), then its time events (declaration order), then
  /// settling (an action may enable an urgent edge or leave the invariant). In continuous semantics
  /// a non-urgent edge whose guard reads the discrete variables and was made true by the actions
  /// (false before them, true after, same location) fires too: its guard became true at this
  /// instant, as a crossing would make it. `random` is the stream the actions draw from
  /// (nullptr: context.random).
  StepOutcome time_events(ExecutionContext& context, const DueAtInstant& due,
                          std::mt19937_64* random = nullptr) noexcept;
  /// One instant of the grid: sample(), then time_events().
  StepOutcome instant(ExecutionContext& context, const DueAtInstant& due, std::mt19937_64* random = nullptr) noexcept;

  /// Records a warning, merged with an earlier one of the same kind and key (counted, first time kept).
  void warn(const std::string& kind, const std::string& key, double time_s, std::string message);

  /// When the run first entered a terminal location (nullopt: not yet).
  [[nodiscard]] std::optional<double> terminal_entry_s() const noexcept { return terminal_entry_s_; }

 private:
  template <typename Rule>
  StepOutcome guarded(ExecutionContext& context, std::string_view kind, Rule rule, std::string_view name = {}) noexcept;
  StepOutcome settled(ExecutionContext& context, bool entered, std::size_t before);
  template <typename Eligible, typename Crossed>
  std::optional<EdgeId> pick(const ExecutionContext& context, Eligible eligible, Crossed crossed);
  std::optional<RunStop> jump(ExecutionContext& context, EdgeId e);
  std::optional<RunStop> settle(ExecutionContext& context, bool entered);
  bool leaves_from_boundary(const ExecutionContext& context) const;
  void warn_guards_holding_on_entry(const ExecutionContext& context);
  std::optional<RunStop> check_zeno(double t, EdgeId e);
  RunStop invariant_violation(const ExecutionContext& context, const std::string& how) const;

  const HybridAutomaton& automaton_;
  const SimulationOptions& options_;
  SimulationResult& record_;
  bool record_jump_samples_;
  std::map<std::pair<std::string, std::string>, std::size_t> warning_index_;  ///< (kind, key) → warnings[i]
  std::vector<EdgeId> instant_chain_;                                         ///< jumps at the current instant
  std::vector<EdgeId> discrete_guards_false_;  ///< non-urgent edges reading d that were false before the actions
  double last_jump_time_ = -1.0;
  bool any_jump_ = false;
  std::vector<double> jump_times_;  ///< the most recent jumps, for Zeno detection (oldest first)
  std::vector<EdgeId> jump_edges_;
  std::optional<double> terminal_entry_s_;
};

}  // namespace trady
