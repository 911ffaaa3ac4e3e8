#pragma once
// The executor of any hybrid automaton: runs it at the instants of the core's tick grid in sampled
// guard semantics, with the state read from a world (sensors, or a simulated plant) and the
// actions its jumps emit sent to bound device commands. The discrete semantics is the core's
// (trady/automata/discrete_semantics.hpp): a run here takes the jumps `Simulator` takes in
// GuardSemantics::kSampled from the same states, and ends in the same run record
// (SimulationResult: events, warnings, counters).
//
// Each instant: measure → [first instant: settle] → guard sample → the jumps' actions → the
// onboard time events and the urgent edges they enable → their actions → advance the world to
// the next instant → wait for it. The run ends at end_time_s, terminal_dwell_s after a terminal
// location was entered, on a stop request, or when a rule of the semantics stops it.
//
// Arming is refused (nothing runs) while an action the automaton can emit has no binding: a jump
// must never be taken on hardware without its command. run() never throws: every way out calls
// the safe-state hook, then returns a report.

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "trady/automata/discrete_semantics.hpp"
#include "trady/automata/execution_context.hpp"
#include "trady/automata/hybrid_automaton.hpp"
#include "trady/hal/clock.hpp"
#include "trady/hal/status.hpp"

namespace trady::hal {

/// Where the executor's state comes from, and what moves on between instants.
class ExecutorWorld {
 public:
  ExecutorWorld() = default;
  ExecutorWorld(const ExecutorWorld&) = delete;
  ExecutorWorld& operator=(const ExecutorWorld&) = delete;
  virtual ~ExecutorWorld() = default;
  /// Writes what is measured into `onboard.state` (the current location's layout) at onboard.time_s.
  /// @return false with `error` set when there is no usable measurement.
  virtual bool measure(ExecutionContext& onboard, std::string& error) noexcept = 0;
  /// Moves on to `time_s` under what the automaton decided at the instant just taken (`onboard`
  /// after its jumps and time events). @return false with `error` set on failure.
  virtual bool advance_to(const ExecutionContext& onboard, double time_s, std::string& error) noexcept = 0;
};

/// A device command bound to an action; called once per emission with the jump that emitted it.
using ActionBinding = std::function<HalStatus(const EventRecord& event, const std::string& action)>;

struct AutomatonExecutorConfig {
  /// The semantics' settings (guard_tolerance, max_event_iterations, zeno, sample_period_s) and the
  /// run's span (start_time_s, end_time_s, terminal_dwell_s). The guard semantics is sampled
  /// whatever this says: hardware samples its guards.
  SimulationOptions semantics;
  /// The time events that run onboard, by name (empty: all of the automaton's). The others belong
  /// to the world (a simulated plant's disturbances, say).
  std::vector<std::string> time_events;
  /// Inputs to apply at their times (a replayed operator session, a test); checked against the
  /// automaton's declarations when the executor is made.
  InputTimeline inputs;
  /// Seed of the onboard context's random stream.
  std::uint64_t seed = 0;
};

enum class AutomatonExecutorOutcome {
  kComplete,        ///< a terminal location was held for terminal_dwell_s
  kEndTime,         ///< end_time_s reached
  kStopped,         ///< a stop request
  kArmingRefused,   ///< never started (see message: an unbound action)
  kAutomatonError,  ///< a rule of the semantics stopped the run (record.status says which)
  kWorldFailure,    ///< the world could not measure or advance
};
const char* to_string(AutomatonExecutorOutcome outcome) noexcept;

struct AutomatonExecutorReport {
  AutomatonExecutorOutcome outcome = AutomatonExecutorOutcome::kArmingRefused;
  std::string message;
  /// The run record: status and message of the semantics (kCompleted unless a rule stopped the
  /// run), events, warnings, counters, the final time/location/state, and a trace of the measured
  /// state at every instant (kind output) and around every jump.
  SimulationResult record;
  long instants = 0;
  long action_failures = 0;  ///< bound commands that did not return kOk
};

class AutomatonExecutor {
 public:
  /// `automaton`, `world` and `clock` must outlive the executor.
  /// @throws std::invalid_argument for options out of range or an unknown onboard time event.
  AutomatonExecutor(const HybridAutomaton& automaton, AutomatonExecutorConfig config, ExecutorWorld& world,
                    Clock& clock);
  AutomatonExecutor(const AutomatonExecutor&) = delete;
  AutomatonExecutor& operator=(const AutomatonExecutor&) = delete;

  /// Binds `action` to a device command. @throws std::invalid_argument when the automaton never
  /// emits `action` (the message lists the ones it does).
  void bind(const std::string& action, ActionBinding command);
  /// Called on every way out of run() (motors idle, locks as they are): the safe state.
  void set_safe_state(std::function<void()> hook) { safe_state_ = std::move(hook); }

  /// Every action an edge or an entry action can emit, sorted.
  [[nodiscard]] std::vector<std::string> emitted_actions() const;
  /// The emitted actions with no binding (arming is refused while there is one).
  [[nodiscard]] std::vector<std::string> unbound_actions() const;

  /// From the automaton's initial condition at config.semantics.start_time_s.
  AutomatonExecutorReport run() noexcept;

  /// From another thread or a signal handler; taken at the next instant.
  void request_stop() noexcept { stop_.store(true); }

 private:
  void execute(AutomatonExecutorReport& report, ExecutionContext& context);
  void dispatch(AutomatonExecutorReport& report, std::size_t& handled) noexcept;

  const HybridAutomaton& automaton_;
  AutomatonExecutorConfig config_;
  ExecutorWorld& world_;
  Clock& clock_;
  std::map<std::string, ActionBinding> bindings_;
  std::function<void()> safe_state_;
  std::atomic<bool> stop_{false};
};

}  // namespace trady::hal
