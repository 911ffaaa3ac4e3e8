// Determinism of the mission FSM: in every location, at random states, the highest-priority edges
// that are enabled all lead to the same outcome. The property (its definition, why the literal "at
// most one edge" is too strict here, and the generated states) is in the library:
// determinism_properties.hpp; `trady verify --properties --property determinism` runs it too.
//
// Seeds and case counts come from RC_PARAMS; without it a fixed default seed is used. The broken
// variant (DeterminismPropertyCanFail) must fail with a shrunk counterexample.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "property_check_expectations.hpp"
#include "trady/robot/mission.hpp"
#include "trady/robot/mission_config.hpp"
#include "trady/verification/determinism_properties.hpp"
#include "trady/verification/fsm_properties.hpp"

namespace trady {
namespace {

namespace loc = mission_location;
constexpr double kPi = std::numbers::pi;

// RapidCheck reads RC_PARAMS on the first property; a value set in the environment wins.
struct DefaultRapidCheckSeed {
  DefaultRapidCheckSeed() { ::setenv("RC_PARAMS", "seed=20240613", /*overwrite=*/0); }
};
const DefaultRapidCheckSeed default_seed;

const MissionUnderTest& shipped() {
  static const MissionUnderTest m = MissionUnderTest::shipped(MissionConfig::paper_default());
  return m;
}

RC_GTEST_PROP(DeterminismProperty, HighestPriorityEdgesAgreeInEveryLocation, ()) {
  deterministic_choice_case(shipped());
}

// Why the literal rule is too strict: below the floor both units' floor hazards are enabled.
TEST(DeterminismProperty, SeveralHazardsToTheSameAbortAreOneOutcome) {
  // GIVEN both units below the floor in standby, well aligned
  const MissionUnderTest& m = shipped();
  RelativePose standby_pose;
  standby_pose.position_m = Eigen::Vector3d(0.6, 0.0, 0.0);
  standby_pose.yaw_rad = -kPi;
  const StateVector x = mission_state_from_relative_pose(m.config, m.models, standby_pose, 0.0, 0.2, 1.0, 1.0);
  const LocationId standby = m.automaton.location_id(loc::kStandby);
  // WHEN the highest-priority enabled edges are collected
  const std::vector<EdgeId> enabled =
      highest_priority_enabled_edges(m.automaton, standby, 10.0, x, m.automaton.initial_discrete());
  // THEN the two floor hazards are enabled; the literal rule calls that a conflict, the outcome rule not
  ASSERT_EQ(enabled.size(), 2u);
  for (EdgeId e : enabled) {
    EXPECT_EQ(m.automaton.edge(e).label, "floor");
    EXPECT_EQ(m.automaton.location(m.automaton.target(e)).name, loc::kAbort);
  }
  const auto literal = highest_priority_conflict(m.automaton, standby, 10.0, x, m.automaton.initial_discrete(),
                                                 DeterminismRule::kSingleEdge);
  ASSERT_TRUE(literal.has_value());
  EXPECT_NE(literal->find("2 edges of priority"), std::string::npos) << *literal;
  EXPECT_FALSE(highest_priority_conflict(m.automaton, standby, 10.0, x, m.automaton.initial_discrete(),
                                         DeterminismRule::kSameOutcome)
                   .has_value());
  // and at the same pose in the air only "aligned" is enabled
  const StateVector flying = mission_state_from_relative_pose(m.config, m.models, standby_pose, 0.0, 1.0, 1.0, 1.0);
  const std::vector<EdgeId> forward =
      highest_priority_enabled_edges(m.automaton, standby, 10.0, flying, m.automaton.initial_discrete());
  ASSERT_EQ(forward.size(), 1u);
  EXPECT_EQ(m.automaton.edge(forward.front()).label, "aligned");
}

TEST(DeterminismProperty, WrongStateDimensionIsRejected) {
  const MissionUnderTest& m = shipped();
  EXPECT_THROW((void)highest_priority_enabled_edges(m.automaton, m.automaton.location_id(loc::kAssembled), 0.0,
                                                    StateVector::Zero(mission_separate_layout().dimension()),
                                                    m.automaton.initial_discrete()),
               std::invalid_argument);
}

TEST(DeterminismPropertyCanFail, SecondEdgeOnAlignmentToAnotherLocation) {
  // GIVEN the mission with a second edge out of standby on #1, of the same priority as "aligned",
  // straight to docking
  const MissionConfig config = MissionConfig::paper_default();
  AutomatonSpec spec = mission_spec(config);
  const auto aligned =
      std::find_if(spec.edges.begin(), spec.edges.end(), [](const EdgeSpec& e) { return e.edge.label == "aligned"; });
  ASSERT_NE(aligned, spec.edges.end());
  EdgeSpec shortcut = *aligned;
  shortcut.target = loc::kDocking;
  shortcut.edge.label = "shortcut";
  spec.edges.push_back(shortcut);
  const MissionUnderTest broken = MissionUnderTest::from(config, HybridAutomaton::from_spec(std::move(spec)));
  // WHEN the determinism property runs on it THEN RapidCheck finds and shrinks a counterexample naming
  // both edges
  test_support::expect_shrunk_failure(
      "highest-priority edges agree, with a shortcut standby → docking on #1",
      [&] { deterministic_choice_case(broken); }, "shortcut (standby → docking)");
}

}  // namespace
}  // namespace trady
