// PWM pulse conversions: the documented pulse ranges, the makers' duty convention, sysfs nanoseconds.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "rc_uniform.hpp"
#include "trady/hal/protocols/pwm.hpp"

namespace trady::hal {
namespace {

using test::uniform_in;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(PwmPulse, StandardAndOneShot125Ranges) {
  // standard PWM 1000–2000 µs, OneShot125 125–250 µs.
  EXPECT_DOUBLE_EQ(pwm_pulse_us(0.0, PwmProtocol::kStandard), 1000.0);
  EXPECT_DOUBLE_EQ(pwm_pulse_us(0.5, PwmProtocol::kStandard), 1500.0);
  EXPECT_DOUBLE_EQ(pwm_pulse_us(1.0, PwmProtocol::kStandard), 2000.0);
  EXPECT_DOUBLE_EQ(pwm_pulse_us(0.0, PwmProtocol::kOneShot125), 125.0);
  EXPECT_DOUBLE_EQ(pwm_pulse_us(0.5, PwmProtocol::kOneShot125), 187.5);
  EXPECT_DOUBLE_EQ(pwm_pulse_us(1.0, PwmProtocol::kOneShot125), 250.0);
  EXPECT_DOUBLE_EQ(pwm_pulse_range(PwmProtocol::kOneShot125).max_us, 250.0);
  EXPECT_DOUBLE_EQ(kStandardPwmMinRateHz, 50.0);
  EXPECT_DOUBLE_EQ(kStandardPwmMaxRateHz, 490.0);
}

TEST(PwmPulse, InputsAreClamped) {
  EXPECT_DOUBLE_EQ(pwm_pulse_us(-1.0, PwmProtocol::kStandard), 1000.0);
  EXPECT_DOUBLE_EQ(pwm_pulse_us(3.0, PwmProtocol::kStandard), 2000.0);
  EXPECT_DOUBLE_EQ(pwm_pulse_us(kNaN, PwmProtocol::kStandard), 1000.0);
  EXPECT_DOUBLE_EQ(pwm_fraction(900.0, PwmProtocol::kStandard), 0.0);
  EXPECT_DOUBLE_EQ(pwm_fraction(2100.0, PwmProtocol::kStandard), 1.0);
  EXPECT_DOUBLE_EQ(pwm_fraction(kNaN, PwmProtocol::kOneShot125), 0.0);
  EXPECT_DOUBLE_EQ(pwm_fraction(156.25, PwmProtocol::kOneShot125), 0.25);
}

TEST(EscDuty, MakersConventionOfA2000UsPeriod) {
  // the makers' ESC output code: duty 0.6 = 1200 µs, 0.975 = 1950 µs of a 2000 µs period.
  EXPECT_DOUBLE_EQ(duty_percent_from_pulse_us(1200.0), 60.0);
  EXPECT_DOUBLE_EQ(duty_percent_from_pulse_us(1950.0), 97.5);
  EXPECT_DOUBLE_EQ(pulse_us_from_duty_percent(kEscDutyMinPercent), 1200.0);
  EXPECT_DOUBLE_EQ(pulse_us_from_duty_percent(kEscDutyMaxPercent), 1950.0);
  EXPECT_DOUBLE_EQ(duty_percent_from_pulse_us(1500.0, 2500.0), 60.0);
  EXPECT_DOUBLE_EQ(duty_percent_from_pulse_us(2500.0), 100.0);
  EXPECT_DOUBLE_EQ(duty_percent_from_pulse_us(-5.0), 0.0);
  EXPECT_DOUBLE_EQ(duty_percent_from_pulse_us(1500.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(pulse_us_from_duty_percent(150.0), 2000.0);
  EXPECT_DOUBLE_EQ(pulse_us_from_duty_percent(50.0, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(pulse_us_from_duty_percent(kNaN), 0.0);
}

TEST(SysfsPwm, NanosecondsForDutyAndPeriod) {
  EXPECT_EQ(pwm_duty_cycle_ns(1500.0), 1'500'000);
  EXPECT_EQ(pwm_duty_cycle_ns(1200.0004), 1'200'000);
  EXPECT_EQ(pwm_duty_cycle_ns(187.5), 187'500);
  EXPECT_EQ(pwm_duty_cycle_ns(-1.0), 0);
  EXPECT_EQ(pwm_duty_cycle_ns(kNaN), 0);
  EXPECT_EQ(pwm_period_ns(50.0), 20'000'000);
  EXPECT_EQ(pwm_period_ns(490.0), 2'040'816);  // 1e9 / 490 = 2040816.3
  EXPECT_EQ(pwm_period_ns(500.0), 2'000'000);  // the makers' 2000 µs period
  EXPECT_EQ(pwm_period_ns(0.0), 0);
  EXPECT_EQ(pwm_period_ns(-50.0), 0);
  EXPECT_EQ(pwm_period_ns(1e-300), 1'000'000'000'000'000'000);
}

RC_GTEST_PROP(PwmProperties, FractionAndPulseAreInverse, (bool oneshot)) {
  const PwmProtocol protocol = oneshot ? PwmProtocol::kOneShot125 : PwmProtocol::kStandard;
  const double fraction = *rc::gen::map(uniform_in(0, 1'000'001), [](int n) { return n / 1e6; });
  const double pulse = pwm_pulse_us(fraction, protocol);
  const PwmPulseRange range = pwm_pulse_range(protocol);
  RC_ASSERT(pulse >= range.min_us);
  RC_ASSERT(pulse <= range.max_us);
  RC_ASSERT(std::abs(pwm_fraction(pulse, protocol) - fraction) < 1e-12);
}

RC_GTEST_PROP(PwmProperties, DutyAndPulseAreInverse, ()) {
  const double pulse = *rc::gen::map(uniform_in(0, 2'000'001), [](int n) { return n / 1e3; });
  RC_ASSERT(std::abs(pulse_us_from_duty_percent(duty_percent_from_pulse_us(pulse)) - pulse) < 1e-9);
}

}  // namespace
}  // namespace trady::hal
