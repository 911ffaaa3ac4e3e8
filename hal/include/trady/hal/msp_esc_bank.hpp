#pragma once
// An ESC bank behind a Betaflight-style flight controller, commanded over MSP (the protocol's published description
// and "ESC output").
//
// Thrust per rotor [N] → duty of the calibrated ThrustCurve with voltage compensation, (V_ref/V)² →
// pulse [µs] of the makers' 2000 µs period, clamped to 1000–2000 and rounded → MSP_SET_MOTOR (214,
// u16 LE values, up to 8 motors), as a v1 ('$' 'M') or v2 ('$' 'X') frame. The flight controller
// answers every request with a frame of the same command: direction '>' acknowledges it, '!' refuses
// it. A missing or garbled acknowledgement is counted and the frame sent again, up to `retries` more
// times. Betaflight applies MSP_SET_MOTOR only while it is disarmed (its motor-test path): the
// flight controller is a motor driver here, the robot's own executor does the arming.

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "trady/hal/esc_bank.hpp"
#include "trady/hal/protocols/msp.hpp"
#include "trady/hal/protocols/thrust_curve.hpp"
#include "trady/hal/serial_port.hpp"

namespace trady::hal {

struct MspEscBankConfig {
  SerialConfig port;        ///< MSP: 8N1, 115200 baud by default
  int motor_count = 4;      ///< motors in the bank, 1–8 (a TRADY unit has 4)
  ThrustCurve curve;        ///< the calibrated thrust fit (default: the makers' 5-inch fit at 15 V)
  double voltage_v = 15.0;  ///< battery voltage for the compensation [V], > 0 (see set_battery_voltage)
  double duty_period_us = kEscDutyPeriodUs;  ///< period the curve's duty refers to [µs] (the makers' 2000)
  std::uint16_t stop_us = 1000;              ///< pulse of a stopped motor [µs], 1000–2000
  double idle_thrust_n = 0.0;                ///< write_idle() sends the pulse of this thrust (0: the curve's min duty)
  int msp_version = 1;                       ///< 1 ('$' 'M') or 2 ('$' 'X')
  int retries = 2;                           ///< extra attempts after a timeout or a garbled reply, ≥ 0
  double reply_timeout_s = 0.02;             ///< wait for the acknowledgement per attempt [s], > 0
};

class MspEscBank final : public EscBank {
 public:
  /// @throws std::invalid_argument for a motor count outside 1–8, an invalid curve (the curve's own
  /// message), a voltage, duty period or timeout that is not positive, a stop pulse outside 1000–2000,
  /// an MSP version other than 1 or 2, or negative retries.
  MspEscBank(std::string name, MspEscBankConfig config);

  /// Opens the port.
  HalStatus on_configure() noexcept override;
  /// Checks the link: every motor to the stop value, acknowledged.
  HalStatus on_activate() noexcept override;
  /// Every motor to the stop value.
  HalStatus on_deactivate() noexcept override;

  [[nodiscard]] int rotor_count() const noexcept override { return config_.motor_count; }
  /// kOutOfRange (nothing sent) for a size other than rotor_count() or a thrust that is not finite;
  /// kTimeout / kCorrupted when every attempt failed that way; kRefused when the flight controller
  /// answered '!'; kDisconnected at once when the line is gone; kNotActive before on_configure().
  HalStatus write_thrusts(std::span<const double> thrust_n) noexcept override;
  HalStatus write_idle() noexcept override;
  HalStatus write_stop() noexcept override;
  [[nodiscard]] EscTelemetry telemetry() const noexcept override { return telemetry_; }
  [[nodiscard]] bool range_configured() const noexcept override { return true; }

  /// The voltage used for the compensation from now on [V] (e.g. from a battery monitor); ignored
  /// unless positive and finite.
  void set_battery_voltage(double voltage_v) noexcept;
  [[nodiscard]] double battery_voltage() const noexcept { return voltage_v_; }
  /// The pulse [µs] for a thrust [N] at the current voltage (what write_thrusts sends).
  [[nodiscard]] std::uint16_t pulse_for_thrust(double thrust_n) const noexcept;
  /// The values of the last acknowledged MSP_SET_MOTOR (size rotor_count()).
  [[nodiscard]] std::span<const std::uint16_t> last_pulses_us() const noexcept {
    return {last_pulses_us_.data(), static_cast<std::size_t>(config_.motor_count)};
  }
  [[nodiscard]] const MspEscBankConfig& config() const noexcept { return config_; }

 private:
  /// MSP_SET_MOTOR with `pulses_us` (size rotor_count()), with retries.
  HalStatus send_motors(std::span<const std::uint16_t> pulses_us) noexcept;
  /// One request + acknowledgement.
  HalStatus attempt(std::span<const std::uint8_t> frame) noexcept;
  /// Every motor at one pulse.
  HalStatus send_all(std::uint16_t pulse_us) noexcept;

  MspEscBankConfig config_;
  double voltage_v_;
  SerialPort port_;
  MspParser parser_;
  EscTelemetry telemetry_;
  std::array<std::uint16_t, kMspMaxMotors> last_pulses_us_{};
};

}  // namespace trady::hal
