#include "trady/automata/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cvode_integrator.hpp"

namespace trady {
namespace {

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

// Thrown inside a run to stop it with a status; caught by Run::execute.
struct RunStop {
  RunStatus status;
  std::string message;
};

std::string format_state(ConstStateRef x) {
  std::ostringstream out;
  out.precision(12);
  out << '[';
  for (Eigen::Index i = 0; i < x.size(); ++i) out << (i ? ", " : "") << x[i];
  out << ']';
  return out.str();
}

std::string format_time(double t) {
  std::ostringstream out;
  out.precision(15);
  out << t << " s";
  return out.str();
}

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

// The first tick phase + k·period that is ≥ t (k ≥ 0), with its index.
std::pair<long, double> first_tick_at_or_after(double t, double phase, double period) {
  long k = 0;
  if (t > phase) k = static_cast<long>(std::ceil((t - phase) / period - 1e-9));
  double tick = phase + static_cast<double>(k) * period;
  while (tick < t) tick = phase + static_cast<double>(++k) * period;
  return {k, tick};
}

class Run {
 public:
  Run(const HybridAutomaton& automaton, const SimulationOptions& options, ExecutionContext& context)
      : automaton_(automaton), options_(options), context_(context) {
    layouts_.resize(automaton.location_count());
    if (options.guard_semantics == GuardSemantics::kContinuous) {
      for (LocationId v = 0; v < automaton.location_count(); ++v) build_layout(v);
    }
  }

  SimulationResult execute() {
    const Location& initial = automaton_.location(context_.location);
    if (context_.state.size() != initial.dimension) {
      throw std::invalid_argument("ExecutionContext: state has " + std::to_string(context_.state.size()) +
                                  " components but location '" + initial.name + "' has dimension " +
                                  std::to_string(initial.dimension));
    }
    if (context_.discrete.size() != automaton_.initial_discrete().size()) {
      throw std::invalid_argument("ExecutionContext: " + std::to_string(context_.discrete.size()) +
                                  " discrete variables, the automaton has " +
                                  std::to_string(automaton_.initial_discrete().size()));
    }
    if (!(options_.end_time_s > context_.time_s)) {
      throw std::invalid_argument("SimulationOptions: end_time_s must be greater than the context's time " +
                                  format_time(context_.time_s));
    }
    t_ = context_.time_s;
    end_time_ = options_.end_time_s;
    location_ = context_.location;
    x_ = context_.state;
    d_ = context_.discrete;
    record(SampleKind::kInitial);

    try {
      schedule_ticks();
      settle();
      process_ticks_at(t_);
      restart_solver(/*shift_near_zero_roots=*/!result_.events.empty());
      integrate();
    } catch (const RunStop& stop) {
      result_.status = stop.status;
      result_.message = stop.message;
    } catch (const detail::CvodeError& e) {
      result_.status = RunStatus::kSolverFailure;
      result_.message = "solver failure in location '" + automaton_.location(location_).name +
                        "' near t = " + format_time(t_) + ": " + e.what();
    } catch (const std::exception& e) {
      result_.status = RunStatus::kModelError;
      result_.message = "model error in location '" + automaton_.location(location_).name +
                        "' near t = " + format_time(t_) + ": " + e.what();
    }
    if (integrator_) integrator_->accumulate_statistics(result_.statistics);
    record(SampleKind::kFinal);
    result_.final_time_s = t_;
    result_.final_location = location_;
    result_.final_state = x_;
    result_.final_discrete = d_;
    context_.time_s = t_;
    context_.location = location_;
    context_.state = x_;
    context_.discrete = d_;
    return std::move(result_);
  }

 private:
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

  double root_value(const RootEntry& entry, double t, ConstStateRef x) const {
    const Predicate& p = entry.invariant ? automaton_.location(location_).invariant : automaton_.edge(entry.edge).guard;
    return p.conjuncts()[entry.conjunct].function(t, x);
  }

