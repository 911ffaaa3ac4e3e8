#pragma once
// A Betaflight-style flight controller on a pseudo-terminal, answering MSP v1 and v2 requests through
// trady::hal_protocols (the protocol's published description):
// - MSP_SET_MOTOR (214): stores the u16 motor values (1–8 of them, each 1000–2000 µs) and
//   acknowledges with an empty frame of the same command and version, direction '>'; values out of
//   range or more than 8 of them are refused with '!';
// - MSP_MOTOR (104): the 8 stored motor values (motors never set read 1000, stopped);
// - MSP_API_VERSION (1): protocol 0, API 1.46 (the version Betaflight 4.5 reports);
// - any other command: '!' (unsupported), as Betaflight answers.
// Frames with a bad checksum or CRC are counted and not answered.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <string>

#include "trady/hal/emulators/pty_emulator.hpp"
#include "trady/hal/protocols/msp.hpp"

namespace trady::hal {

struct MspFlightControllerEmulatorConfig {
  /// Called on the emulator's thread with the values of every MSP_SET_MOTOR it applies [µs]
  /// (not while mute or stuck). Used by the simulated plant in hardware-in-the-loop runs.
  std::function<void(std::span<const std::uint16_t>)> on_motors;
};

/// Faults (EmulatorFault): kNoReply is mute; kWrongId answers another command; kStuck acknowledges
/// MSP_SET_MOTOR without applying it.
class MspFlightControllerEmulator final : public PtyEmulator {
 public:
  explicit MspFlightControllerEmulator(MspFlightControllerEmulatorConfig config = {});
  ~MspFlightControllerEmulator() override { stop(); }

  /// The stored motor values [µs] (8; motors never set are 1000).
  [[nodiscard]] std::array<std::uint16_t, kMspMaxMotors> motors() const noexcept;
  /// How many values the last applied MSP_SET_MOTOR carried (0 before the first).
  [[nodiscard]] int motors_set() const noexcept { return motors_set_.load(); }
  /// Frames dropped for a bad checksum / CRC since start().
  [[nodiscard]] long checksum_errors() const noexcept { return checksum_errors_.load(); }

 private:
  bool on_start() noexcept override;
  void on_bytes(std::span<const std::uint8_t> bytes) override;
  void handle(const MspParser::Frame& request);
  void reply(const MspParser::Frame& request, char direction, std::uint16_t function,
             std::span<const std::uint8_t> payload, EmulatorFault fault);

  MspFlightControllerEmulatorConfig config_;
  std::atomic<long> checksum_errors_{0};
  std::atomic<int> motors_set_{0};
  mutable std::mutex mutex_;
  std::array<std::uint16_t, kMspMaxMotors> motors_{};  // guarded by mutex_
  MspParser parser_;                                   // thread only
};

}  // namespace trady::hal
