// Motor lag, saturation and efficiency.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "trady/dynamics/motor_model.hpp"

namespace trady {
namespace {

using testing::in_range;

TEST(MotorModel, SaturatesToZeroAndMaximum) {
  const MotorParameters p;
  Eigen::VectorXd command(4);
  command << -1.0, 3.0, 7.5, std::nan("");
  Eigen::VectorXd saturated(4);
  saturate_thrust(p, command, saturated);
  EXPECT_EQ(saturated, Eigen::Vector4d(0.0, 3.0, 7.0, 0.0));
}

// GIVEN a constant command from λ0 THEN λ(t) = s + (λ0 − s) e^{−t/τ}, at any step size.
RC_GTEST_PROP(MotorModel, ExactStepFollowsTheFirstOrderResponse, ()) {
  MotorParameters p;
  p.time_constant_s = in_range(0.005, 0.2);
  const double command = in_range(-2.0, 10.0);
  const double target = std::clamp(command, 0.0, p.max_thrust_n);
  Eigen::VectorXd thrust = Eigen::VectorXd::Constant(1, in_range(0.0, 7.0));
  const double start = thrust[0];
  const double dt = in_range(0.0, 0.05);
  const int steps = *rc::gen::inRange(1, 50);
  for (int k = 0; k < steps; ++k) step_motors(p, dt, Eigen::VectorXd::Constant(1, command), thrust);
  const double expected = target + (start - target) * std::exp(-steps * dt / p.time_constant_s);
  RC_ASSERT(std::abs(thrust[0] - expected) < 1e-12);
}

TEST(MotorModel, DerivativeAgreesWithTheExactStep) {
  MotorParameters p;
  Eigen::VectorXd thrust = Eigen::Vector2d(1.0, 6.0);
  Eigen::VectorXd command = Eigen::Vector2d(5.0, 9.0);  // the second saturates at 7 N
  Eigen::VectorXd rate(2);
  motor_thrust_derivative(p, thrust, command, rate);
  EXPECT_TRUE(rate.isApprox(Eigen::Vector2d(4.0 / 0.05, 1.0 / 0.05)));
  // Integrating the derivative with small Euler steps approaches the exact step.
  Eigen::VectorXd euler = thrust;
  for (int k = 0; k < 10000; ++k) {
    motor_thrust_derivative(p, euler, command, rate);
    euler += 1e-6 * rate;
  }
  Eigen::VectorXd exact = thrust;
  step_motors(p, 0.01, command, exact);
  EXPECT_LT((euler - exact).norm(), 1e-4);
}

TEST(MotorModel, ZeroTimeConstantFollowsTheCommandAtOnce) {
  MotorParameters p;
  p.time_constant_s = 0.0;
  Eigen::VectorXd thrust = Eigen::Vector2d(1.0, 1.0);
  step_motors(p, 0.025, Eigen::Vector2d(3.0, 8.0), thrust);
  EXPECT_EQ(thrust, Eigen::Vector2d(3.0, 7.0));
  Eigen::VectorXd rate(2);
  EXPECT_THROW(motor_thrust_derivative(p, thrust, thrust, rate), std::invalid_argument);
}

TEST(MotorModel, EfficiencyScalesDeliveredThrust) {
  MotorParameters p;
  Eigen::VectorXd delivered(3);
  delivered_thrust(p, Eigen::Vector3d(1.0, 2.0, 3.0), delivered);
  EXPECT_EQ(delivered, Eigen::Vector3d(1.0, 2.0, 3.0));
  p.efficiency = Eigen::Vector3d(1.0, 0.9, 0.5);
  validate(p);
  delivered_thrust(p, Eigen::Vector3d(1.0, 2.0, 3.0), delivered);
  EXPECT_TRUE(delivered.isApprox(Eigen::Vector3d(1.0, 1.8, 1.5)));
  EXPECT_THROW(delivered_thrust(p, Eigen::Vector2d(1.0, 2.0), delivered.head(2)), std::invalid_argument);
}

TEST(MotorModel, RejectsBadParameters) {
  MotorParameters p;
  p.time_constant_s = -0.01;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = MotorParameters{};
  p.efficiency = Eigen::Vector2d(1.0, 0.0);
  try {
    validate(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rotor 2"), std::string::npos) << e.what();
  }
  Eigen::VectorXd thrust = Eigen::VectorXd::Zero(1);
  EXPECT_THROW(step_motors(MotorParameters{}, -1.0, thrust, thrust), std::invalid_argument);
}

}  // namespace
}  // namespace trady
