#include "trady/automata/discrete_semantics.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "run_text.hpp"

namespace trady {

using detail::format_state;
using detail::format_time;

// ---------------------------------------------------------------------------------------------
// The tick grid

namespace {

// The first tick phase + k·period that is ≥ t (k ≥ 0), with its index.
std::pair<long, double> first_tick_at_or_after(double t, double phase, double period) {
  long k = 0;
  if (t > phase) k = static_cast<long>(std::ceil((t - phase) / period - 1e-9));
  double tick = phase + static_cast<double>(k) * period;
  while (tick < t) tick = phase + static_cast<double>(++k) * period;
  return {k, tick};
}

}  // namespace

TickGrid::TickGrid(const HybridAutomaton& automaton, const SimulationOptions& options, double start_time_s)
    : start_s_(start_time_s) {
  init(automaton, options, nullptr);
}

TickGrid::TickGrid(const HybridAutomaton& automaton, const SimulationOptions& options, double start_time_s,
                   const std::vector<std::string>& events)
    : start_s_(start_time_s) {
  const auto& all = automaton.time_events();
  for (const std::string& name : events) {
    if (std::none_of(all.begin(), all.end(), [&](const TimeEvent& e) { return e.name == name; })) {
      std::string known;
      for (const TimeEvent& e : all) known += (known.empty() ? "" : ", ") + e.name;
      throw std::invalid_argument("TickGrid: the automaton has no time event '" + name +
                                  "' (it has: " + (known.empty() ? "none" : known) + ")");
    }
  }
  init(automaton, options, &events);
}

void TickGrid::init(const HybridAutomaton& automaton, const SimulationOptions& options,
                    const std::vector<std::string>* only) {
  if (options.guard_semantics == GuardSemantics::kSampled) {
    add(Clock{0, true, start_s_, options.sample_period_s, 0, 0.0});
  }
  const auto& events = automaton.time_events();
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (only && std::find(only->begin(), only->end(), events[i].name) == only->end()) continue;
    add(Clock{i, false, events[i].phase_s, events[i].period_s, 0, 0.0});
  }
  update_next();
}

void TickGrid::add(Clock clock) {
  auto [k, tick] = first_tick_at_or_after(start_s_, clock.phase_s, clock.period_s);
  clock.index = k;
  clock.tick_s = tick;
  clocks_.push_back(clock);
}

void TickGrid::add_inputs(const InputTimeline& timeline) {
  inputs_ = &timeline;
  next_input_ = 0;
  while (next_input_ < timeline.size() && timeline[next_input_].time_s < start_s_ &&
         !same_instant(timeline[next_input_].time_s, start_s_)) {
    ++next_input_;
  }
  update_next();
}

void TickGrid::update_next() noexcept {
  next_ = std::numeric_limits<double>::infinity();
  for (const Clock& c : clocks_) next_ = std::min(next_, c.tick_s);
  if (inputs_ && next_input_ < inputs_->size()) next_ = std::min(next_, (*inputs_)[next_input_].time_s);
}

void TickGrid::take(DueAtInstant& due) {
  due.sample = false;
  due.inputs.clear();
  due.time_events.clear();
  due.time_s = next_;
  if (!std::isfinite(next_)) return;
  for (Clock& c : clocks_) {
    if (!same_instant(c.tick_s, next_)) continue;
    if (c.sample) {
      due.sample = true;
    } else {
      due.time_events.push_back(c.event);
    }
    c.tick_s = c.phase_s + static_cast<double>(++c.index) * c.period_s;
  }
  while (inputs_ && next_input_ < inputs_->size() && same_instant((*inputs_)[next_input_].time_s, next_)) {
    due.inputs.push_back(&(*inputs_)[next_input_++]);
  }
  update_next();
}

DueAtInstant TickGrid::take() {
  DueAtInstant due;
  take(due);
  return due;
}

// ---------------------------------------------------------------------------------------------
// Free helpers

