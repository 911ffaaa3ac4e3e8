#pragma once
// Pulse widths of analogue ESC/servo protocols and the conversions the ESC output needs: fraction ↔
// pulse, the makers' duty-of-a-2000 µs-period convention, and Linux sysfs PWM nanoseconds.
// Pure functions; every input is clamped, none throws.
//
// Facts (the protocols' published descriptions and the makers' ESC output code): standard servo/ESC PWM is a 1000–2000
// µs pulse repeated at 50–490 Hz; OneShot125 is a 125–250 µs pulse. The robot's makers command their ESCs as a duty
// fraction of a 2000 µs period, 0.6 (1200 µs) to 0.975 (1950 µs). Linux's sysfs PWM interface
// (/sys/class/pwm/pwmchipN/pwmM/period and duty_cycle) takes nanoseconds.

namespace trady::hal {

enum class PwmProtocol {
  kStandard,    ///< 1000–2000 µs at 50–490 Hz
  kOneShot125,  ///< 125–250 µs
};

inline constexpr double kStandardPwmMinRateHz = 50.0;
inline constexpr double kStandardPwmMaxRateHz = 490.0;

inline constexpr double kEscDutyPeriodUs = 2000.0;  ///< the makers' duty reference period [µs]
inline constexpr double kEscDutyMinPercent = 60.0;  ///< lowest duty the makers command (1200 µs)
inline constexpr double kEscDutyMaxPercent = 97.5;  ///< highest duty the makers command (1950 µs)

/// Shortest and longest pulse of a protocol [µs].
struct PwmPulseRange {
  double min_us = 0.0;
  double max_us = 0.0;
};

/// 1000–2000 µs for kStandard, 125–250 µs for kOneShot125.
PwmPulseRange pwm_pulse_range(PwmProtocol protocol);

/// The pulse for a fraction of full scale: 0 → shortest, 1 → longest pulse, linear; the fraction is
/// clamped to [0, 1] and NaN counts as 0.
double pwm_pulse_us(double fraction, PwmProtocol protocol);

/// The inverse of pwm_pulse_us: the fraction of full scale of a pulse, clamped to [0, 1]; NaN gives 0.
double pwm_fraction(double pulse_us, PwmProtocol protocol);

/// A pulse as a duty in percent of `period_us` (default the makers' 2000 µs): 1200 µs → 60 %.
/// Clamped to [0, 100] %; 0 for NaN or a period that is not positive.
double duty_percent_from_pulse_us(double pulse_us, double period_us = kEscDutyPeriodUs);

/// The inverse: a duty in percent of `period_us` as a pulse [µs]; the duty is clamped to [0, 100] %;
/// 0 for NaN or a period that is not positive.
double pulse_us_from_duty_percent(double duty_percent, double period_us = kEscDutyPeriodUs);

/// A pulse width as Linux sysfs PWM "duty_cycle" [ns], rounded (at most 10¹⁸);
/// 0 for negative or NaN pulses.
long long pwm_duty_cycle_ns(double pulse_us);

/// The sysfs PWM "period" [ns] of a repetition rate [Hz], rounded (at most
/// 10¹⁸); 0 for a rate that is not positive or not finite.
long long pwm_period_ns(double rate_hz);

}  // namespace trady::hal