  void schedule_ticks() {
    for (const TimeEvent& te : automaton_.time_events()) {
      auto [k, tick] = first_tick_at_or_after(t_, te.phase_s, te.period_s);
      event_index_.push_back(k);
      event_next_.push_back(tick);
    }
    if (options_.guard_semantics == GuardSemantics::kSampled) {
      sample_origin_ = t_;
      sample_index_ = 0;
      sample_next_ = t_;
    }
  }

  double next_stop() const {
    double stop = end_time_;
    for (double tick : event_next_) stop = std::min(stop, tick);
    if (options_.guard_semantics == GuardSemantics::kSampled) stop = std::min(stop, sample_next_);
    return stop;
  }

  void integrate() {
    long steps = 0;
    while (t_ < end_time_) {
      const double stop = next_stop();
      if (stop - t_ <= 4.0 * std::numeric_limits<double>::epsilon() * std::max({1.0, std::abs(t_), std::abs(stop)})) {
        // A tick or the end a few rounding errors ahead (k·period against end_time_s): CVODE cannot
        // step that far (CV_TOO_CLOSE), and the state cannot change measurably. Arrive there as is.
        emit_outputs_as_is(stop);
        t_ = stop;
        if (t_ < end_time_) restart_solver(/*shift_near_zero_roots=*/process_ticks_at(t_));
        continue;
      }
      double reached = t_;
      const int flag = integrator_->step(stop, reached);
      if (++steps > options_.max_steps) {
        throw RunStop{RunStatus::kSolverFailure,
                      "more than max_steps = " + std::to_string(options_.max_steps) +
                          " solver steps; raise max_steps or check the model near t = " + format_time(reached)};
      }
      emit_outputs(reached);
      t_ = reached;
      x_ = integrator_->state();
      if (flag == CV_ROOT_RETURN) {
        handle_roots();
      } else if (flag == CV_TSTOP_RETURN && t_ < end_time_) {
        const bool jumped = process_ticks_at(t_);
        restart_solver(/*shift_near_zero_roots=*/jumped);
      }
    }
  }

  // Output samples up to `up_to` when the solver has not moved since its restart at t_: the state
  // is x_ itself (dense output is only defined at the restart time).
  void emit_outputs_as_is(double up_to) {
    if (options_.output_period_s <= 0.0 || output_index_ == 0) return;
    for (;;) {
      const double t = output_origin_ + static_cast<double>(output_index_) * options_.output_period_s;
      if (t > up_to || t > end_time_) break;
      result_.trace.push_back(TraceSample{t, location_, SampleKind::kOutput, x_, d_});
      ++output_index_;
    }
  }

  void emit_outputs(double up_to) {
    if (options_.output_period_s <= 0.0) return;
    if (output_index_ == 0) {
      output_origin_ = result_.trace.front().time_s;
      output_index_ = 1;
    }
    StateVector y(x_.size());
    for (;;) {
      const double t = output_origin_ + static_cast<double>(output_index_) * options_.output_period_s;
      if (t > up_to || t > end_time_) break;
      integrator_->interpolate(t, y);
      result_.trace.push_back(TraceSample{t, location_, SampleKind::kOutput, y, d_});
      ++output_index_;
    }
  }

  void handle_roots() {
    const std::vector<int> found = integrator_->roots_found();
    const RootLayout& layout = layouts_[location_];
    // (edge, conjunct) pairs whose root was just located: they hold by construction (they crossed
    // in their direction); the other conjuncts of the edge must hold within guard_tolerance.
    std::set<std::pair<EdgeId, std::size_t>> crossed;
    bool invariant_exit = false;
    for (std::size_t i = 0; i < found.size(); ++i) {
      if (found[i] == 0 || !moving_in_direction(layout, i)) continue;
      if (layout.entries[i].invariant) {
        invariant_exit = true;
      } else {
        crossed.emplace(layout.entries[i].edge, layout.entries[i].conjunct);
      }
    }
    const auto chosen = pick_edge(
        [&](EdgeId e) {
          if (invariant_exit || automaton_.edge(e).urgent) return true;
          auto it = crossed.lower_bound({e, 0});
          return it != crossed.end() && it->first == e;
        },
        [&](EdgeId e, std::size_t k) {
          return crossed.count({e, k}) > 0;
        });
    if (!chosen) {
      if (invariant_exit) throw_invariant_violation("left");
      return;  // a conjunct crossed but its guard does not hold: keep integrating
    }
    jump(*chosen);
    settle();
    restart_solver(/*shift_near_zero_roots=*/true);
  }