std::vector<EdgeId> highest_priority_enabled_edges(const HybridAutomaton& automaton, LocationId location, double t,
                                                   ConstStateRef x, ConstStateRef discrete, double guard_tolerance) {
  if (location >= automaton.location_count()) {
    throw std::out_of_range("highest_priority_enabled_edges: no location with id " + std::to_string(location) +
                            " (the automaton has " + std::to_string(automaton.location_count()) + ")");
  }
  const Location& loc = automaton.location(location);
  if (x.size() != loc.dimension) {
    throw std::invalid_argument("highest_priority_enabled_edges: location '" + loc.name + "' has dimension " +
                                std::to_string(loc.dimension) + " but the state has " + std::to_string(x.size()) +
                                " components");
  }
  // out_edges() is sorted by priority, highest first: the first enabled edge fixes the priority.
  std::vector<EdgeId> enabled;
  for (EdgeId e : automaton.out_edges(location)) {
    const Edge& edge = automaton.edge(e);
    if (!enabled.empty() && edge.priority < automaton.edge(enabled.front()).priority) break;
    if (edge.guard.holds(t, x, discrete, guard_tolerance)) enabled.push_back(e);
  }
  return enabled;
}

double slope_along_flow(const Location& location, const GuardFunction& g, double t, ConstStateRef x,
                        ConstStateRef discrete) {
  StateVector xdot(x.size());
  location.flow(t, x, discrete, xdot);
  const double delta = 1e-8 * std::max(1.0, std::abs(t));
  const StateVector ahead = x + delta * xdot;
  const StateVector behind = x - delta * xdot;
  return (g(t + delta, ahead, discrete) - g(t - delta, behind, discrete)) / (2.0 * delta);
}

// ---------------------------------------------------------------------------------------------
// The stepper

DiscreteStepper::DiscreteStepper(const HybridAutomaton& automaton, const SimulationOptions& options,
                                 SimulationResult& record, bool record_jump_samples)
    : automaton_(automaton), options_(options), record_(record), record_jump_samples_(record_jump_samples) {}

// Runs a rule, turning whatever a flow, guard, reset or action throws into a model error at that
// instant (`kind` and `name` name the step; they become text only then).
template <typename Rule>
StepOutcome DiscreteStepper::guarded(ExecutionContext& context, std::string_view kind, Rule rule,
                                     std::string_view name) noexcept {
  std::string why;
  try {
    return rule(context);
  } catch (const std::exception& e) {
    why = e.what();
  } catch (...) {
    why = "unknown exception";
  }
  try {
    return StepOutcome{false, RunStop{RunStatus::kModelError,
                                      "model error in location '" + automaton_.location(context.location).name +
                                          "' at t = " + format_time(context.time_s) + " (" + std::string(kind) +
                                          (name.empty() ? "" : " '" + std::string(name) + "'") + "): " + why}};
  } catch (...) {
    return StepOutcome{false, RunStop{}};  // out of memory for the message
  }
}

// Settles at the context's instant; `jumped` says whether any jump happened since `before` events.
StepOutcome DiscreteStepper::settled(ExecutionContext& context, bool entered, std::size_t before) {
  StepOutcome out;
  out.stop = settle(context, entered);
  out.jumped = record_.events.size() > before;
  return out;
}

StepOutcome DiscreteStepper::begin(ExecutionContext& context) noexcept {
  return guarded(context, "initial instant",
                 [&](ExecutionContext& c) { return settled(c, /*entered=*/true, record_.events.size()); });
}

StepOutcome DiscreteStepper::crossing(ExecutionContext& context, std::span<const CrossedConjunct> crossed,
                                      bool invariant_exit) noexcept {
  return guarded(context, "guard crossing", [&](ExecutionContext& c) {
    const std::set<CrossedConjunct> located(crossed.begin(), crossed.end());
    const auto chosen = pick(
        c,
        [&](EdgeId e) {
          if (invariant_exit || automaton_.edge(e).urgent) return true;
          auto it = located.lower_bound(CrossedConjunct{e, 0});
          return it != located.end() && it->edge == e;
        },
        [&](EdgeId e, std::size_t k) {
          return located.count(CrossedConjunct{e, k}) > 0;
        });
    StepOutcome out;
    if (!chosen) {
      if (invariant_exit) out.stop = invariant_violation(c, "left");
      return out;  // a conjunct crossed but the rest of its guard does not hold: the flow goes on
    }
    out.jumped = true;
    out.stop = jump(c, *chosen);
    if (!out.stop) out.stop = settle(c, /*entered=*/true);
    return out;
  });
}

