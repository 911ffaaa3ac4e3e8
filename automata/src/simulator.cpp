#include "trady/automata/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "cvode_integrator.hpp"
#include "run_text.hpp"
#include "trady/automata/discrete_semantics.hpp"

namespace trady {
namespace {

using detail::format_time;

// One CVODE root function of a location: a guard conjunct of an out edge, or an invariant conjunct.
struct RootEntry {
  bool invariant = false;
  EdgeId edge = 0;
  std::size_t conjunct = 0;
};

struct RootLayout {
  std::vector<RootEntry> entries;
  std::vector<int> directions;
};

void check_options(const SimulationOptions& o) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("SimulationOptions: " + what);
  };
  require(o.end_time_s > o.start_time_s, "end_time_s must be greater than start_time_s");
  require(o.relative_tolerance > 0.0, "relative_tolerance must be > 0 (e.g. 1e-8)");
  require(o.absolute_tolerance > 0.0, "absolute_tolerance must be > 0 (e.g. 1e-10)");
  require(o.max_step_s >= 0.0, "max_step_s must be ≥ 0 (0 means no limit)");
  require(o.max_steps > 0, "max_steps must be > 0");
  require(o.output_period_s >= 0.0, "output_period_s must be ≥ 0 (0 records events only)");
  require(o.guard_tolerance >= 0.0, "guard_tolerance must be ≥ 0");
  require(o.root_hysteresis >= 0.0, "root_hysteresis must be ≥ 0");
  require(o.max_event_iterations >= 1, "max_event_iterations must be ≥ 1");
  require(o.zeno.window_s > 0.0, "zeno.window_s must be > 0");
  require(o.zeno.max_jumps >= 1, "zeno.max_jumps must be ≥ 1");
  require(o.zeno.geometric_jumps >= 2, "zeno.geometric_jumps must be ≥ 2");
  require(o.zeno.accumulation_horizon_s >= 0.0, "zeno.accumulation_horizon_s must be ≥ 0 (0 disables rule 2)");
  require(o.guard_semantics == GuardSemantics::kContinuous || o.sample_period_s > 0.0,
          "sample_period_s must be > 0 for sampled guard semantics");
  require(o.terminal_dwell_s >= 0.0, "terminal_dwell_s must be ≥ 0 (+∞ runs to end_time_s)");
}

class Run {
 public:
  Run(const HybridAutomaton& automaton, const SimulationOptions& options, ExecutionContext& context,
      const InputTimeline& inputs, detail::SolverCarryState* carry)
      : automaton_(automaton),
        options_(options),
        c_(context),
        inputs_(inputs),
        stepper_(automaton, options, result_),
        own_(carry ? nullptr : std::make_unique<detail::SolverCarryState>()),
        solver_(carry ? *carry : *own_),
        sundials_(solver_.sundials),
        integrator_(solver_.integrator) {
    const detail::IntegratorSettings settings{options_.integrator, options_.relative_tolerance,
                                              options_.absolute_tolerance, options_.max_step_s};
    if (integrator_ && !(solver_.settings == settings)) integrator_.reset();
    solver_.settings = settings;
    solver_.inherited = integrator_ != nullptr;
    layouts_.resize(automaton.location_count());
    if (options.guard_semantics == GuardSemantics::kContinuous) {
      for (LocationId v = 0; v < automaton.location_count(); ++v) build_layout(v);
    }
  }

