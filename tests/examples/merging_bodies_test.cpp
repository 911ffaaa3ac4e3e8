// Two bodies that merge: dimension 4 → 2 mid-run, momentum conserved.

#include <gtest/gtest.h>

#include <cmath>

#include "trady/automata/simulator.hpp"
#include "trady/examples/merging_bodies.hpp"

namespace trady::examples {
namespace {

TEST(MergingBodies, ChangesDimensionAtTheContactTimeAndConservesMomentum) {
  const MergingBodiesParameters p;
  const HybridAutomaton model = make_merging_bodies(p);
  const SimulationResult result = Simulator(model, merging_bodies_options(p)).run();
  ASSERT_EQ(result.status, RunStatus::kCompleted) << result.message;
  ASSERT_EQ(result.events.size(), 1u);
  const EventRecord& merge = result.events[0];
  EXPECT_NEAR(merge.time_s, merging_bodies_contact_time(p), 1e-9);
  ASSERT_EQ(merge.pre_state.size(), 4);
  ASSERT_EQ(merge.post_state.size(), 2);
  EXPECT_EQ(model.location(result.final_location).name, "merged");
  EXPECT_EQ(result.final_state.size(), 2);
  EXPECT_EQ(result.statistics.solver_rebuilds, 1);

  const double m1 = p.mass_1_kg;
  const double m2 = p.mass_2_kg;
  const double momentum_initial = m1 * p.velocity_1_mps + m2 * p.velocity_2_mps;
  const double momentum_pre = m1 * merge.pre_state[1] + m2 * merge.pre_state[3];
  const double momentum_post = (m1 + m2) * merge.post_state[1];
  const double momentum_final = (m1 + m2) * result.final_state[1];
  EXPECT_NEAR(momentum_pre, momentum_initial, 1e-12 * std::abs(momentum_initial));
  EXPECT_NEAR(momentum_post, momentum_pre, 1e-12 * std::abs(momentum_pre));
  EXPECT_NEAR(momentum_final, momentum_initial, 1e-12 * std::abs(momentum_initial));
  // The merged body keeps moving from the contact point: x(t_end) = x_c + v (t_end − t_c).
  const double expected_x = merge.post_state[0] + merge.post_state[1] * (result.final_time_s - merge.time_s);
  EXPECT_NEAR(result.final_state[0], expected_x, 1e-8);
}

TEST(MergingBodies, TraceCarriesBothDimensions) {
  const HybridAutomaton model = make_merging_bodies();
  const SimulationResult result = Simulator(model, merging_bodies_options()).run();
  bool saw4 = false;
  bool saw2 = false;
  for (const auto& s : result.trace) {
    saw4 = saw4 || s.state.size() == 4;
    saw2 = saw2 || s.state.size() == 2;
    EXPECT_EQ(s.state.size(), model.location(s.location).dimension);
  }
  EXPECT_TRUE(saw4);
  EXPECT_TRUE(saw2);
}

}  // namespace
}  // namespace trady::examples
