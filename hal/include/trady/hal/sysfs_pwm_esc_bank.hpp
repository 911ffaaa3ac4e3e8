#pragma once
// ESCs driven directly by the board's PWM outputs through Linux sysfs PWM
// (<root>/pwmchipC/export, <root>/pwmchipC/pwmN/{period,duty_cycle,enable}, in nanoseconds).
//
// Thrust per rotor [N] → duty of the calibrated ThrustCurve with voltage compensation (V_ref/V)² →
// pulse [µs] (the curve's duty is a percentage of the makers' 2000 µs, the makers' ESC output code) →
// duty_cycle [ns] of a PWM period of `period_us` (default 2000 µs, the makers' 500 Hz; standard ESC
// PWM runs at 50–490 Hz with 1000–2000 µs pulses, the protocols' published descriptions). The root is configuration,
// so tests run against a fake tree in a temporary directory.

#include <string>
#include <vector>

#include "trady/hal/esc_bank.hpp"
#include "trady/hal/protocols/pwm.hpp"
#include "trady/hal/protocols/thrust_curve.hpp"

namespace trady::hal {

struct SysfsPwmEscBankConfig {
  std::string root = "/sys/class/pwm";
  int chip = 0;                              ///< the C of pwmchipC
  std::vector<int> channels;                 ///< the N of pwmN, one per rotor (1 or more, distinct, ≥ 0)
  double period_us = 2000.0;                 ///< PWM period [µs] (2000 = 500 Hz); longer than max_pulse_us
  ThrustCurve curve;                         ///< the calibrated thrust fit (default: the makers' 5-inch fit)
  double voltage_v = 15.0;                   ///< battery voltage for the compensation [V], > 0
  double duty_period_us = kEscDutyPeriodUs;  ///< period the curve's duty refers to [µs]
  double stop_us = 1000.0;                   ///< pulse of a stopped motor [µs]
  double idle_thrust_n = 0.0;                ///< write_idle() sends the pulse of this thrust (0: min duty)
  double min_pulse_us = 1000.0;              ///< every pulse is clamped to [min_pulse_us, max_pulse_us]
  /// The makers' highest duty, 0.975 of 2000 µs; a pulse as long as the period would leave no edge.
  double max_pulse_us = 1950.0;
  double export_timeout_s = 1.0;  ///< wait for pwmN to appear after an export [s]
};

class SysfsPwmEscBank final : public EscBank {
 public:
  /// @throws std::invalid_argument for no channels, a negative or repeated channel, a negative chip,
  /// an invalid curve, pulse limits outside 0 < min ≤ stop ≤ max < period, or a voltage, period or
  /// timeout that is not positive.
  SysfsPwmEscBank(std::string name, SysfsPwmEscBankConfig config);

  /// Exports the channels that are missing (writes N to pwmchipC/export, waits for pwmchipC/pwmN),
  /// then per channel: duty_cycle 0, period, duty_cycle of the stop pulse, enable 1.
  /// kDisconnected when the chip is not there, kTimeout when a channel does not appear, kOutOfRange
  /// when the driver refuses a value (EINVAL), kError otherwise (see last_error()).
  HalStatus on_configure() noexcept override;
  /// Every channel to the stop pulse (still enabled: the ESCs keep seeing "stopped").
  HalStatus on_deactivate() noexcept override;

  [[nodiscard]] int rotor_count() const noexcept override { return static_cast<int>(config_.channels.size()); }
  /// kOutOfRange (nothing written) for a size other than rotor_count() or a thrust that is not
  /// finite; kNotActive before on_configure(); the sysfs error of the first write that failed.
  HalStatus write_thrusts(std::span<const double> thrust_n) noexcept override;
  HalStatus write_idle() noexcept override;
  HalStatus write_stop() noexcept override;
  [[nodiscard]] bool range_configured() const noexcept override { return true; }

  void set_battery_voltage(double voltage_v) noexcept;
  /// The pulse [µs] for a thrust [N] at the current voltage, clamped to the pulse limits.
  [[nodiscard]] double pulse_for_thrust(double thrust_n) const noexcept;
  /// The duty_cycle values [ns] last written, per channel.
  [[nodiscard]] const std::vector<long long>& last_duty_cycle_ns() const noexcept { return last_duty_ns_; }
  [[nodiscard]] const SysfsPwmEscBankConfig& config() const noexcept { return config_; }

 private:
  /// Writes `value` to the file at `path` (opened with O_TRUNC, as `echo value > path` does).
  HalStatus write_value(const std::string& path, long long value) noexcept;
  HalStatus configure_channels();
  HalStatus write_pulses(const std::vector<double>& pulses_us) noexcept;
  HalStatus write_all(double pulse_us) noexcept;

  SysfsPwmEscBankConfig config_;
  double voltage_v_;
  bool configured_ = false;
  std::vector<std::string> duty_paths_;  // <root>/pwmchipC/pwmN/duty_cycle, built in on_configure
  std::vector<long long> last_duty_ns_;
  std::vector<double> pulses_us_;  // scratch of write_thrusts, sized once
};

}  // namespace trady::hal