  SimulationResult execute() {
    const Location& initial = automaton_.location(c_.location);
    if (c_.state.size() != initial.dimension) {
      throw std::invalid_argument("ExecutionContext: state has " + std::to_string(c_.state.size()) +
                                  " components but location '" + initial.name + "' has dimension " +
                                  std::to_string(initial.dimension));
    }
    if (c_.discrete.size() != automaton_.initial_discrete().size()) {
      throw std::invalid_argument("ExecutionContext: " + std::to_string(c_.discrete.size()) +
                                  " discrete variables, the automaton has " +
                                  std::to_string(automaton_.initial_discrete().size()));
    }
    if (!(options_.end_time_s > c_.time_s)) {
      throw std::invalid_argument("SimulationOptions: end_time_s must be greater than the context's time " +
                                  format_time(c_.time_s));
    }
    end_time_ = options_.end_time_s;
    record(SampleKind::kInitial);

    try {
      grid_.emplace(automaton_, options_, c_.time_s);
      grid_->add_inputs(inputs_);
      bool jumped = apply(stepper_.begin(c_));
      if (TickGrid::same_instant(grid_->next(), c_.time_s)) jumped = process_instant() || jumped;
      restart_solver(/*shift_near_zero_roots=*/jumped);
      integrate();
    } catch (const RunStop& stop) {
      result_.status = stop.status;
      result_.message = stop.message;
    } catch (const detail::SolverError& e) {
      result_.status = RunStatus::kSolverFailure;
      result_.message = "solver failure in location '" + automaton_.location(c_.location).name +
                        "' near t = " + format_time(c_.time_s) + ": " + e.what();
    } catch (const std::exception& e) {
      result_.status = RunStatus::kModelError;
      result_.message = "model error in location '" + automaton_.location(c_.location).name +
                        "' near t = " + format_time(c_.time_s) + ": " + e.what();
    }
    if (integrator_ && !solver_.inherited) integrator_->accumulate_statistics(result_.statistics);
    record(SampleKind::kFinal);
    result_.final_time_s = c_.time_s;
    result_.final_location = c_.location;
    result_.final_state = c_.state;
    result_.final_discrete = c_.discrete;
    return std::move(result_);
  }

 private:
  // Takes a rule's outcome: stops the run, or moves the end earlier once a terminal location is
  // entered (terminal_dwell_s). Returns whether a jump happened.
  bool apply(const StepOutcome& outcome) {
    if (const auto entry = stepper_.terminal_entry_s();
        entry && options_.terminal_dwell_s < std::numeric_limits<double>::infinity()) {
      end_time_ = std::min(end_time_, *entry + options_.terminal_dwell_s);
    }
    if (outcome.stop) throw *outcome.stop;
    return outcome.jumped;
  }

  void build_layout(LocationId v) {
    RootLayout& layout = layouts_[v];
    for (EdgeId e : automaton_.out_edges(v)) {
      const auto& conjuncts = automaton_.edge(e).guard.conjuncts();
      for (std::size_t k = 0; k < conjuncts.size(); ++k) {
        layout.entries.push_back(RootEntry{false, e, k});
        layout.directions.push_back(cvode_root_direction(conjuncts[k].direction));
      }
    }
    const auto& invariant = automaton_.location(v).invariant.conjuncts();
    for (std::size_t k = 0; k < invariant.size(); ++k) {
      layout.entries.push_back(RootEntry{true, 0, k});
      layout.directions.push_back(-1);  // an invariant conjunct is left when it falls through zero
    }
  }

  const GuardFunction& root_function(const RootEntry& entry) const {
    const Predicate& p =
        entry.invariant ? automaton_.location(c_.location).invariant : automaton_.edge(entry.edge).guard;
    return p.conjuncts()[entry.conjunct].function;
  }

  // The next instant, or the end: an instant within rounding of the end is the end, and is not
  // taken (ticks on end_time_s are not processed).
  double next_stop() const {
    const double tick = grid_->next();
    return tick < end_time_ && !TickGrid::same_instant(tick, end_time_) ? tick : end_time_;
  }

  void integrate() {
    long steps = 0;
    while (c_.time_s < end_time_) {
      const double stop = next_stop();
      if (stop - c_.time_s <=
          4.0 * std::numeric_limits<double>::epsilon() * std::max({1.0, std::abs(c_.time_s), std::abs(stop)})) {
        // A tick or the end a few rounding errors ahead (k·period against end_time_s): CVODE cannot
        // step that far (CV_TOO_CLOSE), and the state cannot change measurably. Arrive there as is.
        emit_outputs_as_is(stop);
        c_.time_s = stop;
        if (stop < end_time_) restart_solver(/*shift_near_zero_roots=*/process_instant());
        continue;
      }
      double reached = c_.time_s;
      const detail::StepResult flag = integrator_->step(stop, reached);
      if (++steps > options_.max_steps) {
        throw RunStop{RunStatus::kSolverFailure,
                      "more than max_steps = " + std::to_string(options_.max_steps) +
                          " solver steps; raise max_steps or check the model near t = " + format_time(reached)};
      }
      emit_outputs(reached);
      c_.time_s = reached;
      c_.state = integrator_->state();
      if (options_.stop_requested && options_.stop_requested()) {
        throw RunStop{RunStatus::kInterrupted, "stopped on request at t = " + format_time(reached)};
      }
      if (flag == detail::StepResult::kRoot) {
        handle_roots();
      } else if (flag == detail::StepResult::kStopTime && stop < end_time_) {
        restart_solver(/*shift_near_zero_roots=*/process_instant());
      }
    }
  }

