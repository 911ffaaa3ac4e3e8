// The mission as a model of the generic API: the same run as run_mission, specs on its names and
// parameters, and a campaign that does not depend on its thread count.

#include <gtest/gtest.h>

#include "trady/robot/mission.hpp"
#include "trady/robot/mission_model.hpp"
#include "trady/scenarios/scenario.hpp"
#include "trady/verification/model_campaign.hpp"

namespace trady {
namespace {

TEST(MissionModel, TheDefaultsRunTheScenariosMission) {
  const MissionConfig base = default_scenario();
  const Model model = mission_model(base);
  EXPECT_EQ(model.parameters.size(), 8U);
  RunDraw draw;
  draw.parameters = model.defaults();
  draw.seed = base.seed;
  const ModelRun run = run_model(
      model, draw,
      {"F[0, 40] in(complete)", "G(in(docking) -> abs(male.velocity_mps.z) <= 0.3)", "G(abs(noise_scale - 1) <= 0)"});
  const MissionRun reference = run_mission(base);
  ASSERT_EQ(run.result.events.size(), reference.result.events.size());
  for (std::size_t i = 0; i < run.result.events.size(); ++i) {
    EXPECT_EQ(run.result.events[i].time_s, reference.result.events[i].time_s) << i;
    EXPECT_EQ(run.result.events[i].label, reference.result.events[i].label) << i;
  }
  EXPECT_TRUE(run.outcomes[0].satisfied);
  EXPECT_TRUE(run.outcomes[1].satisfied) << run.outcomes[1].robustness;
  EXPECT_TRUE(run.outcomes[2].satisfied);
}

TEST(MissionModel, ParametersReachTheConfigurationAndTheSpecs) {
  const MissionConfig base = default_scenario();
  const Model model = mission_model(base);
  const ParameterValues v = model.with({{"male_offset_z_m", 0.02}, {"gust_sigma_scale", 0.5}});
  const MissionConfig c = mission_model_config(base, v);
  EXPECT_DOUBLE_EQ(c.male.start_position_m.z(), base.male.start_position_m.z() + 0.02);
  EXPECT_TRUE(c.disturbances.gust.sigma_n.isApprox(base.disturbances.gust.sigma_n * 0.5));
  RunDraw draw;
  draw.parameters = v;
  const ModelRun run = run_model(model, draw, {"G(gust_sigma_scale < 0.6 & male_offset_z_m > 0.01)"}, 1.0);
  EXPECT_TRUE(run.outcomes[0].satisfied);
  EXPECT_THROW((void)model.with({{"noise_scale", 3.0}}), std::invalid_argument);
  EXPECT_THROW((void)model.with({{"male_mass_scale", base.male.mass_scale + 0.05}}), std::invalid_argument);
}

TEST(MissionModel, ACampaignOnTheMissionIsTheSameOnOneAndTwoThreads) {
  const Model model = mission_model(default_scenario());
  ModelCampaignOptions options;
  options.runs = 4;
  options.seed = 3;
  options.end_time_s = 8.0;
  options.jobs = 2;
  const std::vector<std::string> specs = {"G(in(standby) -> female.position_m.z > 0.3)"};
  const ModelCampaignResult two = run_model_campaign(model, specs, {}, options);
  options.jobs = 1;
  const ModelCampaignResult one = run_model_campaign(model, specs, {}, options);
  ASSERT_EQ(one.records.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(one.records[i].draw.seed, two.records[i].draw.seed);
    EXPECT_EQ(one.records[i].outcomes[0].robustness, two.records[i].outcomes[0].robustness);
  }
}

}  // namespace
}  // namespace trady
