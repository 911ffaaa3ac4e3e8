#pragma once
// The stateful property of the TRADY mission (RapidCheck rc::state): random command sequences —
// advance time, push a unit, sensor dropout, operator assemble / disassemble / abort, servo fault
// and repair — run against the mission in the simulator (MissionHarness); after every command, and
// after running out to the horizon, mission_invariant_violations() must be empty. A failing case
// writes its sequence as a scenario (`trady simulate FILE` replays it) and fails with RC_FAIL, so
// RapidCheck shrinks it; the file left behind is the last, smallest failing sequence.
//
// mission_property_case() is one case: call it inside rc::check (the tests, `trady verify
// --properties`), which draws, runs, shrinks and reports under RapidCheck's configuration (RC_PARAMS).

#include <filesystem>
#include <functional>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/robot/mission.hpp"
#include "trady/verification/mission_harness.hpp"

namespace trady {

/// $TRADY_STATEFUL_OUT/stateful_failure.yaml, or trady_stateful_failure.yaml in the temporary directory.
[[nodiscard]] std::filesystem::path default_property_failure_file();

struct MissionPropertyOptions {
  MissionConfig config = MissionConfig::paper_default();
  /// Include the operator commands and servo faults (an early abort ends a case; leave them out to
  /// reach the docked locations in every case).
  bool operators = true;
  double horizon_s = 45.0;  ///< simulated time per case [s]
  std::filesystem::path failure_file = default_property_failure_file();
};

/// One case of the property; must run inside rc::check.
void mission_property_case(const std::function<HybridAutomaton(const MissionConfig&)>& build = make_mission,
                           const MissionPropertyOptions& options = {});

}  // namespace trady
