#pragma once
// The TRADY mission as a system under test: the simulator run in segments, commands applied between
// them (operator commands, faults, pushes), and the FSM invariants checked on every segment against
// the abstract FSM of the paper plus Abort. What was applied is kept as a scenario `inputs` list, so
// a failing sequence replays with `trady simulate` (sec. Motion Strategy, figure:state_machine).

#include <functional>
#include <string>
#include <vector>

#include "trady/automata/execution_context.hpp"
#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/trace.hpp"
#include "trady/robot/mission.hpp"

namespace trady {

/// The abstract FSM: the location changes the paper's figure:state_machine allows, with our
/// separated flight before and after, the capture/release steps and Abort from every location that
/// is not an end. A jump from → to that is not listed is a violation.
[[nodiscard]] bool abstract_fsm_allows(const std::string& from, const std::string& to);

/// Invariants of one run (or segment) of the mission automaton, as messages (empty: all hold):
///  - every jump is allowed by abstract_fsm_allows;
///  - Approach is entered from Standby only while #1 holds, Docking only while #2 holds (re-evaluated
///    on the FSM's measured relative pose at the jump, within `tolerance` of the normalised margin);
///  - the docking lock (magnet_engaged and pegs_engaged) is engaged in every location
///    between capture and the release command, and it goes from engaged to released only on the jump
///    into Undocking or on a jump out of Docking before capture;
///  - every unit's CoG stays above safety.floor_m − floor_margin_m;
///  - the run's status is `completed`.
[[nodiscard]] std::vector<std::string> mission_invariant_violations(const MissionConfig& config,
                                                                    const HybridAutomaton& automaton,
                                                                    const SimulationResult& result,
                                                                    double tolerance = 1e-6,
                                                                    double floor_margin_m = 0.05);

/// The mission run in segments with commands in between.
class MissionHarness {
 public:
  /// Builds the automaton with `build` (default: make_mission), e.g. a deliberately broken variant.
  explicit MissionHarness(MissionConfig config,
                          std::function<HybridAutomaton(const MissionConfig&)> build = make_mission);

  /// Simulates `dt_s` more seconds (nothing once a terminal location has been reached) and checks
  /// the invariants on that segment; violations accumulate.
  void advance(double dt_s);
  /// Applies a command now (its time_s is replaced by the current time) and records it.
  void apply(TimedInput input);

  [[nodiscard]] double time_s() const { return context_.time_s; }
  [[nodiscard]] std::string location() const;
  [[nodiscard]] bool finished() const;  ///< in a terminal location
  [[nodiscard]] const std::vector<std::string>& violations() const { return violations_; }
  [[nodiscard]] const std::vector<EventRecord>& events() const { return events_; }
  /// The configuration that replays this run in one go: the applied commands as `inputs` and the
  /// end time at the current time.
  [[nodiscard]] MissionConfig replay_config() const;

 private:
  MissionConfig config_;
  HybridAutomaton automaton_;
  ExecutionContext context_;
  InputTimeline inputs_;  ///< the scenario's inputs, applied at their instants
  std::vector<EventRecord> events_;
  std::vector<std::string> violations_;
  std::vector<TimedInput> applied_;
};

}  // namespace trady
