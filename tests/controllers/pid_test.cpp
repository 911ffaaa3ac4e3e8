// VectorPid: closed-form outputs, limits, integral export/import, reset, input errors.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "trady/controllers/pid.hpp"

namespace trady {
namespace {

TEST(VectorPid, FirstCycleIsProportionalPlusOneIntegralStepPlusDerivative) {
  // GIVEN kp = 2, ki = 3, kd = 0.5 at T = 0.1 s
  VectorPid pid(PidGains::uniform(2, 2.0, 3.0, 0.5), 0.1);
  // WHEN e = (1, −2), ė = (4, 0)
  const PidVector u = pid.update(Eigen::Vector2d(1.0, -2.0), Eigen::Vector2d(4.0, 0.0));
  // THEN u = kp e + ki e T + kd ė
  EXPECT_NEAR(u[0], 2.0 + 0.3 + 2.0, 1e-15);
  EXPECT_NEAR(u[1], -4.0 - 0.6, 1e-15);
  EXPECT_NEAR(pid.integral_term()[0], 0.3, 1e-15);
}

TEST(VectorPid, ConstantErrorIntegratesLinearly) {
  VectorPid pid(PidGains::uniform(1, 0.0, 2.0, 0.0), 0.025);
  for (int k = 0; k < 40; ++k) pid.update(Eigen::VectorXd::Constant(1, 1.5), Eigen::VectorXd::Zero(1));
  EXPECT_NEAR(pid.integral_term()[0], 2.0 * 1.5 * 40 * 0.025, 1e-12);  // ki e t
}

TEST(VectorPid, BackwardDifferenceDerivative) {
  VectorPid pid(PidGains::uniform(1, 0.0, 0.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(pid.update(Eigen::VectorXd::Constant(1, 1.0))[0], 0.0);  // no previous error yet
  EXPECT_DOUBLE_EQ(pid.update(Eigen::VectorXd::Constant(1, 2.0))[0], 2.0);  // (2 − 1) / 0.5
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.update(Eigen::VectorXd::Constant(1, 5.0))[0], 0.0);
}

TEST(VectorPid, IntegralLimitBoundsTheTerm) {
  PidGains gains = PidGains::uniform(1, 0.0, 10.0, 0.0);
  gains.integral_limit = Eigen::VectorXd::Constant(1, 1.0);
  VectorPid pid(gains, 0.1);
  for (int k = 0; k < 100; ++k) pid.update(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
  EXPECT_DOUBLE_EQ(pid.integral_term()[0], 1.0);
  pid.set_integral_term(Eigen::VectorXd::Constant(1, -7.0));
  EXPECT_DOUBLE_EQ(pid.integral_term()[0], -1.0);
}

TEST(VectorPid, SaturatedOutputStopsWindUp) {
  // GIVEN an output limit of 1 and a large proportional part
  PidGains gains = PidGains::uniform(1, 5.0, 1.0, 0.0);
  gains.output_limit = Eigen::VectorXd::Constant(1, 1.0);
  VectorPid pid(gains, 0.1);
  // WHEN the error keeps the output saturated
  for (int k = 0; k < 50; ++k) EXPECT_DOUBLE_EQ(pid.update(Eigen::VectorXd::Constant(1, 1.0))[0], 1.0);
  // THEN the integral has not grown, and unwinds immediately when the error reverses
  EXPECT_DOUBLE_EQ(pid.integral_term()[0], 0.0);
  EXPECT_LT(pid.update(Eigen::VectorXd::Constant(1, -0.1))[0], 0.0);
}

TEST(VectorPid, IntegralTermCarriesOverBetweenControllersWithDifferentGains) {
  // The term Ki∫e is what holds a steady bias (gravity); it transfers unchanged across gains.
  VectorPid before(PidGains::uniform(3, 1.0, 2.0, 0.1), 0.025);
  for (int k = 0; k < 20; ++k) before.update(Eigen::Vector3d(0.1, -0.2, 0.9), Eigen::Vector3d::Zero());
  VectorPid after(PidGains::uniform(3, 4.0, 0.5, 2.0), 0.025);
  after.set_integral_term(before.integral_term());
  const PidVector at_rest = after.update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_TRUE(at_rest.isApprox(before.integral_term(), 1e-15));
}

TEST(VectorPid, RejectsBadConfigurationWithAMessage) {
  PidGains mismatched = PidGains::uniform(3, 1, 1, 1);
  mismatched.kd = Eigen::VectorXd::Ones(2);
  EXPECT_THROW(VectorPid(mismatched, 0.1), std::invalid_argument);
  try {
    VectorPid(PidGains::uniform(2, -1.0, 0.0, 0.0), 0.1);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kp[0]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(VectorPid(PidGains::uniform(2, 1, 1, 1), 0.0), std::invalid_argument);
  PidGains bad_limit = PidGains::uniform(2, 1, 1, 1);
  bad_limit.output_limit = Eigen::Vector2d(1.0, 0.0);
  EXPECT_THROW(VectorPid(bad_limit, 0.1), std::invalid_argument);
  VectorPid pid(PidGains::uniform(2, 1, 1, 1), 0.1);
  EXPECT_THROW(pid.update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), std::invalid_argument);
}

RC_GTEST_PROP(VectorPid, OutputNeverExceedsItsLimit, ()) {
  PidGains gains = PidGains::uniform(2, *rc::gen::inRange(0, 100), *rc::gen::inRange(0, 100), *rc::gen::inRange(0, 10));
  gains.output_limit = Eigen::Vector2d(1.0, 2.5);
  VectorPid pid(gains, 0.025);
  const auto errors = *rc::gen::container<std::vector<int>>(rc::gen::inRange(-1000, 1000));
  for (int e : errors) {
    const PidVector u = pid.update(Eigen::Vector2d(e / 100.0, -e / 50.0));
    RC_ASSERT(std::abs(u[0]) <= 1.0);
    RC_ASSERT(std::abs(u[1]) <= 2.5);
  }
}

}  // namespace
}  // namespace trady
