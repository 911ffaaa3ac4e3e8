#include "trady/hal/automaton_executor.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <set>
#include <stdexcept>

#include "trady/automata/simulator.hpp"

namespace trady::hal {

const char* to_string(AutomatonExecutorOutcome outcome) noexcept {
  switch (outcome) {
    case AutomatonExecutorOutcome::kComplete:
      return "complete";
    case AutomatonExecutorOutcome::kEndTime:
      return "end_time";
    case AutomatonExecutorOutcome::kStopped:
      return "stopped";
    case AutomatonExecutorOutcome::kArmingRefused:
      return "arming_refused";
    case AutomatonExecutorOutcome::kAutomatonError:
      return "automaton_error";
    case AutomatonExecutorOutcome::kWorldFailure:
      return "world_failure";
  }
  return "unknown";
}

AutomatonExecutor::AutomatonExecutor(const HybridAutomaton& automaton, AutomatonExecutorConfig config,
                                     ExecutorWorld& world, Clock& clock)
    : automaton_(automaton), config_(std::move(config)), world_(world), clock_(clock) {
  config_.semantics.guard_semantics = GuardSemantics::kSampled;
  (void)Simulator(automaton_, config_.semantics);  // validates the options (throws naming the bad one)
  if (config_.time_events.empty()) {
    for (const TimeEvent& e : automaton_.time_events()) config_.time_events.push_back(e.name);
  }
  (void)TickGrid(automaton_, config_.semantics, config_.semantics.start_time_s, config_.time_events);
  check_timeline(automaton_.declarations(), config_.inputs);
}

std::vector<std::string> AutomatonExecutor::emitted_actions() const {
  std::set<std::string> actions;
  for (EdgeId e = 0; e < automaton_.edge_count(); ++e) {
    for (const std::string& a : automaton_.edge(e).actions) actions.insert(a);
  }
  for (LocationId v = 0; v < automaton_.location_count(); ++v) {
    for (const std::string& a : automaton_.location(v).entry_actions) actions.insert(a);
  }
  return {actions.begin(), actions.end()};
}

std::vector<std::string> AutomatonExecutor::unbound_actions() const {
  std::vector<std::string> unbound;
  for (const std::string& a : emitted_actions()) {
    if (!bindings_.count(a)) unbound.push_back(a);
  }
  return unbound;
}

void AutomatonExecutor::bind(const std::string& action, ActionBinding command) {
  const std::vector<std::string> emitted = emitted_actions();
  if (!std::binary_search(emitted.begin(), emitted.end(), action)) {
    std::string known;
    for (const std::string& a : emitted) known += (known.empty() ? "" : ", ") + a;
    throw std::invalid_argument("AutomatonExecutor::bind: automaton '" + automaton_.name() + "' never emits action '" +
                                action + "' (it emits: " + (known.empty() ? "none" : known) + ")");
  }
  if (!command) throw std::invalid_argument("AutomatonExecutor::bind: empty command for action '" + action + "'");
  bindings_[action] = std::move(command);
}

void AutomatonExecutor::dispatch(AutomatonExecutorReport& report, std::size_t& handled) noexcept {
  for (; handled < report.record.events.size(); ++handled) {
    const EventRecord& event = report.record.events[handled];
    for (const std::string& action : event.actions) {
      HalStatus status = HalStatus::kError;
      try {
        status = bindings_.at(action)(event, action);
      } catch (...) {
        status = HalStatus::kError;
      }
      if (status != HalStatus::kOk) ++report.action_failures;
    }
  }
}

AutomatonExecutorReport AutomatonExecutor::run() noexcept {
  AutomatonExecutorReport report;
  SimulationResult& record = report.record;
  const SimulationOptions& options = config_.semantics;
  ExecutionContext c;
  try {
    c = ExecutionContext::initial(automaton_, config_.seed);
    c.time_s = options.start_time_s;
    const std::vector<std::string> unbound = unbound_actions();
    if (!unbound.empty()) {
      report.outcome = AutomatonExecutorOutcome::kArmingRefused;
      report.message = "arming refused: action '" + unbound.front() + "' has no device binding";
      for (std::size_t i = 1; i < unbound.size(); ++i) report.message += (i == 1 ? " (nor have: " : ", ") + unbound[i];
      if (unbound.size() > 1) report.message += ")";
      report.message += "; bind every action the automaton can emit before arming";
    } else {
      execute(report, c);
    }
  } catch (const std::exception& e) {
    report.outcome = AutomatonExecutorOutcome::kAutomatonError;
    report.message = std::string("unexpected error: ") + e.what();
  } catch (...) {
    report.outcome = AutomatonExecutorOutcome::kAutomatonError;
    report.message = "unexpected error";
  }
  try {
    record.trace.push_back(TraceSample{c.time_s, c.location, SampleKind::kFinal, c.state, c.discrete});
    record.final_time_s = c.time_s;
    record.final_location = c.location;
    record.final_state = c.state;
    record.final_discrete = c.discrete;
  } catch (...) {
  }
  if (safe_state_) {
    try {
      safe_state_();
    } catch (...) {
    }
  }
  return report;
}

void AutomatonExecutor::execute(AutomatonExecutorReport& report, ExecutionContext& c) {
  SimulationResult& record = report.record;
  const SimulationOptions& options = config_.semantics;
  DiscreteStepper stepper(automaton_, options, record);
  TickGrid grid(automaton_, options, options.start_time_s, config_.time_events);
  grid.add_inputs(config_.inputs);
  std::size_t handled = 0;
  const double wall_start = clock_.now_s();
  double end = options.end_time_s;
  bool first = true;
  std::string error;
  record.trace.push_back(TraceSample{c.time_s, c.location, SampleKind::kInitial, c.state, c.discrete});
  report.outcome = AutomatonExecutorOutcome::kEndTime;
  DueAtInstant due;  // reused at every instant
  for (;;) {
    if (stop_.load()) {
      report.outcome = AutomatonExecutorOutcome::kStopped;
      report.message = "stop requested in " + automaton_.location(c.location).name;
      break;
    }
    grid.take(due);
    c.time_s = due.time_s;
    if (!world_.measure(c, error)) {
      report.outcome = AutomatonExecutorOutcome::kWorldFailure;
      report.message = "measurement failed at t = " + std::to_string(c.time_s) + " s: " + error;
      break;
    }
    ++report.instants;
    record.trace.push_back(TraceSample{c.time_s, c.location, SampleKind::kOutput, c.state, c.discrete});
    StepOutcome step = first ? stepper.begin(c) : StepOutcome{};
    first = false;
    if (step.ok() && due.sample) step = stepper.sample(c);
    dispatch(report, handled);
    if (step.ok()) step = stepper.time_events(c, due);
    dispatch(report, handled);
    if (!step.ok()) {
      record.status = step.stop->status;
      record.message = step.stop->message;
      report.outcome = AutomatonExecutorOutcome::kAutomatonError;
      report.message = step.stop->message;
      break;
    }
    if (const auto entry = stepper.terminal_entry_s(); entry && std::isfinite(options.terminal_dwell_s)) {
      end = std::min(end, *entry + options.terminal_dwell_s);
    }
    // Ticks that fall on the end are not taken: the run ends there, as the simulator's does.
    const double tick = grid.next();
    const double next = tick < end && !TickGrid::same_instant(tick, end) ? tick : end;
    if (!world_.advance_to(c, next, error)) {
      report.outcome = AutomatonExecutorOutcome::kWorldFailure;
      report.message = "the world could not advance to t = " + std::to_string(next) + " s: " + error;
      break;
    }
    clock_.sleep_until(wall_start + (next - options.start_time_s));
    if (next >= end) {
      c.time_s = end;
      if (!world_.measure(c, error)) {
        report.outcome = AutomatonExecutorOutcome::kWorldFailure;
        report.message = "measurement failed at the end t = " + std::to_string(end) + " s: " + error;
        break;
      }
      const bool terminal = stepper.terminal_entry_s().has_value() && end < options.end_time_s;
      report.outcome = terminal ? AutomatonExecutorOutcome::kComplete : AutomatonExecutorOutcome::kEndTime;
      report.message = (terminal ? "held terminal location '" : "end time reached in '") +
                       automaton_.location(c.location).name + "'";
      break;
    }
  }
}

}  // namespace trady::hal
