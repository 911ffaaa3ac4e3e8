// Stateful property tests of the TRADY mission (RapidCheck rc::state): random sequences of commands —
// advance time, push a unit, drop the sensors for some ticks, operator assemble / disassemble /
// abort, a docking-servo fault and its repair — run against the mission automaton in the simulator;
// after every command, and after running out to a 45 s horizon, the FSM invariants of
// mission_invariant_violations() must hold (jumps allowed by the abstract FSM, Approach only on #1,
// Docking only on #2, the lock released only in Undocking, the altitude above the floor). A failure
// is shrunk to a minimal command sequence and written as a scenario (`trady simulate FILE` replays
// it); the path is in the failure message. The case is in the library (mission_properties.hpp;
// `trady verify --properties --property stateful` runs it too).
//
// Case counts: RC_PARAMS (default here "max_success=6 max_size=30"; e.g. RC_PARAMS="max_success=200").

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "property_check_expectations.hpp"
#include "trady/robot/mission.hpp"
#include "trady/scenarios/scenario.hpp"
#include "trady/verification/mission_harness.hpp"
#include "trady/verification/mission_properties.hpp"

namespace trady {
namespace {

// A modest default for CI; RapidCheck reads RC_PARAMS on the first property.
struct ModestCaseCount {
  ModestCaseCount() { ::setenv("RC_PARAMS", "max_success=6 max_size=30 seed=2026121501", /*overwrite=*/0); }
};
const ModestCaseCount modest_case_count;

TEST(MissionStateful, InvariantsHoldUnderRandomCommands) {
  EXPECT_TRUE(rc::check("mission invariants under random commands", [] { mission_property_case(); }));
}

// The same property on a deliberately broken automaton — the capture edge leaves the lock released,
// so the pair flies docked without it — must fail, and the written scenario must replay to the same
// violation.
HybridAutomaton lock_released_early(const MissionConfig& config) {
  AutomatonSpec spec = mission_spec(config);
  const int magnet = spec.discrete_layout.component("magnet_engaged");
  const int pegs = spec.discrete_layout.component("pegs_engaged");
  for (EdgeSpec& e : spec.edges) {
    if (e.edge.label != "captured") continue;
    e.edge.reset = [reset = e.edge.reset, magnet, pegs](double t, ConstStateRef x, StateRef d) {
      StateVector y = reset ? reset(t, x, d) : StateVector(x);
      d[magnet] = 0.0;
      d[pegs] = 0.0;
      return y;
    };
  }
  return HybridAutomaton::from_spec(std::move(spec));
}

TEST(MissionStateful, ALockReleasedEarlyIsFoundShrunkAndReplayed) {
  MissionPropertyOptions options;
  options.operators = false;
  std::filesystem::remove(options.failure_file);
  test_support::expect_shrunk_failure(
      "mission invariants with the lock released at capture",
      [options] { mission_property_case(lock_released_early, options); }, "lock is released",
      /*seed=*/2026121501, /*cases=*/6, /*max_size=*/30);
  ASSERT_TRUE(std::filesystem::exists(options.failure_file));
  const MissionConfig replay = load_scenario(options.failure_file);
  MissionHarness again(replay, lock_released_early);
  again.advance(replay.end_time_s);
  ASSERT_FALSE(again.violations().empty()) << "the replay must fail the same way";
  EXPECT_NE(again.violations().front().find("lock is released"), std::string::npos) << again.violations().front();
}

}  // namespace
}  // namespace trady