  // Whether root function i moves in its crossing direction at the located root: a root whose
  // function moves the other way (sub-tolerance noise, e.g. a micro-bounce below the solver's
  // absolute tolerance) is ignored. The slope is a central difference along the flow.
  bool moving_in_direction(const RootLayout& layout, std::size_t i) {
    const int direction = layout.directions[i];
    if (direction == 0) return true;
    StateVector xdot(x_.size());
    automaton_.location(location_).flow(t_, x_, d_, xdot);
    const double delta = 1e-8 * std::max(1.0, std::abs(t_));
    const StateVector ahead = x_ + delta * xdot;
    const StateVector behind = x_ - delta * xdot;
    const double slope =
        (root_value(layout.entries[i], t_ + delta, ahead) - root_value(layout.entries[i], t_ - delta, behind)) /
        (2.0 * delta);
    return direction > 0 ? slope >= 0.0 : slope <= 0.0;
  }

  // Processes time events and sampled guard ticks due at t; returns whether a jump happened.
  bool process_ticks_at(double t) {
    bool jumped = false;
    if (options_.guard_semantics == GuardSemantics::kSampled && sample_next_ == t) {
      // Level-triggered at the tick, as a planner loop on hardware: the highest-priority enabled edge.
      if (auto e = pick_edge([](EdgeId) { return true; })) {
        jump(*e);
        jumped = true;
        settle();
      } else if (!automaton_.location(location_).invariant.holds(t_, x_, options_.guard_tolerance)) {
        throw_invariant_violation("was found outside");
      }
      sample_next_ = sample_origin_ + static_cast<double>(++sample_index_) * options_.sample_period_s;
    }
    const auto& events = automaton_.time_events();
    bool ran_event = false;
    for (std::size_t i = 0; i < events.size(); ++i) {
      if (event_next_[i] != t) continue;
      Tick tick{t, location_, x_, d_, context_.random, context_.abstract_state};
      events[i].action(tick);
      if (x_.size() != automaton_.location(location_).dimension) {
        throw RunStop{RunStatus::kModelError, "time event '" + events[i].name + "' changed the state dimension"};
      }
      ++result_.statistics.time_events;
      event_next_[i] = events[i].phase_s + static_cast<double>(++event_index_[i]) * events[i].period_s;
      ran_event = true;
    }
    if (ran_event) {
      // A time event may have made an urgent guard true (or left the invariant): settle now.
      const std::size_t jumps_before = result_.events.size();
      settle();
      jumped = jumped || result_.events.size() > jumps_before;
    }
    return jumped;
  }

  static bool no_conjunct_crossed(EdgeId, std::size_t) { return false; }

  // Whether `e`'s guard holds now: every conjunct holds within guard_tolerance, except those that
  // `crossed(e, k)` reports as just located roots (they hold by construction).
  template <typename Crossed>
  bool guard_enabled(EdgeId e, Crossed crossed) const {
    const auto& conjuncts = automaton_.edge(e).guard.conjuncts();
    for (std::size_t k = 0; k < conjuncts.size(); ++k) {
      if (!crossed(e, k) && conjuncts[k].function(t_, x_) < -options_.guard_tolerance) return false;
    }
    return true;
  }

