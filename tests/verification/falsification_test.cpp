// Falsification of the mission: the search lowers the robustness below the nominal scenario's, its
// worst case replays to the same robustness, and the two specifications score as defined.

#include <gtest/gtest.h>

#include "trady/verification/falsification.hpp"

namespace trady {
namespace {

TEST(Falsification, SearchFindsAWorseCaseThatReplays) {
  const MissionConfig base = MissionConfig::paper_default();
  FalsificationOptions o;
  o.spec = FalsificationSpec::kAltitudeAfterSwitch;
  o.altitude_limit_m = 0.1;
  o.evaluations = 16;
  o.restarts = 2;
  o.seed = 3;
  const FalsificationResult r = falsify(base, o);
  EXPECT_EQ(r.evaluations, 16);
  ASSERT_EQ(r.history.size(), 16u);
  EXPECT_LE(r.best_robustness, r.nominal_robustness);
  EXPECT_EQ(r.best_robustness, *std::min_element(r.history.begin(), r.history.end()));
  // The worst case is a scenario: running it gives the same robustness (runs are deterministic).
  EXPECT_EQ(specification_robustness(o.spec, run_mission(r.worst_case), o.altitude_limit_m), r.best_robustness);
}

TEST(Falsification, NoSnagScoresTheForcedSnagNegative) {
  MissionConfig snag = MissionConfig::paper_default();
  snag.male.position_bias_m = Eigen::Vector3d(0.0, 0.03, 0.0);
  EXPECT_LT(specification_robustness(FalsificationSpec::kNoSnag, run_mission(snag)), 0.0);
  EXPECT_GT(specification_robustness(FalsificationSpec::kNoSnag, run_mission(MissionConfig::paper_default())), 0.0);
}

TEST(Falsification, RejectsABadBudgetAndUnknownSpecs) {
  FalsificationOptions o;
  o.evaluations = 1;
  EXPECT_THROW((void)falsify(MissionConfig::paper_default(), o), std::invalid_argument);
  EXPECT_THROW((void)falsification_spec_from_string("fast"), std::invalid_argument);
  EXPECT_EQ(falsification_spec_from_string("no_snag"), FalsificationSpec::kNoSnag);
}

}  // namespace
}  // namespace trady
