#pragma once
// The ESC's calibrated thrust curve with battery-voltage compensation: from a thrust to a duty and a
// pulse, and back. Pure functions; inputs are clamped, nothing throws.
//
// Facts (the makers' public ESC output code): thrust [N] = a x² + b x + c with x the duty in
// percent of a 2000 µs period, fitted at a reference voltage V_ref; at battery voltage V the thrust scales
// by (V/V_ref)², so the duty for thrust T at V is the fit inverted at T·(V_ref/V)². Their 5-inch fit at
// 15 V: a = 0.0009115, b = 0.11319, c = −9.3265, giving 0.75 N at 1200 µs (60 %) and 10.4 N at
// 1950 µs (97.5 %), the duty limits they command.

#include <string>

#include "trady/hal/protocols/pwm.hpp"

namespace trady::hal {

/// A quadratic thrust fit in duty percent, with the voltage it was measured at and the duty limits.
struct ThrustCurve {
  double a = 0.0009115;  ///< [N/%²]
  double b = 0.11319;    ///< [N/%]
  double c = -9.3265;    ///< [N]
  double reference_voltage_v = 15.0;
  double min_duty_percent = kEscDutyMinPercent;
  double max_duty_percent = kEscDutyMaxPercent;
};

/// "" when the curve is usable, otherwise what is wrong with it: coefficients and limits finite,
/// 0 ≤ min < max ≤ 100 %, a positive reference voltage, and thrust strictly increasing over
/// [min, max] duty.
std::string validate_thrust_curve(const ThrustCurve& curve);

/// Thrust [N] at `duty_percent` (clamped to the curve's limits) and battery voltage `voltage_v`:
/// fit(duty)·(V/V_ref)². 0 for a voltage that is not positive or not finite, or a NaN duty.
double thrust_n(const ThrustCurve& curve, double duty_percent, double voltage_v);

/// The duty [%] that gives `thrust_n` at `voltage_v`, clamped to [min, max] duty: a thrust below the
/// curve's thrust at min duty gives min duty, one above its thrust at max duty gives max duty. Min duty
/// also for a NaN thrust or a voltage that is not positive or not finite. Assumes a valid curve.
double duty_percent_for_thrust(const ThrustCurve& curve, double thrust_n, double voltage_v);

/// duty_percent_for_thrust as a pulse [µs] of `period_us` (default the makers' 2000 µs).
double pulse_us_for_thrust(const ThrustCurve& curve, double thrust_n, double voltage_v,
                           double period_us = kEscDutyPeriodUs);

}  // namespace trady::hal
