#pragma once
// A termios serial port owned by RAII, for the serial backends (KONDO ICS servos, MSP flight
// controllers). Reads wait with poll(2) and never block past their timeout; nothing throws.
//
// Line settings come from configuration: ICS 3.5 servos talk 8E1 at 115200, 625000 or 1250000 baud
// (half duplex), MSP flight controllers 8N1 at 115200 (the protocol's published description). Rates that termios has
// no Bxxx constant for (625000) are set through Linux's termios2 / BOTHER ioctl; a rate the driver
// cannot approach within 2 % is reported as kOutOfRange.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "trady/hal/status.hpp"

namespace trady::hal {

struct SerialConfig {
  enum class Parity { kNone, kEven, kOdd };
  std::string device;             ///< e.g. /dev/ttyUSB0, or a PtyPair's device_path()
  int baud = 115200;              ///< [bit/s], > 0
  Parity parity = Parity::kNone;  ///< ICS: kEven; MSP: kNone
  int data_bits = 8;              ///< 5–8
  int stop_bits = 1;              ///< 1 or 2
  double read_timeout_s = 0.01;   ///< default timeout of read_exact() callers [s], > 0
};

[[nodiscard]] constexpr const char* to_string(SerialConfig::Parity parity) noexcept {
  switch (parity) {
    case SerialConfig::Parity::kNone:
      return "none";
    case SerialConfig::Parity::kEven:
      return "even";
    case SerialConfig::Parity::kOdd:
      return "odd";
  }
  return "unknown";
}

/// One open serial device (raw mode, no flow control, exclusive). Movable, not copyable.
class SerialPort {
 public:
  SerialPort() noexcept = default;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;
  ~SerialPort();

  /// Opens `config.device` and sets the line (closing a port that was open). kOutOfRange for a
  /// setting outside the ranges above or a baud rate the driver refuses; kDisconnected when the
  /// device does not exist; kError otherwise (see last_error()).
  HalStatus open(const SerialConfig& config) noexcept;
  /// Writes every byte (waiting with poll while the driver's buffer is full, at most the time the
  /// bytes take on the wire plus 0.1 s). kDisconnected on EIO / hang-up, kTimeout when the buffer
  /// stays full.
  HalStatus write_all(std::span<const std::uint8_t> bytes) noexcept;
  /// Reads exactly `out.size()` bytes or until `timeout_s` [s] has passed; `got` = bytes stored in
  /// `out`. kOk when full, kTimeout when short, kDisconnected on hang-up / EIO / end of file.
  HalStatus read_exact(std::span<std::uint8_t> out, double timeout_s, std::size_t& got) noexcept;
  /// Reads what has arrived, waiting up to `timeout_s` [s] for the first byte; `got` = bytes stored
  /// (1 to out.size()). kOk when at least one byte came, otherwise as read_exact().
  HalStatus read_some(std::span<std::uint8_t> out, double timeout_s, std::size_t& got) noexcept;
  /// Drops whatever the driver has received and not yet read (stale replies, echoes).
  void flush_input() noexcept;
  void close() noexcept;

  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }
  [[nodiscard]] const SerialConfig& config() const noexcept { return config_; }
  /// What went wrong last (empty when nothing did); for logs, never parsed.
  [[nodiscard]] const std::string& last_error() const noexcept { return last_error_; }

 private:
  HalStatus fail(HalStatus status, const char* what, int error_number) noexcept;
  /// The line through the classic termios (standard rates only), where termios2 is missing.
  HalStatus open_classic(int fd, const SerialConfig& config) noexcept;
  /// read_exact (at_least = out.size()) and read_some (at_least = 1).
  HalStatus read_at_least(std::span<std::uint8_t> out, std::size_t at_least, double timeout_s,
                          std::size_t& got) noexcept;

  int fd_ = -1;
  SerialConfig config_;
  std::string last_error_;
};

}  // namespace trady::hal