StepOutcome DiscreteStepper::sample(ExecutionContext& context) noexcept {
  return guarded(context, "guard sample", [&](ExecutionContext& c) {
    StepOutcome out;
    const auto e = pick(
        c, [](EdgeId) { return true; }, [](EdgeId, std::size_t) { return false; });
    if (e) {
      out.jumped = true;
      out.stop = jump(c, *e);
      if (!out.stop) out.stop = settle(c, /*entered=*/true);
    } else if (!automaton_.location(c.location)
                    .invariant.holds(c.time_s, c.state, c.discrete, options_.guard_tolerance)) {
      out.stop = invariant_violation(c, "was found outside");
    }
    return out;
  });
}

StepOutcome DiscreteStepper::time_events(ExecutionContext& context, const DueAtInstant& due,
                                         std::mt19937_64* random) noexcept {
  if (due.inputs.empty() && due.time_events.empty()) return {};
  const std::size_t before = record_.events.size();
  // Runs one input's or time event's action on the context; it may not change the dimension. The
  // names become text only when something went wrong (this runs at every tick).
  auto act = [&](std::string_view kind, const std::string& name, const auto& action) {
    return guarded(
        context, kind,
        [&](ExecutionContext& c) {
          Tick tick{c.time_s, c.location, c.state, c.discrete, random ? *random : c.random, c.abstract_state};
          action(tick);
          StepOutcome out;
          if (c.state.size() != automaton_.location(c.location).dimension) {
            out.stop =
                RunStop{RunStatus::kModelError, std::string(kind) + " '" + name +
                                                    "' changed the state dimension at t = " + format_time(c.time_s)};
          }
          return out;
        },
        name);
  };
  // Continuous semantics: which non-urgent guards that read d are false before the actions (see
  // the rule in the header); one of them made true by the actions fires like a crossing.
  discrete_guards_false_.clear();
  const LocationId location_before = context.location;
  if (options_.guard_semantics == GuardSemantics::kContinuous) {
    for (EdgeId e : automaton_.out_edges(context.location)) {
      const Edge& edge = automaton_.edge(e);
      if (edge.urgent || !edge.guard.reads_discrete()) continue;
      StepOutcome probe = guarded(
          context, "guard",
          [&](ExecutionContext& c) {
            if (!edge.guard.holds(c.time_s, c.state, c.discrete, options_.guard_tolerance)) {
              discrete_guards_false_.push_back(e);
            }
            return StepOutcome{};
          },
          edge.label);
      if (!probe.ok()) return probe;
    }
  }
  const AutomatonInterface& declared = automaton_.declarations();
  for (const InputEvent* input : due.inputs) {
    const int k = declared.input_index(input->input);
    if (k < 0) {
      return StepOutcome{
          false, RunStop{RunStatus::kModelError, "input '" + input->input + "' at t = " + format_time(context.time_s) +
                                                     " is not declared by the automaton"}};
    }
    const InputSpec& spec = declared.inputs[static_cast<std::size_t>(k)];
    StepOutcome out = act("input", input->input, [&](Tick& tick) { spec.apply(tick, input->arguments); });
    if (!out.ok()) return out;
    ++record_.statistics.inputs;
  }
  for (std::size_t i : due.time_events) {
    const TimeEvent& event = automaton_.time_events()[i];
    StepOutcome out = act("time event", event.name, [&](Tick& tick) { event.action(tick); });
    if (!out.ok()) return out;
    ++record_.statistics.time_events;
  }
  if (!discrete_guards_false_.empty() && context.location == location_before) {
    StepOutcome made_true = guarded(context, "after the time events", [&](ExecutionContext& c) {
      const auto& candidates = discrete_guards_false_;
      const auto chosen = pick(
          c,
          [&](EdgeId e) {
            return automaton_.edge(e).urgent || std::find(candidates.begin(), candidates.end(), e) != candidates.end();
          },
          [](EdgeId, std::size_t) { return false; });
      StepOutcome out;
      if (!chosen) return out;
      out.jumped = true;
      out.stop = jump(c, *chosen);
      if (!out.stop) out.stop = settle(c, /*entered=*/true);
      return out;
    });
    if (made_true.jumped || !made_true.ok()) return made_true;
  }
  // An action may have made an urgent guard true, or left the invariant: settle now.
  return guarded(context, "after the time events",
                 [&](ExecutionContext& c) { return settled(c, /*entered=*/false, before); });
}