  // Output samples up to `up_to` when the solver has not moved since its restart: the state is the
  // context's itself (dense output is only defined at the restart time).
  void emit_outputs_as_is(double up_to) {
    if (options_.output_period_s <= 0.0 || output_index_ == 0) return;
    for (;;) {
      const double t = output_origin_ + static_cast<double>(output_index_) * options_.output_period_s;
      if (t > up_to || t > end_time_) break;
      result_.trace.push_back(TraceSample{t, c_.location, SampleKind::kOutput, c_.state, c_.discrete});
      ++output_index_;
    }
  }

  void emit_outputs(double up_to) {
    if (options_.output_period_s <= 0.0) return;
    if (output_index_ == 0) {
      output_origin_ = result_.trace.front().time_s;
      output_index_ = 1;
    }
    StateVector y(c_.state.size());
    for (;;) {
      const double t = output_origin_ + static_cast<double>(output_index_) * options_.output_period_s;
      if (t > up_to || t > end_time_) break;
      integrator_->interpolate(t, y);
      result_.trace.push_back(TraceSample{t, c_.location, SampleKind::kOutput, y, c_.discrete});
      ++output_index_;
    }
  }

  void handle_roots() {
    const std::vector<int> found = integrator_->roots_found();
    const RootLayout& layout = layouts_[c_.location];
    const Location& loc = automaton_.location(c_.location);
    // (edge, conjunct) pairs whose root was just located: they hold by construction (they crossed
    // in their direction); the other conjuncts of the edge must hold within guard_tolerance. A root
    // whose function moves against its direction (sub-tolerance noise, e.g. a micro-bounce below the
    // solver's absolute tolerance) is ignored.
    std::vector<CrossedConjunct> crossed;
    bool invariant_exit = false;
    for (std::size_t i = 0; i < found.size(); ++i) {
      if (found[i] == 0) continue;
      const int direction = layout.directions[i];
      if (direction != 0) {
        const double slope = slope_along_flow(loc, root_function(layout.entries[i]), c_.time_s, c_.state, c_.discrete);
        if (direction > 0 ? slope < 0.0 : slope > 0.0) continue;
      }
      if (layout.entries[i].invariant) {
        invariant_exit = true;
      } else {
        crossed.push_back(CrossedConjunct{layout.entries[i].edge, layout.entries[i].conjunct});
      }
    }
    note_rounding_ties(crossed);
    if (apply(stepper_.crossing(c_, crossed, invariant_exit))) restart_solver(/*shift_near_zero_roots=*/true);
  }

  // Two guards that cross within 1e-12 s of each other in different solver returns were ordered by
  // rounding, not by the model: a warning names both.
  void note_rounding_ties(const std::vector<CrossedConjunct>& crossed) {
    if (crossed.empty()) return;
    const double gap = c_.time_s - last_root_time_;
    if (gap > 0.0 && gap <= kRoundingTie_s) {
      for (const CrossedConjunct& now : crossed) {
        for (EdgeId before : last_root_edges_) {
          if (before == now.edge) continue;
          std::ostringstream msg;
          msg.precision(3);
          msg << "the guards of " << automaton_.describe_edge(before) << " and " << automaton_.describe_edge(now.edge)
              << " crossed " << gap << " s apart near t = " << format_time(c_.time_s)
              << "; rounding, not the model, decided which came first";
          stepper_.warn("rounding_tie", std::to_string(before) + "/" + std::to_string(now.edge), c_.time_s, msg.str());
        }
      }
    }
    last_root_time_ = c_.time_s;
    last_root_edges_.clear();
    for (const CrossedConjunct& now : crossed) last_root_edges_.push_back(now.edge);
  }

  // The grid instant at the context's time: guard sample, time events, settling. Returns whether a
  // jump happened.
  bool process_instant() {
    grid_->take(due_);
    return apply(stepper_.instant(c_, due_));
  }

