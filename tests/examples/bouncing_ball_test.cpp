// The bouncing ball against its closed form (h0 = 10 m, g = 9.81 m/s², e = 0.8).

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

#include "trady/automata/simulator.hpp"
#include "trady/examples/bouncing_ball.hpp"

namespace trady::examples {
namespace {

TEST(BouncingBall, ZenoTimeClosedFormMatchesTheQuotedValue) {
  // t∞ = √(2·10/9.81)·(1.8/0.2) = 12.8506… s
  EXPECT_NEAR(bouncing_ball_zeno_time({}), 12.851, 5e-4);
}

TEST(BouncingBall, FirstTenBounceTimesMatchClosedFormAtRtol1e10) {
  // GIVEN the default ball and rtol 1e-10
  const BouncingBallParameters p;
  const HybridAutomaton ball = make_bouncing_ball(p);
  SimulationOptions options = bouncing_ball_options(p);
  ASSERT_EQ(options.relative_tolerance, 1e-10);
  // WHEN it is simulated
  const SimulationResult result = Simulator(ball, options).run();
  // THEN the first ten bounces are within 1e-9 s of the closed form
  const auto expected = bouncing_ball_bounce_times(p, 10);
  ASSERT_GE(result.events.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_NEAR(result.events[k].time_s, expected[k], 1e-9) << "bounce " << k + 1;
    EXPECT_EQ(result.events[k].label, "bounce");
  }
}

TEST(BouncingBall, StopsWithZenoStatusNearTheAccumulationTimeQuickly) {
  const BouncingBallParameters p;
  const HybridAutomaton ball = make_bouncing_ball(p);
  const auto start = std::chrono::steady_clock::now();
  const SimulationResult result = Simulator(ball, bouncing_ball_options(p)).run();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double t_zeno = bouncing_ball_zeno_time(p);

  ASSERT_EQ(result.status, RunStatus::kZeno) << result.message;
  ASSERT_TRUE(result.zeno.has_value());
  EXPECT_NEAR(result.final_time_s, t_zeno, 1e-3);
  EXPECT_NEAR(result.zeno->accumulation_time_estimate_s, t_zeno, 1e-3);
  EXPECT_LE(result.final_time_s, t_zeno);
  ASSERT_EQ(result.zeno->edges_involved.size(), 1u);
  EXPECT_EQ(result.zeno->edges_involved[0], "bounce (falling → falling)");
  // Not a timed assertion on performance: a generous bound that only catches a hang.
  EXPECT_LT(wall_s, 30.0);
  RecordProperty("wall_time_s", std::to_string(wall_s));
}

TEST(BouncingBall, EveryJumpHappensWhereItsGuardHolds) {
  const HybridAutomaton ball = make_bouncing_ball();
  const SimulationResult result = Simulator(ball, bouncing_ball_options()).run();
  const Predicate& guard = ball.edge(0).guard;
  for (const auto& e : result.events) {
    EXPECT_TRUE(guard.holds(e.time_s, e.pre_state, 1e-9)) << "at t = " << e.time_s;
    EXPECT_NEAR(e.post_state[1], -0.8 * e.pre_state[1], 1e-15 + 1e-12 * std::abs(e.pre_state[1]));
    EXPECT_EQ(e.post_state[0], 0.0);
  }
}

TEST(BouncingBall, BdfAlsoMatchesTheClosedForm) {
  const BouncingBallParameters p;
  SimulationOptions options = bouncing_ball_options(p);
  options.integrator = Integrator::kBdf;
  const SimulationResult result = Simulator(make_bouncing_ball(p), options).run();
  const auto expected = bouncing_ball_bounce_times(p, 10);
  ASSERT_GE(result.events.size(), 10u);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(result.events[k].time_s, expected[k], 1e-9) << "bounce " << k + 1;
}

// ARKODE's explicit Runge–Kutta tables at the ball's options keep the closed-form bound.
class BouncingBallErk : public ::testing::TestWithParam<Integrator> {};

TEST_P(BouncingBallErk, MatchesTheClosedForm) {
  const BouncingBallParameters p;
  SimulationOptions options = bouncing_ball_options(p);
  options.integrator = GetParam();
  const SimulationResult result = Simulator(make_bouncing_ball(p), options).run();
  const auto expected = bouncing_ball_bounce_times(p, 10);
  ASSERT_GE(result.events.size(), 10u) << result.message;
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(result.events[k].time_s, expected[k], 1e-9) << "bounce " << k + 1;
  EXPECT_GT(result.statistics.steps, 0);
  EXPECT_GT(result.statistics.root_evaluations, 0);
  EXPECT_EQ(result.statistics.jacobian_evaluations, 0);  // explicit: no Newton iteration
}

INSTANTIATE_TEST_SUITE_P(Tables, BouncingBallErk,
                         ::testing::Values(Integrator::kErkBogackiShampine, Integrator::kErkDormandPrince,
                                           Integrator::kErkVerner),
                         [](const ::testing::TestParamInfo<Integrator>& info) {
                           return std::string(to_string(info.param));
                         });

TEST(BouncingBall, RejectsRestitutionOutsideTheOpenUnitInterval) {
  BouncingBallParameters p;
  p.restitution = 1.0;
  EXPECT_THROW((void)make_bouncing_ball(p), std::invalid_argument);
}

}  // namespace
}  // namespace trady::examples
