#pragma once
// DShot ESC frames: encoding, decoding and bit timing. Pure functions, no I/O, no exceptions.
//
// The frame (the same layout is documented by the DShot libraries' READMEs, e.g.
// derdoktor667/DShotRMT, and by the dshot-frame and dshot-codec crates on docs.rs): 16 bits sent MSB
// first = 11-bit value, 1 telemetry-request bit, 4-bit CRC. With p the 12 bits value << 1 | telemetry,
// CRC = (p ^ p >> 4 ^ p >> 8) & 0xF; bidirectional (inverted) DShot sends the complement of that CRC.
// Values 48–2047 are throttle (2000 steps), 0–47 are commands (0 = motor stop, the BLHeli_32
// "Dshotprog spec" lists DSHOT_CMD_MOTOR_STOP = 0 … DSHOT_CMD_MAX = 47).
// Every bit is a pulse: a 1 is high for 3/4 of the bit period, a 0 for 3/8 (DShot150 6.67/5.00/2.50 µs,
// DShot300 3.33/2.50/1.25 µs, DShot600 1.67/1.25/0.625 µs for period/T1H/T0H; the DShotRMT README also
// lists DShot1200 0.83/0.625/0.313 µs).

#include <array>
#include <cstdint>
#include <optional>

#include "trady/hal/protocols/codec_status.hpp"

namespace trady::hal {

inline constexpr int kDShotMotorStop = 0;       ///< command 0: motor stop
inline constexpr int kDShotMaxCommand = 47;     ///< values 0–47 are commands
inline constexpr int kDShotMinThrottle = 48;    ///< lowest throttle value
inline constexpr int kDShotMaxThrottle = 2047;  ///< highest throttle value (11 bits)
inline constexpr int kDShotFrameBits = 16;

/// The 4-bit CRC of the 12 bits `value << 1 | telemetry`, inverted for bidirectional DShot.
std::uint16_t dshot_crc(std::uint16_t value_and_telemetry, bool bidirectional);

/// The 16-bit frame for `value` (0–2047: a command 0–47 or a throttle 48–2047) with the telemetry
/// request bit; nullopt when the value is out of range.
std::optional<std::uint16_t> dshot_encode(int value, bool telemetry, bool bidirectional);

/// A decoded frame; `value` and `telemetry` are filled also when the CRC fails.
struct DShotFrame {
  CodecStatus status = CodecStatus::kOk;  ///< kOk, or kBadChecksum when the CRC does not match
  int value = 0;
  bool telemetry = false;
};

/// Splits a 16-bit frame and checks its CRC (the inverted CRC when `bidirectional`).
DShotFrame dshot_decode(std::uint16_t frame, bool bidirectional);

/// The throttle value for a fraction of full throttle: 0 → 48 (lowest throttle, the motor still
/// spins when armed), 1 → 2047, linear and rounded in between, clamped to [0, 1]; NaN gives 48.
/// Stopping the motor is the separate command kDShotMotorStop.
int dshot_throttle_value(double fraction);

/// The inverse: 48 → 0, 2047 → 1; commands (0–47) give 0 and values above 2047 give 1.
double dshot_throttle_fraction(int value);

/// Bit timing of a DShot speed [µs].
struct DShotTiming {
  double bit_period_us = 0.0;
  double t1h_us = 0.0;  ///< high time of a 1 bit (3/4 of the period)
  double t0h_us = 0.0;  ///< high time of a 0 bit (3/8 of the period)
};

/// Timing for DShot150, 300, 600 or 1200 (`speed_kbaud` = 150, 300, 600, 1200); all zero for any other
/// speed.
DShotTiming dshot_timing(int speed_kbaud);

/// The high time of each of the 16 bits of `frame`, MSB first [µs]; all zero for an unsupported speed.
std::array<double, kDShotFrameBits> dshot_high_times_us(std::uint16_t frame, int speed_kbaud);

}  // namespace trady::hal