  void restart_solver(bool shift_near_zero_roots) {
    const Location& loc = automaton_.location(c_.location);
    // An integrator inherited from the previous run reported its counters there.
    const bool inherited = std::exchange(solver_.inherited, false);
    if (integrator_ && integrator_->dimension() == loc.dimension) {
      if (!inherited) integrator_->accumulate_statistics(result_.statistics);
      ++result_.statistics.reinitializations;
    } else {
      if (integrator_) {
        if (!inherited) integrator_->accumulate_statistics(result_.statistics);
        ++result_.statistics.solver_rebuilds;
      }
      integrator_.reset();
      integrator_ = detail::make_integrator(sundials_, loc.dimension, solver_.settings);
    }
    const RootLayout& layout = layouts_[c_.location];
    // After a jump, a root function that sits within root_hysteresis of zero is shifted to read
    // exactly zero at the restart state. CVODE keeps an exactly-zero function inactive until it
    // moves away, so the root just handled is not found again at the same instant, while a later
    // genuine return through the boundary still is (a plain mask would hide micro-bounces). An
    // invariant left from its boundary never gets here: the discrete semantics stops the run.
    offsets_.assign(layout.entries.size(), 0.0);
    if (shift_near_zero_roots) {
      for (std::size_t i = 0; i < layout.entries.size(); ++i) {
        const double g = root_function(layout.entries[i])(c_.time_s, c_.state, c_.discrete);
        if (std::abs(g) <= options_.root_hysteresis) offsets_[i] = g;
      }
    }
    const FlowFunction& flow = loc.flow;
    auto rhs = [this, &flow](double t, ConstStateRef x, StateRef xdot) { flow(t, x, c_.discrete, xdot); };
    auto roots = [this, &layout](double t, ConstStateRef x, std::span<double> values) {
      for (std::size_t i = 0; i < layout.entries.size(); ++i)
        values[i] = root_function(layout.entries[i])(t, x, c_.discrete) - offsets_[i];
    };
    integrator_->restart(c_.time_s, c_.state, rhs, roots, layout.directions);
  }

  void record(SampleKind kind) {
    result_.trace.push_back(TraceSample{c_.time_s, c_.location, kind, c_.state, c_.discrete});
  }

  static constexpr double kRoundingTie_s = 1e-12;

  const HybridAutomaton& automaton_;
  const SimulationOptions& options_;
  ExecutionContext& c_;  // the run's time, location, state and discrete variables, advanced in place
  const InputTimeline& inputs_;
  SimulationResult result_;
  DiscreteStepper stepper_;  // writes events, warnings and counters into result_
  std::vector<RootLayout> layouts_;
  std::optional<TickGrid> grid_;
  DueAtInstant due_;       // reused at every instant
  double end_time_ = 0.0;  // options_.end_time_s, or earlier once a terminal location is entered

  std::unique_ptr<detail::SolverCarryState> own_;  // without a carry: this run's own
  detail::SolverCarryState& solver_;
  detail::SundialsContext& sundials_;
  std::unique_ptr<detail::OdeIntegrator>& integrator_;
  std::vector<double> offsets_;  // per root function, see restart_solver

  double output_origin_ = 0.0;
  long output_index_ = 0;
  double last_root_time_ = -std::numeric_limits<double>::infinity();
  std::vector<EdgeId> last_root_edges_;
};

}  // namespace

Simulator::Simulator(const HybridAutomaton& automaton, SimulationOptions options)
    : automaton_(automaton), options_(std::move(options)) {
  check_options(options_);
}

SimulationResult Simulator::run() const { return run(InputTimeline{}); }

SimulationResult Simulator::run(ExecutionContext& context) const { return run(context, InputTimeline{}); }

SimulationResult Simulator::run(const InputTimeline& inputs) const {
  ExecutionContext context = ExecutionContext::initial(automaton_);
  context.time_s = options_.start_time_s;
  return run(context, inputs);
}

SimulationResult Simulator::run(ExecutionContext& context, const InputTimeline& inputs) const {
  check_timeline(automaton_.declarations(), inputs);
  Run run(automaton_, options_, context, inputs, nullptr);
  return run.execute();
}

SimulationResult Simulator::run(ExecutionContext& context, const InputTimeline& inputs, SolverCarry& carry) const {
  check_timeline(automaton_.declarations(), inputs);
  Run run(automaton_, options_, context, inputs, &carry.state());
  return run.execute();
}

SolverCarry::SolverCarry() : state_(std::make_unique<detail::SolverCarryState>()) {}
SolverCarry::~SolverCarry() = default;
SolverCarry::SolverCarry(SolverCarry&&) noexcept = default;
SolverCarry& SolverCarry::operator=(SolverCarry&&) noexcept = default;

}  // namespace trady
