// Predicates: conjunction semantics, robustness, arity, description.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "trady/guards/predicate.hpp"

namespace trady {
namespace {

StateVector vec2(double a, double b) { return (StateVector(2) << a, b).finished(); }

TEST(Predicate, EmptyConjunctionIsTrueWithInfiniteRobustness) {
  const Predicate p;
  EXPECT_TRUE(p.is_trivial());
  EXPECT_TRUE(p.holds(0.0, vec2(1, 2)));
  EXPECT_EQ(p.robustness(0.0, vec2(1, 2)), std::numeric_limits<double>::infinity());
  EXPECT_EQ(p.describe(), "true");
}

TEST(Predicate, RobustnessIsTheMinimumOverConjuncts) {
  const Predicate p = Predicate::component_at_least("x0 ≥ 1", 0, 1.0) && Predicate::component_at_most("x1 ≤ 5", 1, 5.0);
  EXPECT_DOUBLE_EQ(p.robustness(0.0, vec2(3.0, 4.5)), 0.5);   // min(2, 0.5)
  EXPECT_DOUBLE_EQ(p.robustness(0.0, vec2(0.0, 4.5)), -1.0);  // min(−1, 0.5)
  EXPECT_EQ(p.weakest_conjunct(0.0, vec2(0.0, 4.5)), 0u);
  EXPECT_EQ(p.describe(), "x0 ≥ 1 ∧ x1 ≤ 5");
  EXPECT_EQ(p.minimum_dimension(), 2);
}

TEST(Predicate, ConjunctsReadTheDiscreteVariables) {
  const StateVector d = (StateVector(2) << 0.0, 3.0).finished();
  const Predicate p = Predicate::discrete_at_least("d1 ≥ 2", 1, 2.0) && Predicate::component_at_least("x0 ≥ 1", 0, 1.0);
  EXPECT_TRUE(p.reads_discrete());
  EXPECT_EQ(p.minimum_discrete(), 2);
  EXPECT_DOUBLE_EQ(p.robustness(0.0, vec2(4.0, 0.0), d), 1.0);  // min(3 − 2, 4 − 1)
  EXPECT_TRUE(p.holds(0.0, vec2(4.0, 0.0), d));
  EXPECT_EQ(p.weakest_conjunct(0.0, vec2(4.0, 0.0), d), 0u);
  const StateVector unset = StateVector::Zero(2);
  EXPECT_FALSE(p.holds(0.0, vec2(4.0, 0.0), unset));
  // Without d, a predicate that reads it cannot be evaluated: an error, not an out-of-range read.
  EXPECT_THROW((void)p.robustness(0.0, vec2(4.0, 0.0)), std::logic_error);
  EXPECT_THROW((void)p.holds(0.0, vec2(4.0, 0.0)), std::logic_error);
  // A three-argument lambda reads d; a two-argument one does not.
  Predicate q;
  q.require("x0 ≤ d0", [](double, ConstStateRef x, ConstStateRef dd) { return dd[0] - x[0]; });
  EXPECT_TRUE(q.reads_discrete());
  EXPECT_DOUBLE_EQ(q.robustness(0.0, vec2(1.0, 0.0), (StateVector(1) << 2.5).finished()), 1.5);
  EXPECT_FALSE(Predicate::component_at_least("x0 ≥ 1", 0, 1.0).reads_discrete());
  EXPECT_THROW((void)Predicate::discrete_at_most("bad", -1, 0.0), std::invalid_argument);
}

TEST(Predicate, ToleranceWidensTheBoundary) {
  const Predicate p = Predicate::component_at_least("x0 ≥ 1", 0, 1.0);
  EXPECT_FALSE(p.holds(0.0, vec2(1.0 - 1e-10, 0.0)));
  EXPECT_TRUE(p.holds(0.0, vec2(1.0 - 1e-10, 0.0), 1e-9));
}

TEST(Predicate, TimeDependentConjunct) {
  const Predicate after_two = Predicate::at_least_zero("t ≥ 2", [](double t, ConstStateRef) { return t - 2.0; });
  EXPECT_FALSE(after_two.holds(1.0, vec2(0, 0)));
  EXPECT_TRUE(after_two.holds(2.5, vec2(0, 0)));
}

TEST(Predicate, ConjoiningDifferentAritiesIsRejectedWithBothNamed) {
  Predicate a = Predicate::component_at_least("a", 0, 0.0).with_arity(2);
  Predicate b = Predicate::component_at_least("b", 0, 0.0).with_arity(3);
  try {
    (void)(a && b);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'a' (arity 2)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'b' (arity 3)"), std::string::npos) << e.what();
  }
}

TEST(Predicate, RejectsMissingFunctionAndBadArity) {
  Predicate p;
  EXPECT_THROW(p.require("g", nullptr), std::invalid_argument);
  EXPECT_THROW(p.with_arity(0), std::invalid_argument);
  EXPECT_THROW((void)Predicate::component_at_least("neg", -1, 0.0), std::invalid_argument);
}

TEST(CrossingDirection, MapsToCvodeCodes) {
  EXPECT_EQ(cvode_root_direction(CrossingDirection::kRising), 1);
  EXPECT_EQ(cvode_root_direction(CrossingDirection::kFalling), -1);
  EXPECT_EQ(cvode_root_direction(CrossingDirection::kEither), 0);
}

// The sign of the robustness agrees with the boolean value (tolerance 0), for random boxes.
RC_GTEST_PROP(PredicateProperty, RobustnessSignAgreesWithTruth, (double a, double b, double x, double y)) {
  RC_PRE(std::isfinite(a) && std::isfinite(b) && std::isfinite(x) && std::isfinite(y));
  const Predicate p = Predicate::component_at_least("x ≥ a", 0, a) && Predicate::component_at_most("y ≤ b", 1, b);
  const StateVector s = vec2(x, y);
  const double r = p.robustness(0.0, s);
  RC_ASSERT(p.holds(0.0, s) == (r >= 0.0));
  RC_ASSERT(r == std::min(x - a, b - y));
}

}  // namespace
}  // namespace trady