StepOutcome DiscreteStepper::instant(ExecutionContext& context, const DueAtInstant& due,
                                     std::mt19937_64* random) noexcept {
  StepOutcome out;
  if (due.sample) {
    out = sample(context);
    if (!out.ok()) return out;
  }
  StepOutcome events = time_events(context, due, random);
  events.jumped = events.jumped || out.jumped;
  return events;
}

void DiscreteStepper::warn(const std::string& kind, const std::string& key, double time_s, std::string message) {
  auto [it, fresh] = warning_index_.try_emplace({kind, key}, record_.warnings.size());
  if (!fresh) {
    ++record_.warnings[it->second].count;
    return;
  }
  record_.warnings.push_back(RunWarning{kind, time_s, std::move(message), 1});
}

template <typename Eligible, typename Crossed>
std::optional<EdgeId> DiscreteStepper::pick(const ExecutionContext& context, Eligible eligible, Crossed crossed) {
  auto enabled = [&](EdgeId e) {
    const auto& conjuncts = automaton_.edge(e).guard.conjuncts();
    for (std::size_t k = 0; k < conjuncts.size(); ++k) {
      if (!crossed(e, k) &&
          conjuncts[k].function(context.time_s, context.state, context.discrete) < -options_.guard_tolerance) {
        return false;
      }
    }
    return true;
  };
  std::optional<EdgeId> chosen;
  for (EdgeId e : automaton_.out_edges(context.location)) {
    const Edge& edge = automaton_.edge(e);
    if (chosen && edge.priority < automaton_.edge(*chosen).priority) break;
    if (!eligible(e) || !enabled(e)) continue;
    if (chosen) {
      ++record_.statistics.nondeterministic_choices;  // a tie: the first declared wins
      warn("nondeterministic_choice", std::to_string(*chosen) + "/" + std::to_string(e), context.time_s,
           "edges " + automaton_.describe_edge(*chosen) + " and " + automaton_.describe_edge(e) + " (priority " +
               std::to_string(edge.priority) + ") were both enabled at t = " + format_time(context.time_s) +
               "; declaration order chose " + automaton_.describe_edge(*chosen) +
               " (give them different priorities or disjoint guards)");
      break;
    }
    chosen = e;
  }
  return chosen;
}

bool DiscreteStepper::leaves_from_boundary(const ExecutionContext& context) const {
  // On the boundary: within the band the continuous driver shifts to zero after a jump (a root
  // function that starts at zero is not watched until it moves away), and never less than the
  // guard tolerance. Pointing out: the conjunct falls faster than rounding can explain.
  const Location& loc = automaton_.location(context.location);
  if (loc.invariant.is_trivial()) return false;
  const double band =
      std::max(options_.guard_tolerance,
               options_.guard_semantics == GuardSemantics::kContinuous ? options_.root_hysteresis : 0.0);
  const double floor = 1e-6 * std::max(1.0, context.state.size() ? context.state.cwiseAbs().maxCoeff() : 0.0);
  for (const Conjunct& c : loc.invariant.conjuncts()) {
    const double g = c.function(context.time_s, context.state, context.discrete);
    if (std::abs(g) > band) continue;
    if (slope_along_flow(loc, c.function, context.time_s, context.state, context.discrete) < -floor) return true;
  }
  return false;
}