  // The highest-priority enabled edge out of the current location among those `eligible`.
  template <typename Eligible, typename Crossed = decltype(&no_conjunct_crossed)>
  std::optional<EdgeId> pick_edge(Eligible eligible, Crossed crossed = &no_conjunct_crossed) {
    std::optional<EdgeId> chosen;
    for (EdgeId e : automaton_.out_edges(location_)) {
      const Edge& edge = automaton_.edge(e);
      if (chosen && edge.priority < automaton_.edge(*chosen).priority) break;
      if (!eligible(e) || !guard_enabled(e, crossed)) continue;
      if (chosen) {
        ++result_.statistics.nondeterministic_choices;  // a tie: the first declared wins
        break;
      }
      chosen = e;
    }
    return chosen;
  }

  // Jumps at one instant until no urgent edge is enabled; then the invariant must hold, or an
  // enabled edge must leave the location.
  void settle() {
    for (;;) {
      auto e = pick_edge([&](EdgeId id) { return automaton_.edge(id).urgent; });
      if (!e && !automaton_.location(location_).invariant.holds(t_, x_, options_.guard_tolerance)) {
        e = pick_edge([](EdgeId) { return true; });
        if (!e) throw_invariant_violation("was entered outside");
      }
      if (!e) return;
      jump(*e);
    }
  }

  void jump(EdgeId e) {
    const Edge& edge = automaton_.edge(e);
    const LocationId target = automaton_.target(e);
    const Location& to = automaton_.location(target);
    if (!instant_chain_.empty() && last_jump_time_ == t_) {
      if (static_cast<int>(instant_chain_.size()) >= options_.max_event_iterations) {
        std::string chain = automaton_.location(automaton_.source(instant_chain_.front())).name;
        for (EdgeId id : instant_chain_) chain += " → " + automaton_.location(automaton_.target(id)).name;
        throw RunStop{RunStatus::kEventIterationLimit,
                      "more than max_event_iterations = " + std::to_string(options_.max_event_iterations) +
                          " jumps at t = " + format_time(t_) + ": " + chain +
                          "; an urgent cycle keeps firing without time passing"};
      }
    } else {
      instant_chain_.clear();
    }
    StateVector pre = x_;
    const StateVector discrete_before = d_;  // a reset may write the discrete variables
    StateVector post;
    try {
      post = edge.reset ? edge.reset(t_, x_, d_) : x_;
    } catch (const std::exception& ex) {
      throw RunStop{RunStatus::kResetError, "reset of edge " + automaton_.describe_edge(e) +
                                                " threw at t = " + format_time(t_) + ": " + ex.what()};
    }
    if (post.size() != to.dimension) {
      throw RunStop{RunStatus::kResetError, "reset of edge " + automaton_.describe_edge(e) + " returned " +
                                                std::to_string(post.size()) + " components; '" + to.name +
                                                "' has dimension " + std::to_string(to.dimension)};
    }
    if (!post.allFinite()) {
      throw RunStop{RunStatus::kResetError, "reset of edge " + automaton_.describe_edge(e) + " returned " +
                                                format_state(post) + " at t = " + format_time(t_)};
    }
    record(SampleKind::kPreJump);
    result_.trace.back().discrete = discrete_before;
    EventRecord event;
    event.time_s = t_;
    event.edge = e;
    event.from = location_;
    event.to = target;
    event.label = edge.label;
    event.guard_robustness = edge.guard.robustness(t_, pre);
    event.iteration = static_cast<int>(instant_chain_.size());
    event.pre_state = std::move(pre);
    event.post_state = post;
    event.actions = edge.actions;
    event.actions.insert(event.actions.end(), to.entry_actions.begin(), to.entry_actions.end());
    result_.events.push_back(std::move(event));
    ++result_.statistics.jumps;
    instant_chain_.push_back(e);
    last_jump_time_ = t_;
    location_ = target;
    x_ = std::move(post);
    record(SampleKind::kPostJump);
    if (to.terminal && options_.terminal_dwell_s < std::numeric_limits<double>::infinity()) {
      end_time_ = std::min(end_time_, t_ + options_.terminal_dwell_s);
    }
    check_zeno(e);
  }

