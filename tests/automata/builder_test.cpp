// Builder and validation: a well-formed automaton and each kind of malformed one, by message.

#include <gtest/gtest.h>

#include "trady/automata/builder.hpp"

namespace trady {
namespace {

void constant_flow(double, ConstStateRef x, StateRef xdot) { xdot.setConstant(x.size() > 0 ? 1.0 : 0.0); }

AutomatonBuilder two_location_builder() {
  AutomatonBuilder b("pair");
  b.location("a").states({"x"}).flow(constant_flow);
  b.location("b").states({"x"}).flow(constant_flow).terminal();
  b.edge("a", "b").on("go").when(Predicate::component_at_least("x ≥ 1", 0, 1.0)).priority(2).urgent();
  b.initial("a", StateVector::Zero(1));
  return b;
}

std::string build_error(const AutomatonBuilder& b) {
  try {
    (void)b.build();
  } catch (const InvalidAutomaton& e) {
    return e.what();
  }
  return "";
}

TEST(Builder, BuildsTheDiagram) {
  const HybridAutomaton h = two_location_builder().build();
  EXPECT_EQ(h.name(), "pair");
  ASSERT_EQ(h.location_count(), 2u);
  ASSERT_EQ(h.edge_count(), 1u);
  EXPECT_EQ(h.location(h.initial_location()).name, "a");
  EXPECT_EQ(h.edge(0).label, "go");
  EXPECT_EQ(h.edge(0).priority, 2);
  EXPECT_TRUE(h.edge(0).urgent);
  EXPECT_EQ(h.source(0), h.location_id("a"));
  EXPECT_EQ(h.target(0), h.location_id("b"));
  EXPECT_TRUE(h.location(h.location_id("b")).terminal);
  EXPECT_EQ(h.describe_edge(0), "go (a → b)");
  EXPECT_EQ(boost::num_edges(h.graph()), 1u);
}

TEST(Builder, OutEdgesAreSortedByPriorityThenDeclaration) {
  AutomatonBuilder b("prio");
  b.location("a").dimension(1).flow(constant_flow);
  b.edge("a", "a").on("low").priority(0);
  b.edge("a", "a").on("high").priority(5);
  b.edge("a", "a").on("also_low").priority(0);
  b.initial("a", StateVector::Zero(1));
  const HybridAutomaton h = b.build();
  const auto& out = h.out_edges(0);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(h.edge(out[0]).label, "high");
  EXPECT_EQ(h.edge(out[1]).label, "low");
  EXPECT_EQ(h.edge(out[2]).label, "also_low");
  EXPECT_EQ(h.location(0).state_names(), std::vector<std::string>{"x0"});
}

TEST(Builder, UnknownLocationLookupListsTheKnownOnes) {
  const HybridAutomaton h = two_location_builder().build();
  try {
    (void)h.location_id("c");
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("no location 'c'; known locations: a, b"), std::string::npos) << e.what();
  }
}

TEST(Validation, RejectsDuplicateLocation) {
  AutomatonBuilder b = two_location_builder();
  b.location("a").states({"x"}).flow(constant_flow);
  EXPECT_NE(build_error(b).find("location 'a': is declared twice"), std::string::npos) << build_error(b);
}

TEST(Validation, RejectsUnknownEdgeEndpoints) {
  AutomatonBuilder b = two_location_builder();
  b.edge("a", "nowhere").on("lost");
  const std::string msg = build_error(b);
  EXPECT_NE(msg.find("edge 'lost' (a → nowhere): target location 'nowhere' is unknown; known: a, b"), std::string::npos)
      << msg;
}

TEST(Validation, RejectsMissingFlow) {
  AutomatonBuilder b = two_location_builder();
  b.location("c").states({"x"});
  EXPECT_NE(build_error(b).find("location 'c': has no flow"), std::string::npos);
}

TEST(Validation, RejectsMissingInitialLocation) {
  AutomatonBuilder b("no_init");
  b.location("a").states({"x"}).flow(constant_flow);
  EXPECT_NE(build_error(b).find("has no initial location"), std::string::npos);
}

TEST(Validation, RejectsInitialStateOfTheWrongSize) {
  AutomatonBuilder b = two_location_builder();
  b.initial("a", StateVector::Zero(3));
  EXPECT_NE(build_error(b).find("initial state: has 3 components but location 'a' has dimension 1"), std::string::npos)
      << build_error(b);
}

TEST(Validation, RejectsResetOfTheWrongDimension) {
  AutomatonBuilder b("merge");
  b.location("two").states({"x", "y"}).flow(constant_flow);
  b.location("one").states({"z"}).flow(constant_flow);
  b.edge("two", "one").on("bad").reset([](double, ConstStateRef x) { return StateVector(x); });
  b.initial("two", StateVector::Zero(2));
  const std::string msg = build_error(b);
  EXPECT_NE(msg.find("edge 'bad' (two → one): reset returns 2 components but target 'one' has dimension 1"),
            std::string::npos)
      << msg;
}

TEST(Validation, RejectsMissingResetAcrossDimensions) {
  AutomatonBuilder b("merge");
  b.location("two").states({"x", "y"}).flow(constant_flow);
  b.location("one").states({"z"}).flow(constant_flow);
  b.edge("two", "one").on("identity");
  b.initial("two", StateVector::Zero(2));
  EXPECT_NE(build_error(b).find("has no reset but goes from dimension 2 to dimension 1"), std::string::npos);
}

TEST(Validation, RejectsGuardOfTheWrongArity) {
  AutomatonBuilder b = two_location_builder();
  b.edge("a", "b").on("wide").when(Predicate::component_at_least("x2 ≥ 0", 2, 0.0));
  b.edge("a", "b").on("declared").when(Predicate::component_at_least("x0 ≥ 0", 0, 0.0).with_arity(4));
  const std::string msg = build_error(b);
  EXPECT_NE(msg.find("edge 'wide' (a → b): guard 'x2 ≥ 0' reads state component 2 but the location has dimension 1"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("edge 'declared' (a → b): guard 'x0 ≥ 0' is written for states of dimension 4"), std::string::npos)
      << msg;
}

TEST(Validation, RejectsInvariantOfTheWrongArity) {
  AutomatonBuilder b = two_location_builder();
  b.location("c").states({"x"}).flow(constant_flow).invariant(Predicate::component_at_most("y ≤ 0", 1, 0.0));
  EXPECT_NE(build_error(b).find("location 'c': invariant 'y ≤ 0' reads state component 1"), std::string::npos);
}

TEST(Validation, ReportsEveryProblemAtOnce) {
  AutomatonBuilder b("broken");
  b.location("a");                                                      // no states, no flow
  b.edge("a", "z");                                                     // unknown target
  b.every("tick", 0.0, [](double, LocationId, StateRef, StateRef) {});  // zero period
  const auto problems = b.problems();
  EXPECT_GE(problems.size(), 5u);
  try {
    (void)b.build();
    FAIL();
  } catch (const InvalidAutomaton& e) {
    EXPECT_EQ(e.problems().size(), problems.size());
    EXPECT_NE(std::string(e.what()).find("automaton 'broken' is malformed"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("time event 'tick': has period"), std::string::npos) << e.what();
  }
}

TEST(Validation, RejectsDiscreteNameAndValueMismatch) {
  AutomatonBuilder b = two_location_builder();
  b.discrete({"u", "w"}, StateVector::Zero(1));
  EXPECT_NE(build_error(b).find("discrete variables: 2 names but 1 initial values"), std::string::npos);
}

}  // namespace
}  // namespace trady