std::optional<RunStop> DiscreteStepper::settle(ExecutionContext& context, bool entered) {
  const auto any = [](EdgeId) { return true; };
  const auto none_crossed = [](EdgeId, std::size_t) { return false; };
  for (;;) {
    auto e = pick(
        context, [&](EdgeId id) { return automaton_.edge(id).urgent; }, none_crossed);
    if (!e) {
      const Predicate& invariant = automaton_.location(context.location).invariant;
      const bool outside = !invariant.holds(context.time_s, context.state, context.discrete, options_.guard_tolerance);
      const bool leaving = !outside && leaves_from_boundary(context);
      if (outside || leaving) {
        e = pick(context, any, none_crossed);
        if (!e) return invariant_violation(context, outside ? "was entered outside" : "is left from the boundary of");
      }
    }
    if (!e) {
      if (entered) warn_guards_holding_on_entry(context);
      return std::nullopt;
    }
    if (auto stop = jump(context, *e)) return stop;
    entered = true;
  }
}

void DiscreteStepper::warn_guards_holding_on_entry(const ExecutionContext& context) {
  // Only the continuous semantics waits for a crossing; a sample fires any enabled edge. A guard
  // that sits on its boundary (within the root band) was just reached, e.g. the complement of the
  // guard that led here: it is watched from there, so only a guard that holds by a margin is reported.
  if (options_.guard_semantics != GuardSemantics::kContinuous) return;
  const double band = std::max(options_.guard_tolerance, options_.root_hysteresis);
  for (EdgeId e : automaton_.out_edges(context.location)) {
    const Edge& edge = automaton_.edge(e);
    if (edge.urgent || edge.guard.is_trivial()) continue;
    if (!(edge.guard.robustness(context.time_s, context.state, context.discrete) > band)) continue;
    warn("guard_holds_on_entry", std::to_string(e), context.time_s,
         "the guard of " + automaton_.describe_edge(e) + " already held when '" +
             automaton_.location(context.location).name + "' was entered at t = " + format_time(context.time_s) +
             "; the edge is not urgent, so it waits for a crossing that may never come (make it urgent if it "
             "should fire at once)");
  }
}

std::optional<RunStop> DiscreteStepper::jump(ExecutionContext& context, EdgeId e) {
  const double t = context.time_s;
  const Edge& edge = automaton_.edge(e);
  const LocationId target = automaton_.target(e);
  const Location& to = automaton_.location(target);
  if (any_jump_ && last_jump_time_ == t) {
    if (static_cast<int>(instant_chain_.size()) >= options_.max_event_iterations) {
      std::string chain = automaton_.location(automaton_.source(instant_chain_.front())).name;
      for (EdgeId id : instant_chain_) chain += " → " + automaton_.location(automaton_.target(id)).name;
      return RunStop{RunStatus::kEventIterationLimit,
                     "more than max_event_iterations = " + std::to_string(options_.max_event_iterations) +
                         " jumps at t = " + format_time(t) + ": " + chain +
                         "; an urgent cycle keeps firing without time passing"};
    }
  } else {
    instant_chain_.clear();
  }
  StateVector discrete = context.discrete;  // a reset may write the discrete variables
  StateVector post;
  try {
    post = edge.reset ? edge.reset(t, context.state, discrete) : context.state;
  } catch (const std::exception& ex) {
    return RunStop{RunStatus::kResetError, "reset of edge " + automaton_.describe_edge(e) +
                                               " threw at t = " + format_time(t) + ": " + ex.what()};
  }
  if (post.size() != to.dimension) {
    return RunStop{RunStatus::kResetError, "reset of edge " + automaton_.describe_edge(e) + " returned " +
                                               std::to_string(post.size()) + " components; '" + to.name +
                                               "' has dimension " + std::to_string(to.dimension)};
  }
  if (!post.allFinite() || !discrete.allFinite()) {
    return RunStop{RunStatus::kResetError,
                   "reset of edge " + automaton_.describe_edge(e) + " returned " + format_state(post) +
                       (discrete.allFinite() ? "" : " (discrete " + format_state(discrete) + ")") +
                       " at t = " + format_time(t)};
  }
  if (record_jump_samples_) {
    record_.trace.push_back(TraceSample{t, context.location, SampleKind::kPreJump, context.state, context.discrete});
  }
  EventRecord event;
  event.time_s = t;
  event.edge = e;
  event.from = context.location;
  event.to = target;
  event.label = edge.label;
  event.guard_robustness = edge.guard.robustness(t, context.state, context.discrete);
  event.iteration = static_cast<int>(instant_chain_.size());
  event.pre_state = context.state;
  event.post_state = post;
  event.pre_discrete = context.discrete;
  event.post_discrete = discrete;
  event.actions = edge.actions;
  event.actions.insert(event.actions.end(), to.entry_actions.begin(), to.entry_actions.end());
  record_.events.push_back(std::move(event));
  ++record_.statistics.jumps;
  instant_chain_.push_back(e);
  last_jump_time_ = t;
  any_jump_ = true;
  context.location = target;
  context.state = std::move(post);
  context.discrete = std::move(discrete);
  if (record_jump_samples_) {
    record_.trace.push_back(TraceSample{t, context.location, SampleKind::kPostJump, context.state, context.discrete});
  }
  if (to.terminal && !terminal_entry_s_) terminal_entry_s_ = t;
  return check_zeno(t, e);
}