  // Geometric extrapolation t + d·r/(1 − r) of the last `count` intervals of `times` (ratio r
  // from the first and last of them), when they shrink strictly; otherwise nullopt.
  static std::optional<double> extrapolated_accumulation(const std::deque<double>& times, std::size_t count) {
    if (count < 2 || times.size() < count + 1) return std::nullopt;
    const std::size_t n = times.size();
    double previous = std::numeric_limits<double>::infinity();
    for (std::size_t i = n - count; i < n; ++i) {
      const double d = times[i] - times[i - 1];
      if (!(d > 0.0 && d < previous)) return std::nullopt;
      previous = d;
    }
    const double first = times[n - count] - times[n - count - 1];
    const double last = times[n - 1] - times[n - 2];
    const double r = std::pow(last / first, 1.0 / static_cast<double>(count - 1));
    return times.back() + last * r / (1.0 - r);
  }

  void check_zeno(EdgeId e) {
    const ZenoOptions& z = options_.zeno;
    jump_times_.push_back(t_);
    jump_edges_.push_back(e);
    const std::size_t keep = static_cast<std::size_t>(std::max(z.max_jumps, z.geometric_jumps)) + 2;
    while (jump_times_.size() > keep) {
      jump_times_.pop_front();
      jump_edges_.pop_front();
    }
    std::size_t in_window = 0;
    while (in_window < jump_times_.size() && t_ - jump_times_[jump_times_.size() - 1 - in_window] <= z.window_s) {
      ++in_window;
    }
    const auto accumulation = extrapolated_accumulation(jump_times_, static_cast<std::size_t>(z.geometric_jumps));
    const bool window_rule = static_cast<int>(in_window) > z.max_jumps;
    const bool accumulation_rule = accumulation && *accumulation - t_ < z.accumulation_horizon_s;
    if (!window_rule && !accumulation_rule) return;

    ZenoReport report;
    const std::size_t involved = window_rule ? in_window : static_cast<std::size_t>(z.geometric_jumps) + 1;
    report.jumps_in_window = static_cast<int>(involved);
    const auto estimate = extrapolated_accumulation(jump_times_, std::min<std::size_t>(4, jump_times_.size() - 1));
    report.accumulation_time_estimate_s = accumulation ? *accumulation : (estimate ? *estimate : t_);
    std::set<EdgeId> seen;
    for (std::size_t i = jump_edges_.size() - std::min(involved, jump_edges_.size()); i < jump_edges_.size(); ++i) {
      const EdgeId id = jump_edges_[i];
      if (!seen.insert(id).second) continue;
      report.edges_involved.push_back(automaton_.describe_edge(id));
      report.guards_involved.push_back(automaton_.edge(id).guard.describe());
    }
    std::ostringstream msg;
    msg.precision(10);
    msg << "Zeno behaviour: ";
    if (window_rule) {
      msg << in_window << " jumps within " << z.window_s << " s";
    } else {
      msg << z.geometric_jumps << " strictly shrinking inter-jump intervals";
    }
    msg << " up to t = " << t_ << " s; accumulation time ≈ " << report.accumulation_time_estimate_s << " s; edges:";
    for (std::size_t i = 0; i < report.edges_involved.size(); ++i) {
      msg << (i ? "," : "") << ' ' << report.edges_involved[i] << " [" << report.guards_involved[i] << ']';
    }
    result_.zeno = std::move(report);
    throw RunStop{RunStatus::kZeno, msg.str()};
  }

  [[noreturn]] void throw_invariant_violation(const std::string& how) {
    const Location& loc = automaton_.location(location_);
    throw RunStop{RunStatus::kInvariantViolation, "location '" + loc.name + "' " + how + " its invariant '" +
                                                      loc.invariant.describe() + "' at t = " + format_time(t_) +
                                                      " with no enabled edge; state " + format_state(x_)};
  }

