// Campaigns, falsification and the stateful property test of any model, on the shipped examples
// against closed forms.

#include <gtest/gtest.h>

#include <cmath>

#include "trady/examples/bouncing_ball.hpp"
#include "trady/examples/cart_pole.hpp"
#include "trady/examples/registry.hpp"
#include "trady/verification/model_campaign.hpp"
#include "trady/verification/model_properties.hpp"

namespace trady {
namespace {

const ModelRegistry& models() {
  static const ModelRegistry r = [] {
    ModelRegistry m;
    examples::register_examples(m);
    return m;
  }();
  return r;
}

TEST(Distribution, DrawsStayInTheirRange) {
  SplitMix64 g(7);
  for (int k = 0; k < 1000; ++k) {
    const double u = Distribution::uniform(1.0, 2.0).draw(g, 0.0, 10.0);
    EXPECT_GE(u, 1.0);
    EXPECT_LE(u, 2.0);
    const double n = Distribution::normal(0.0, 5.0).draw(g, -1.0, 1.0);  // truncated
    EXPECT_GE(n, -1.0);
    EXPECT_LE(n, 1.0);
  }
  EXPECT_EQ(Distribution::fixed(3.0).draw(g, 0.0, 10.0), 3.0);
  EXPECT_THROW(Distribution::uniform(1.0, 20.0).check("x", 0.0, 10.0), std::invalid_argument);
  EXPECT_THROW(Distribution::normal(1.0, 0.0).check("x", 0.0, 10.0), std::invalid_argument);
}

TEST(ModelCampaign, APlanNamingAnUnknownParameterSaysWhichAreKnown) {
  CampaignPlan plan;
  plan.parameters["heigth"] = Distribution::fixed(1.0);
  try {
    plan.check(models().get("bouncing_ball"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("initial_height_m, gravity_mps2, restitution"), std::string::npos) << e.what();
  }
}

// F[0, 2] event(bounce) holds iff the first bounce t1 = √(2 h0 / g) comes within 2 s, i.e.
// h0 ≤ 2 g. With h0 ~ U(1, 4g − 1) and g = 9.81, P = (2g − 1) / (4g − 2).
TEST(ModelCampaign, EveryRunAgreesWithTheClosedFormAndTheRateWithItsInterval) {
  const Model& ball = models().get("bouncing_ball");
  const double g = 9.81;
  CampaignPlan plan;
  plan.parameters["initial_height_m"] = Distribution::uniform(1.0, 4.0 * g - 1.0);
  plan.parameters["gravity_mps2"] = Distribution::fixed(g);
  plan.parameters["restitution"] = Distribution::fixed(0.8);
  ModelCampaignOptions options;
  options.runs = 200;
  options.seed = 11;
  options.jobs = 2;
  options.end_time_s = 3.0;
  const std::vector<std::string> specs = {"F[0, 2] event(bounce)", "G(h >= -1e-9)"};
  const ModelCampaignResult r = run_model_campaign(ball, specs, plan, options);
  ASSERT_EQ(r.records.size(), 200U);
  for (const auto& rec : r.records) {
    const double h0 = rec.draw.parameters[0];
    EXPECT_EQ(rec.outcomes[0].satisfied, std::sqrt(2.0 * h0 / g) <= 2.0) << "run " << rec.index << " h0 = " << h0;
    EXPECT_TRUE(rec.outcomes[1].satisfied) << "run " << rec.index;
  }
  const double p = (2.0 * g - 1.0) / (4.0 * g - 2.0);
  EXPECT_TRUE(r.summaries[0].clopper_pearson.contains(p)) << r.summaries[0].satisfied << "/200 against " << p;
  EXPECT_EQ(r.summaries[1].satisfied, 200);

  // The same campaign on one thread: the same records.
  options.jobs = 1;
  const ModelCampaignResult one = run_model_campaign(ball, specs, plan, options);
  for (std::size_t i = 0; i < r.records.size(); ++i) {
    EXPECT_EQ(one.records[i].draw.parameters, r.records[i].draw.parameters);
    EXPECT_EQ(one.records[i].outcomes[0].robustness, r.records[i].outcomes[0].robustness);
  }
}

TEST(ModelCampaign, AnInterruptKeepsTheFinishedRuns) {
  ModelCampaignOptions options;
  options.runs = 50;
  options.end_time_s = 1.0;
  int started = 0;
  options.stop_requested = [&] { return ++started > 5; };
  const ModelCampaignResult r = run_model_campaign(models().get("thermostat"), {"G(x > 0)"}, {}, options);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.records.size(), 5U);
  EXPECT_EQ(r.summaries[0].runs, 5);
}

// The thermostat's lowest temperature is its low threshold (declared in [15, 19]): the least
// robustness of G(x >= 17.5) is 15 − 17.5 = −2.5.
TEST(ModelFalsification, FindsTheLowThresholdsEndOfTheRange) {
  ModelFalsificationOptions options;
  options.evaluations = 60;
  options.end_time_s = 60.0;
  const ModelFalsificationResult r = falsify_model(models().get("thermostat"), "G(x >= 17.5)", CampaignPlan{}, options);
  EXPECT_EQ(r.dimensions.size(), 5U);
  EXPECT_NEAR(r.nominal_robustness, 17.0 - 17.5, 1e-6);  // the centre of [15, 19]
  EXPECT_LT(r.best_robustness, -2.4);
  EXPECT_GE(r.best_robustness, -2.5 - 1e-6);
  EXPECT_LE(r.evaluations, 60);
}

TEST(ModelProperties, ATrueSpecPassesAndAWrongOneShrinksToAReplayableRun) {
  const Model& ball = models().get("bouncing_ball");
  ModelPropertyOptions options;
  options.check.cases = 20;
  options.check.seed = 3;
  options.end_time_s = 5.0;
  EXPECT_TRUE(check_model_properties(ball, {"G(h >= -1e-9)"}, options).check.passed());

  // A push on the balancing cart-pole beyond its capture impulse makes it fall.
  const Model& cart = models().get("cart_pole");
  ModelPropertyOptions push;
  push.check.cases = 50;
  push.check.seed = 5;
  push.vary_parameters = false;
  push.max_inputs = 2;
  push.end_time_s = 12.0;
  const std::string spec = "G(!event(fall))";
  const ModelPropertyResult r = check_model_properties(cart, {spec}, push);
  ASSERT_FALSE(r.check.passed()) << r.check.message;
  ASSERT_TRUE(r.counterexample);
  EXPECT_EQ(r.counterexample->inputs.size(), 1U);  // shrunk to one push
  const ModelRun replay = run_model(cart, *r.counterexample, {spec}, push.end_time_s);
  EXPECT_FALSE(replay.outcomes[0].satisfied);
  EXPECT_EQ(replay.outcomes[0].robustness, r.counterexample_robustness);
}

}  // namespace
}  // namespace trady
