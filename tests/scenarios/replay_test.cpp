// A run's scenario.yaml replays the run: every shipped scenario, simulated from its file and from the
// scenario that `trady simulate --out DIR` writes (to_yaml of the run's configuration, read back as
// `trady simulate DIR/scenario.yaml` reads it), gives the same events and states, bit for bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "shipped_scenarios.hpp"
#include "trady/robot/mission.hpp"
#include "trady/scenarios/scenario.hpp"

namespace trady {
namespace {

using test::kScenarioDir;
using test::same_bits;
using test::shipped_scenarios;

/// Empty when both vectors hold the same doubles, bit for bit; else the first index that differs.
std::string vector_difference(const std::string& what, const StateVector& a, const StateVector& b) {
  if (a.size() != b.size()) return what + ": sizes " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (!same_bits(a[i], b[i])) return what + "[" + std::to_string(i) + "] differs";
  }
  return "";
}

/// Empty when the two runs are the same bit for bit (events, trace and final state), else the first
/// difference.
std::string run_difference(const SimulationResult& a, const SimulationResult& b) {
  if (a.status != b.status) return "status differs";
  if (a.events.size() != b.events.size()) {
    return "event counts " + std::to_string(a.events.size()) + " vs " + std::to_string(b.events.size());
  }
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    const EventRecord& x = a.events[i];
    const EventRecord& y = b.events[i];
    const std::string at = "event " + std::to_string(i) + " (" + x.label + ")";
    if (!same_bits(x.time_s, y.time_s)) return at + ": time differs";
    if (x.edge != y.edge || x.from != y.from || x.to != y.to || x.label != y.label || x.iteration != y.iteration) {
      return at + ": edge, locations or label differ ('" + y.label + "')";
    }
    if (!same_bits(x.guard_robustness, y.guard_robustness)) return at + ": guard robustness differs";
    if (x.actions != y.actions) return at + ": actions differ";
    for (const std::string& d : {vector_difference(at + " pre_state", x.pre_state, y.pre_state),
                                 vector_difference(at + " post_state", x.post_state, y.post_state),
                                 vector_difference(at + " pre_discrete", x.pre_discrete, y.pre_discrete),
                                 vector_difference(at + " post_discrete", x.post_discrete, y.post_discrete)}) {
      if (!d.empty()) return d;
    }
  }
  if (a.trace.size() != b.trace.size()) {
    return "trace lengths " + std::to_string(a.trace.size()) + " vs " + std::to_string(b.trace.size());
  }
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    const TraceSample& x = a.trace[i];
    const TraceSample& y = b.trace[i];
    const std::string at = "sample " + std::to_string(i);
    if (!same_bits(x.time_s, y.time_s) || x.location != y.location || x.kind != y.kind) return at + " differs";
    if (const std::string d = vector_difference(at + " state", x.state, y.state); !d.empty()) return d;
    if (const std::string d = vector_difference(at + " discrete", x.discrete, y.discrete); !d.empty()) return d;
  }
  if (!same_bits(a.final_time_s, b.final_time_s) || a.final_location != b.final_location) {
    return "final time or location differs";
  }
  if (const std::string d = vector_difference("final_state", a.final_state, b.final_state); !d.empty()) return d;
  return vector_difference("final_discrete", a.final_discrete, b.final_discrete);
}

TEST(ScenarioReplay, WrittenScenarioReplaysEveryShippedScenarioBitForBit) {
  const auto scenarios = shipped_scenarios();
  ASSERT_GE(scenarios.size(), 5u);
  for (const auto& [name, config] : scenarios) {
    SCOPED_TRACE(name);
    // GIVEN a run of the scenario as `trady simulate SCENARIO --out DIR` makes it (whole missions:
    // about 0.1 s each in RelWithDebInfo)
    const MissionRun original = run_mission(config);
    ASSERT_FALSE(original.result.events.empty());
    // WHEN DIR/scenario.yaml is read back and simulated
    const std::string written = to_yaml(original.config);
    const MissionConfig replayed_config = parse_scenario(written, name + "/scenario.yaml");
    const MissionRun replay = run_mission(replayed_config);
    // THEN the replay is the run, bit for bit
    EXPECT_EQ(run_difference(original.result, replay.result), "");
    EXPECT_EQ(to_yaml(replay.config), written);
  }
}

TEST(ScenarioReplay, ForcedSnagFromItsFileIsTheForcedSnagBuiltInCpp) {
  // tests/robot/mission_test.cpp builds the forced snag as paper_default() with the male's 3 cm
  // motion-capture bias; scenarios/forced_snag.yaml states the same over the same defaults. The
  // name is the only difference, and the run does not read it: both abort at the same instant.
  MissionConfig cpp = MissionConfig::paper_default();
  cpp.male.position_bias_m = Eigen::Vector3d(0.0, 0.03, 0.0);
  MissionConfig file = load_scenario(kScenarioDir / "forced_snag.yaml");
  EXPECT_EQ(file.name, "forced_snag");
  file.name = cpp.name;
  EXPECT_EQ(to_yaml(file), to_yaml(cpp));
  const MissionRun a = run_mission(cpp);
  const MissionRun b = run_mission(load_scenario(kScenarioDir / "forced_snag.yaml"));
  EXPECT_EQ(run_difference(a.result, b.result), "");
  ASSERT_FALSE(a.result.events.empty());
  EXPECT_EQ(a.result.events.back().label, "snag");
}

}  // namespace
}  // namespace trady