namespace {

// Geometric extrapolation t + d·r/(1 − r) of the last `count` intervals of `times` (ratio r from the
// first and last of them), when they shrink strictly; otherwise nullopt.
std::optional<double> extrapolated_accumulation(const std::vector<double>& times, std::size_t count) {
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

}  // namespace

std::optional<RunStop> DiscreteStepper::check_zeno(double t, EdgeId e) {
  const ZenoOptions& z = options_.zeno;
  jump_times_.push_back(t);
  jump_edges_.push_back(e);
  const std::size_t keep = static_cast<std::size_t>(std::max(z.max_jumps, z.geometric_jumps)) + 2;
  if (jump_times_.size() > keep) {
    const auto drop = static_cast<std::ptrdiff_t>(jump_times_.size() - keep);
    jump_times_.erase(jump_times_.begin(), jump_times_.begin() + drop);
    jump_edges_.erase(jump_edges_.begin(), jump_edges_.begin() + drop);
  }
  std::size_t in_window = 0;
  while (in_window < jump_times_.size() && t - jump_times_[jump_times_.size() - 1 - in_window] <= z.window_s) {
    ++in_window;
  }
  const auto accumulation = extrapolated_accumulation(jump_times_, static_cast<std::size_t>(z.geometric_jumps));
  const bool window_rule = static_cast<int>(in_window) > z.max_jumps;
  const bool accumulation_rule = accumulation && *accumulation - t < z.accumulation_horizon_s;
  if (!window_rule && !accumulation_rule) return std::nullopt;

  ZenoReport report;
  const std::size_t involved = window_rule ? in_window : static_cast<std::size_t>(z.geometric_jumps) + 1;
  report.jumps_in_window = static_cast<int>(involved);
  const auto estimate = extrapolated_accumulation(jump_times_, std::min<std::size_t>(4, jump_times_.size() - 1));
  report.accumulation_time_estimate_s = accumulation ? *accumulation : (estimate ? *estimate : t);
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
  msg << " up to t = " << t << " s; accumulation time ≈ " << report.accumulation_time_estimate_s << " s; edges:";
  for (std::size_t i = 0; i < report.edges_involved.size(); ++i) {
    msg << (i ? "," : "") << ' ' << report.edges_involved[i] << " [" << report.guards_involved[i] << ']';
  }
  record_.zeno = std::move(report);
  return RunStop{RunStatus::kZeno, msg.str()};
}

RunStop DiscreteStepper::invariant_violation(const ExecutionContext& context, const std::string& how) const {
  const Location& loc = automaton_.location(context.location);
  return RunStop{RunStatus::kInvariantViolation,
                 "location '" + loc.name + "' " + how + " its invariant '" + loc.invariant.describe() + "' at t = " +
                     format_time(context.time_s) + " with no enabled edge; state " + format_state(context.state)};
}

}  // namespace trady
