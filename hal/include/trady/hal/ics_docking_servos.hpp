#pragma once
// The docking servos (female magnet switch, male pegs) as KONDO ICS 3.5 serial servos on one
// half-duplex line (the ICS 3.5 protocol manual and the makers' robot).
//
// command() sends the ICS position command [0x80 + id, (pos >> 7) & 0x7F, pos & 0x7F], reads the
// echo of its own bytes (the line is one wire: the host hears what it sends) when `echo` is set, then
// the servo's 3-byte reply with the current position, decoded by trady::hal_protocols. A missing or
// garbled reply is counted and the command sent again, up to `retries` more times. Raw lock/unlock
// positions are configuration of the caller; this class only checks the commandable range
// 3500–11500 and never sends 0 (which would free the servo and let the docking open).

#include <array>
#include <string>

#include "trady/hal/docking_servos.hpp"
#include "trady/hal/serial_port.hpp"

namespace trady::hal {

struct IcsDockingServosConfig {
  /// The line; ICS 3.5 is 8E1 at 115200, 625000 or 1250000 baud.
  SerialConfig port = {.device = {}, .baud = 115200, .parity = SerialConfig::Parity::kEven};
  int magnet_id = 0;              ///< ICS id (0–31) of the female's magnet switch servo
  int pegs_id = 1;                ///< ICS id (0–31) of the male's peg servo; differs from magnet_id
  int retries = 2;                ///< extra attempts after a timeout or a garbled reply, ≥ 0
  double reply_timeout_s = 0.01;  ///< wait for echo + reply per attempt [s], > 0
  bool echo = true;               ///< the adapter loops the command back (half duplex on one wire)
};

class IcsDockingServos final : public DockingServos {
 public:
  /// @throws std::invalid_argument for an id outside 0–31, equal ids, negative retries or a timeout
  /// that is not positive.
  IcsDockingServos(std::string name, IcsDockingServosConfig config);

  /// Opens the port (kOutOfRange / kDisconnected / kError from SerialPort::open).
  HalStatus on_configure() noexcept override;
  HalStatus on_activate() noexcept override;
  /// Leaves both servos where they are: the docking stays as it is (never a release on shutdown).
  HalStatus on_deactivate() noexcept override;

  /// kOk with the reply decoded into feedback(); kOutOfRange (nothing sent) outside 3500–11500;
  /// kTimeout or kCorrupted when every attempt failed that way (the last failure decides);
  /// kDisconnected at once when the line is gone; kNotActive before on_configure().
  HalStatus command(DockingServo servo, int position_raw) noexcept override;
  [[nodiscard]] ServoFeedback feedback(DockingServo servo) const noexcept override;

  [[nodiscard]] const IcsDockingServosConfig& config() const noexcept { return config_; }
  /// The ICS id configured for a servo.
  [[nodiscard]] int id_of(DockingServo servo) const noexcept;

 private:
  /// One write + read + decode; fills `feedback` on success.
  HalStatus attempt(int id, int position_raw, ServoFeedback& feedback) noexcept;

  IcsDockingServosConfig config_;
  SerialPort port_;
  std::array<ServoFeedback, kDockingServoCount> feedback_{};
};

}  // namespace trady::hal
