// Thrust curve with voltage compensation: the makers' 5-inch fit, the inversion against a second
// method (bisection), clamping, and validation messages.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "rc_uniform.hpp"
#include "trady/hal/protocols/thrust_curve.hpp"

namespace trady::hal {
namespace {

using test::uniform_in;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The duty where thrust_n reaches `target` at `voltage_v`, by bisection: a second method for the
// closed-form inverse.
double bisect_duty(const ThrustCurve& curve, double target, double voltage_v) {
  double low = curve.min_duty_percent;
  double high = curve.max_duty_percent;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (low + high);
    (thrust_n(curve, mid, voltage_v) < target ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

double uniform(double low, double high) {
  return *rc::gen::map(uniform_in(0, 1'000'001), [=](int n) { return low + (high - low) * n / 1e6; });
}

TEST(ThrustCurve, FiveInchFitAt15VoltsGivesTheDocumentedThrusts) {
  // the makers' ESC output code: 0.75 N at 1200 µs (60 %), 10.4 N at 1950 µs (97.5 %), at 15 V.
  const ThrustCurve curve;
  EXPECT_TRUE(validate_thrust_curve(curve).empty());
  // Closed form: 0.0009115·60² + 0.11319·60 − 9.3265 = 0.7463; at 97.5: 10.374471875.
  EXPECT_NEAR(thrust_n(curve, 60.0, 15.0), 0.7463, 1e-12);
  EXPECT_NEAR(thrust_n(curve, 97.5, 15.0), 10.374471875, 1e-12);
  EXPECT_NEAR(thrust_n(curve, 60.0, 15.0), 0.75, 0.005);  // as rounded in the makers' figures
  EXPECT_NEAR(thrust_n(curve, 97.5, 15.0), 10.4, 0.05);
  EXPECT_NEAR(pulse_us_for_thrust(curve, 0.7463, 15.0), 1200.0, 1e-9);
  EXPECT_NEAR(pulse_us_for_thrust(curve, 10.374471875, 15.0), 1950.0, 1e-9);
}

TEST(ThrustCurve, ThrustScalesWithTheSquareOfTheVoltage) {
  const ThrustCurve curve;
  EXPECT_NEAR(thrust_n(curve, 80.0, 12.0), thrust_n(curve, 80.0, 15.0) * 0.64, 1e-12);
  // The duty for T at 12 V is the fit inverted at T·(15/12)².
  EXPECT_NEAR(duty_percent_for_thrust(curve, 4.0, 12.0), duty_percent_for_thrust(curve, 4.0 * 1.5625, 15.0), 1e-12);
  // A lower battery needs a higher duty for the same thrust.
  EXPECT_GT(duty_percent_for_thrust(curve, 4.0, 14.0), duty_percent_for_thrust(curve, 4.0, 16.0));
}

TEST(ThrustCurve, DutyIsClampedToTheLimits) {
  const ThrustCurve curve;
  EXPECT_DOUBLE_EQ(duty_percent_for_thrust(curve, 0.0, 15.0), 60.0);  // below the curve at min duty
  EXPECT_DOUBLE_EQ(duty_percent_for_thrust(curve, -3.0, 15.0), 60.0);
  EXPECT_DOUBLE_EQ(duty_percent_for_thrust(curve, 50.0, 15.0), 97.5);  // above the curve at max duty
  EXPECT_DOUBLE_EQ(duty_percent_for_thrust(curve, kNaN, 15.0), 60.0);
  EXPECT_DOUBLE_EQ(duty_percent_for_thrust(curve, 5.0, 0.0), 60.0);
  EXPECT_DOUBLE_EQ(duty_percent_for_thrust(curve, 5.0, kNaN), 60.0);
  EXPECT_DOUBLE_EQ(thrust_n(curve, 10.0, 15.0), thrust_n(curve, 60.0, 15.0));
  EXPECT_DOUBLE_EQ(thrust_n(curve, 120.0, 15.0), thrust_n(curve, 97.5, 15.0));
  EXPECT_DOUBLE_EQ(thrust_n(curve, 80.0, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(thrust_n(curve, kNaN, 15.0), 0.0);
}

TEST(ThrustCurve, ValidationSaysWhatIsWrong) {
  ThrustCurve no_voltage;
  no_voltage.reference_voltage_v = 0.0;
  EXPECT_NE(validate_thrust_curve(no_voltage).find("reference_voltage_v"), std::string::npos);
  ThrustCurve decreasing;
  decreasing.a = -0.01;
  decreasing.b = 0.5;  // slope 2·(−0.01)·97.5 + 0.5 < 0 at max duty
  EXPECT_NE(validate_thrust_curve(decreasing).find("increase"), std::string::npos);
  ThrustCurve flat;
  flat.a = 0.0;
  flat.b = 0.0;
  EXPECT_NE(validate_thrust_curve(flat).find("increase"), std::string::npos);
  ThrustCurve limits;
  limits.min_duty_percent = 97.5;
  limits.max_duty_percent = 60.0;
  EXPECT_NE(validate_thrust_curve(limits).find("min_duty_percent"), std::string::npos);
  ThrustCurve not_a_number;
  not_a_number.b = kNaN;
  EXPECT_NE(validate_thrust_curve(not_a_number).find("finite"), std::string::npos);
}

RC_GTEST_PROP(ThrustCurveProperties, DutyForThrustInvertsThrustN, ()) {
  const ThrustCurve curve;
  const double duty = uniform(curve.min_duty_percent, curve.max_duty_percent);
  const double voltage = uniform(10.0, 17.0);
  const double thrust = thrust_n(curve, duty, voltage);
  RC_ASSERT(std::abs(duty_percent_for_thrust(curve, thrust, voltage) - duty) < 1e-9);
}

RC_GTEST_PROP(ThrustCurveProperties, ClosedFormAgreesWithBisectionForOtherValidCurves, ()) {
  // Curves with b ≤ 0 (the other branch of the closed form) and linear ones, as long as they are valid.
  ThrustCurve curve;
  curve.a = uniform(0.0, 0.01);
  curve.b = uniform(0.0, 1.0) - 2.0 * curve.a * curve.min_duty_percent;  // slope at min duty in [0, 1] N/%
  curve.c = uniform(-20.0, 5.0);
  curve.reference_voltage_v = uniform(7.0, 25.0);
  RC_PRE(validate_thrust_curve(curve).empty());
  const double voltage = uniform(0.8, 1.2) * curve.reference_voltage_v;
  const double low = thrust_n(curve, curve.min_duty_percent, voltage);
  const double high = thrust_n(curve, curve.max_duty_percent, voltage);
  const double target = low + uniform(0.0, 1.0) * (high - low);
  const double duty = duty_percent_for_thrust(curve, target, voltage);
  RC_ASSERT(std::abs(thrust_n(curve, duty, voltage) - target) < 1e-9 * (1.0 + std::abs(target)));
  RC_ASSERT(std::abs(duty - bisect_duty(curve, target, voltage)) < 1e-6);
  RC_ASSERT(duty >= curve.min_duty_percent);
  RC_ASSERT(duty <= curve.max_duty_percent);
}

}  // namespace
}  // namespace trady::hal