  void restart_solver(bool shift_near_zero_roots) {
    const Location& loc = automaton_.location(location_);
    if (integrator_ && integrator_->dimension() == loc.dimension) {
      integrator_->accumulate_statistics(result_.statistics);
      ++result_.statistics.reinitializations;
    } else {
      if (integrator_) {
        integrator_->accumulate_statistics(result_.statistics);
        ++result_.statistics.solver_rebuilds;
      }
      integrator_.reset();
      const detail::IntegratorSettings settings{options_.integrator, options_.relative_tolerance,
                                                options_.absolute_tolerance, options_.max_step_s};
      integrator_ = std::make_unique<detail::CvodeIntegrator>(sundials_, loc.dimension, settings);
    }
    const RootLayout& layout = layouts_[location_];
    // After a jump, a root function that sits within root_hysteresis of zero is shifted to read
    // exactly zero at the restart state. CVODE keeps an exactly-zero function inactive until it
    // moves away, so the root just handled is not found again at the same instant, while a later
    // genuine return through the boundary still is (a plain mask would hide micro-bounces).
    offsets_.assign(layout.entries.size(), 0.0);
    if (shift_near_zero_roots) {
      for (std::size_t i = 0; i < layout.entries.size(); ++i) {
        const double g = root_value(layout.entries[i], t_, x_);
        if (std::abs(g) <= options_.root_hysteresis) offsets_[i] = g;
      }
    }
    const FlowFunction& flow = loc.flow;
    auto rhs = [this, &flow](double t, ConstStateRef x, StateRef xdot) { flow(t, x, d_, xdot); };
    auto roots = [this, &layout](double t, ConstStateRef x, std::span<double> values) {
      for (std::size_t i = 0; i < layout.entries.size(); ++i)
        values[i] = root_value(layout.entries[i], t, x) - offsets_[i];
    };
    integrator_->restart(t_, x_, rhs, roots, layout.directions);
  }

  void record(SampleKind kind) { result_.trace.push_back(TraceSample{t_, location_, kind, x_, d_}); }

  const HybridAutomaton& automaton_;
  const SimulationOptions& options_;
  ExecutionContext& context_;
  std::vector<RootLayout> layouts_;

  double t_ = 0.0;
  LocationId location_ = 0;
  StateVector x_;
  StateVector d_;
  double end_time_ = 0.0;  // options_.end_time_s, or earlier once a terminal location is entered
  SimulationResult result_;

  detail::SundialsContext sundials_;  // declared before the integrator: outlives it
  std::unique_ptr<detail::CvodeIntegrator> integrator_;
  std::vector<double> offsets_;  // per root function, see restart_solver

  std::vector<long> event_index_;
  std::vector<double> event_next_;
  double sample_origin_ = 0.0;
  long sample_index_ = 0;
  double sample_next_ = std::numeric_limits<double>::infinity();
  double output_origin_ = 0.0;
  long output_index_ = 0;

  std::vector<EdgeId> instant_chain_;  // jumps at the current instant
  double last_jump_time_ = -std::numeric_limits<double>::infinity();
  std::deque<double> jump_times_;  // the most recent jumps, for Zeno detection
  std::deque<EdgeId> jump_edges_;
};

}  // namespace

Simulator::Simulator(const HybridAutomaton& automaton, SimulationOptions options)
    : automaton_(automaton), options_(std::move(options)) {
  check_options(options_);
}

SimulationResult Simulator::run() const {
  ExecutionContext context = ExecutionContext::initial(automaton_);
  context.time_s = options_.start_time_s;
  return run(context);
}

SimulationResult Simulator::run(ExecutionContext& context) const {
  Run run(automaton_, options_, context);
  return run.execute();
}

}  // namespace trady
