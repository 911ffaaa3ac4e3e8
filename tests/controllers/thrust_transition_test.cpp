// Thrust transition (equation:trans_lambda, equation:trans_sum, equation:weight_func).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <stdexcept>

#include "trady/controllers/saturation.hpp"
#include "trady/controllers/thrust_transition.hpp"

namespace trady {
namespace {

TEST(ThrustTransition, WeightStartsAtZeroAndReaches099After120Cycles) {
  const ThrustTransition transition;  // a = 0.9 per 0.025 s cycle
  EXPECT_EQ(transition.weight(0.0), 0.0);
  EXPECT_GE(transition.weight(120.0), 0.99);  // the paper: 0.99 at 120 cycles ≈ 3 s
  EXPECT_LT(transition.weight(100.0), 0.99);
  EXPECT_NEAR(transition.weight(120.0), 1.0 - 1.0 / 109.0, 1e-15);
  for (int k = 0; k < 1000; ++k) EXPECT_LT(transition.weight(k), transition.weight(k + 1));
  EXPECT_LT(transition.weight(1e9), 1.0);
}

TEST(ThrustTransition, FirstCycleKeepsTheFrozenTotalAndTheNewDirection) {
  // GIVEN a unit that hovered on 4 rotors with 12 N in total, now assembled with 8 rotors
  ThrustTransition transition;
  transition.start(Eigen::Vector4d(3.1, 2.9, 2.9, 3.1));
  const Eigen::VectorXd assembled = (Eigen::VectorXd(8) << 4, 3, 3, 4, 4, 3, 3, 4).finished();  // S = 28 N
  // WHEN the first assembled command arrives (k = 0)
  const ThrustVector first = transition.apply(assembled);
  // THEN the total is still the frozen 12 N and the shape is the assembled one
  EXPECT_NEAR(first.sum(), 12.0, 1e-12);
  EXPECT_TRUE(first.normalized().isApprox(assembled.normalized(), 1e-12));
  EXPECT_EQ(transition.cycles_since_start(), 1);
}

TEST(ThrustTransition, TotalFollowsTheBlendCycleByCycle) {
  ThrustTransition transition;
  transition.start(10.0);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector4d command = Eigen::Vector4d(1.0, 2.0, 3.0, 4.0) * (1.0 + 0.01 * k);  // S_assem varies
    const double s_assem = command.sum();
    const double w = ThrustTransition::weight(k, 0.9);
    const ThrustVector out = transition.apply(command);
    EXPECT_NEAR(out.sum(), w * s_assem + (1.0 - w) * 10.0, 1e-12) << k;  // equation:trans_sum
  }
  EXPECT_GT(transition.current_weight(), 0.99);
}

TEST(ThrustTransition, DisabledOrNotStartedPassesThrough) {
  ThrustTransitionOptions off;
  off.enabled = false;
  ThrustTransition disabled(off);
  disabled.start(1.0);
  const Eigen::Vector4d command(1.0, 2.0, 3.0, 4.0);
  EXPECT_TRUE(disabled.apply(command).isApprox(command));
  EXPECT_FALSE(disabled.active());
  ThrustTransition idle;
  EXPECT_TRUE(idle.apply(command).isApprox(command));
  ThrustTransition stopped;
  stopped.start(100.0);
  stopped.stop();
  EXPECT_TRUE(stopped.apply(command).isApprox(command));
  ThrustTransition zero;
  zero.start(5.0);
  EXPECT_TRUE(zero.apply(Eigen::Vector4d::Zero()).isZero());  // nothing to scale
}

TEST(ThrustTransition, WorksFromEightRotorsDownToFour) {
  // Disassembly: the frozen total is the assembled one for the same rotors (here one unit's four).
  ThrustTransition transition;
  transition.start(Eigen::Vector4d(3.0, 3.0, 3.0, 3.0));
  const ThrustVector out = transition.apply(Eigen::Vector4d(2.0, 2.5, 2.5, 2.0));
  EXPECT_NEAR(out.sum(), 12.0, 1e-12);
}

TEST(ThrustTransition, RejectsBadSettings) {
  ThrustTransitionOptions bad;
  bad.rate_per_cycle = 0.0;
  EXPECT_THROW(ThrustTransition{bad}, std::invalid_argument);
  ThrustTransition transition;
  EXPECT_THROW(transition.start(-1.0), std::invalid_argument);
  EXPECT_THROW(transition.apply(Eigen::VectorXd::Ones(kMaxRotors + 1)), std::invalid_argument);
}

RC_GTEST_PROP(ThrustTransition, SumOfTheScaledThrustsIsTheBlendedTotal, ()) {
  const auto rate = *rc::gen::inRange(1, 100) / 10.0;
  ThrustTransitionOptions options;
  options.rate_per_cycle = rate;
  ThrustTransition transition(options);
  const double frozen = *rc::gen::inRange(0, 4000) / 100.0;
  transition.start(frozen);
  const int rotors = *rc::gen::element(4, 8);
  const int cycles = *rc::gen::inRange(1, 300);
  for (int k = 0; k < cycles; ++k) {
    Eigen::VectorXd command(rotors);
    for (int i = 0; i < rotors; ++i) command[i] = *rc::gen::inRange(1, 700) / 100.0;
    const double expected = transition.blended_total(command.sum());
    const ThrustVector out = transition.apply(command);
    RC_ASSERT(std::abs(out.sum() - expected) <= 1e-12 * (1.0 + expected));
    RC_ASSERT(expected >= std::min(frozen, command.sum()) - 1e-12);
    RC_ASSERT(expected <= std::max(frozen, command.sum()) + 1e-12);
  }
}

TEST(Saturation, ClipsIntoTheRangeAndReportsTheCut) {
  // The transition scales a command whose total the frozen S_unit exceeds: saturate afterwards.
  ThrustTransition transition;
  transition.start(40.0);
  ThrustVector out = transition.apply(Eigen::Vector4d(1.0, 2.0, 3.0, 4.0));  // ×4 → 4, 8, 12, 16 N
  const SaturationReport report = saturate(out, 7.0);
  EXPECT_TRUE(out.isApprox(Eigen::Vector4d(4.0, 7.0, 7.0, 7.0)));
  EXPECT_EQ(report.clipped_rotors, 3);
  EXPECT_DOUBLE_EQ(report.max_clip_n, 9.0);
  EXPECT_DOUBLE_EQ(report.total_clip_n, 1.0 + 5.0 + 9.0);
  Eigen::Vector2d negative(-0.5, 1.0);
  EXPECT_EQ(saturate(negative, 7.0).clipped_rotors, 1);
  EXPECT_EQ(negative[0], 0.0);
  EXPECT_THROW(saturate(negative, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace trady
