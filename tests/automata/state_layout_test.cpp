// The typed state: segment offsets, component names and lookups, typed views, errors that name
// the nearest known name, and the layout reaching the automaton (state names, discrete variables,
// a guard on a discrete variable checked by validation).

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "trady/automata/builder.hpp"
#include "trady/automata/state_layout.hpp"

namespace trady {
namespace {

StateLayout unit_layout() {
  StateLayout unit;
  unit.segment("position_m", 3, "m", {"x", "y", "z"})
      .segment("velocity_mps", 3, "m/s", {"x", "y", "z"})
      .segment("rotor_thrust_n", 4, "N");
  return unit;
}

StateLayout pair_layout() {
  StateLayout pair;
  pair.nest("female", unit_layout()).nest("male", unit_layout()).scalar("clock_s", "s");
  return pair;
}

TEST(StateLayout, OffsetsAndNamesFollowTheSegments) {
  const StateLayout pair = pair_layout();
  EXPECT_EQ(pair.dimension(), 21);
  EXPECT_EQ(pair.segment_named("male.position_m").offset, 10);
  EXPECT_EQ(pair.component("male.position_m.z"), 12);
  EXPECT_EQ(pair.component("male.position_m[2]"), 12);  // the index form works for named components too
  EXPECT_EQ(pair.component("female.rotor_thrust_n[3]"), 9);
  EXPECT_EQ(pair.component("clock_s"), 20);
  EXPECT_EQ(pair.unit_of(12), "m");
  EXPECT_EQ(pair.unit_of(20), "s");
  const std::vector<std::string> names = pair.component_names();
  ASSERT_EQ(names.size(), 21u);
  EXPECT_EQ(names[0], "female.position_m.x");
  EXPECT_EQ(names[6], "female.rotor_thrust_n[0]");
  EXPECT_EQ(names[20], "clock_s");
  for (int i = 0; i < pair.dimension(); ++i) {
    EXPECT_EQ(pair.component(names[static_cast<std::size_t>(i)]), i) << names[static_cast<std::size_t>(i)];
    EXPECT_EQ(pair.component_name(i), names[static_cast<std::size_t>(i)]);
  }
}

TEST(StateLayout, LookupsThatMissSayWhatIsKnown) {
  const StateLayout pair = pair_layout();
  EXPECT_FALSE(pair.find_component("male.position_m.w").has_value());
  EXPECT_FALSE(pair.find_component("male.position_m[3]").has_value());
  EXPECT_FALSE(pair.find_component("male.position_m").has_value());  // a segment, not a component
  EXPECT_FALSE(pair.find_component("male.position_m[-1]").has_value());
  try {
    (void)pair.component("male.positon_m.z");
    FAIL() << "an unknown component must throw";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'male.position_m.z'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)pair.segment_named("pilot"), std::out_of_range);
  EXPECT_THROW((void)pair.component_name(21), std::out_of_range);
}

TEST(StateLayout, ViewsReadAndWriteTheirSegment) {
  const StateLayout pair = pair_layout();
  StateVector x = StateVector::LinSpaced(21, 0.0, 20.0);
  const SegmentView male_velocity = pair.view("male.velocity_mps");
  EXPECT_EQ(male_velocity.offset, 13);
  EXPECT_EQ(male_velocity.size, 3);
  EXPECT_DOUBLE_EQ(male_velocity.of(x)[1], 14.0);
  male_velocity.of(x).setConstant(-1.0);
  EXPECT_DOUBLE_EQ(x[15], -1.0);
  EXPECT_DOUBLE_EQ(x[16], 16.0);
  const ConstStateRef read_only = x;
  EXPECT_DOUBLE_EQ(pair.view("clock_s").of(read_only)[0], 20.0);
  // A prefix views every segment under it.
  const SegmentView male = pair.view("male");
  EXPECT_EQ(male.offset, 10);
  EXPECT_EQ(male.size, 10);
}

TEST(StateLayout, BadSegmentsAreRejected) {
  StateLayout l;
  l.segment("a", 2, "", {"x", "y"});
  EXPECT_THROW(l.segment("a", 1), std::invalid_argument);                    // twice
  EXPECT_THROW(l.scalar("a.x"), std::invalid_argument);                      // the name of a's component
  EXPECT_THROW(l.segment("b", 0), std::invalid_argument);                    // empty
  EXPECT_THROW(l.segment("b", 2, "", {"only_one"}), std::invalid_argument);  // components ≠ size
  EXPECT_THROW(l.scalar("has space"), std::invalid_argument);
  EXPECT_THROW(l.scalar("trailing."), std::invalid_argument);
  EXPECT_THROW(l.scalar("9lives"), std::invalid_argument);
  EXPECT_THROW(l.scalar("quote\""), std::invalid_argument);
  EXPECT_THROW(l.segment("c", 2, "", {"x", "y,z"}), std::invalid_argument);
  EXPECT_EQ(l.dimension(), 2);  // a rejected segment leaves the layout as it was
}

TEST(StateLayout, TheAutomatonCarriesItsLayouts) {
  AutomatonBuilder b("layouts");
  StateLayout ball;
  ball.scalar("height_m", "m").scalar("velocity_mps", "m/s");
  b.location("fall").layout(ball).flow([](double, ConstStateRef x, StateRef xdot) {
    xdot[0] = x[1];
    xdot[1] = -9.81;
  });
  b.location("rest").dimension(2).flow([](double, ConstStateRef, StateRef xdot) { xdot.setZero(); });
  b.discrete(StateLayout{}.scalar("bounces", "1").segment("last_impact", 2, "", {"time_s", "speed_mps"}),
             StateVector::Zero(3));
  b.edge("fall", "rest").on("stop").when(Predicate::discrete_at_least("bounces ≥ 3", 0, 3.0));
  b.initial("fall", (StateVector(2) << 1.0, 0.0).finished());
  const HybridAutomaton h = b.build();
  EXPECT_EQ(h.location(0).layout, ball);
  EXPECT_EQ(h.location(0).state_names(), (std::vector<std::string>{"height_m", "velocity_mps"}));
  EXPECT_EQ(h.location(1).state_names(), (std::vector<std::string>{"x0", "x1"}));
  EXPECT_EQ(h.discrete_names(), (std::vector<std::string>{"bounces", "last_impact.time_s", "last_impact.speed_mps"}));
  EXPECT_EQ(h.discrete_layout().component("last_impact.speed_mps"), 2);
  // to_spec keeps the layouts.
  EXPECT_EQ(HybridAutomaton::from_spec(h.to_spec()).discrete_layout(), h.discrete_layout());
}

TEST(StateLayout, AGuardReadingAnUndeclaredDiscreteVariableIsReported) {
  AutomatonBuilder b("undeclared");
  b.location("a").states({"x"}).flow([](double, ConstStateRef, StateRef xdot) { xdot.setZero(); });
  b.location("b").states({"x"}).flow([](double, ConstStateRef, StateRef xdot) { xdot.setZero(); });
  b.discrete(StateLayout{}.scalar("armed"), StateVector::Zero(1));
  b.edge("a", "b").on("go").when(Predicate::discrete_at_least("d2 ≥ 1", 2, 1.0));
  b.initial("a", StateVector::Zero(1));
  try {
    (void)b.build();
    FAIL() << "a guard on d[2] with one discrete variable must be rejected";
  } catch (const InvalidAutomaton& e) {
    EXPECT_NE(std::string(e.what()).find("reads discrete variable 2 but the automaton declares 1"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace trady
