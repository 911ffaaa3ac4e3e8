#pragma once
// KONDO ICS 3.5 serial-servo frames: the position command and the speed write, their replies, and the
// servo's side of both (for device emulators). Pure functions: no I/O, no allocation, no exceptions.
//
// Source: KONDO KAGAKU, "ICS3.5/3.6 Software Manual" (command reference). The manual itself was not in
// the reference corpus; what follows is taken from its worked examples as transcribed in public test
// vectors (p.13 command header, p.14 position of id 1 to 7500, p.19 speed 100 to id 10) and agrees with
// an independent implementation and with the protocol manual:
// - the line is serial 8E1 at 115200 (also 625000, 1250000) baud, half duplex on one wire, so the host
//   reads its own command back ("transmission command loop back") before the servo's reply;
// - a command byte has bit 7 set and carries the command in bits 7..5 and the id (0–31) in bits 4..0:
//   0b100 position, 0b101 read, 0b110 write, 0b111 id; every data byte has bit 7 clear;
// - the servo answers with the same command bits with bit 7 cleared (the "MSB mask"): a position reply
//   starts with 0b000 + id, a write reply with 0b010 + id (only the id command keeps bit 7, unused here);
// - position command [0x80 + id, (pos >> 7) & 0x7F, pos & 0x7F] with pos 3500–11500 (centre 7500) or
//   0 = free (torque off); its reply [id, (cur >> 7) & 0x7F, cur & 0x7F] carries the current position;
//   e.g. id 1 to 7500 sends 0x81 0x3A 0x4C and the servo answers 0x01 0x3A 0x4C;
// - speed write [0xC0 + id, 0x02, v] with v 1–127; the servo answers [0x40 + id, 0x02, v];
//   e.g. speed 100 to id 10 sends 0xCA 0x02 0x64 and the servo answers 0x4A 0x02 0x64.

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "trady/hal/protocols/codec_status.hpp"

namespace trady::hal {

inline constexpr int kIcsIdMin = 0;
inline constexpr int kIcsIdMax = 31;
inline constexpr int kIcsPositionMin = 3500;     ///< lowest commandable position [raw]
inline constexpr int kIcsPositionMax = 11500;    ///< highest commandable position [raw]
inline constexpr int kIcsPositionCentre = 7500;  ///< neutral position [raw]
inline constexpr int kIcsPositionFree = 0;       ///< position 0 frees the servo (torque off)
inline constexpr int kIcsSpeedMin = 1;
inline constexpr int kIcsSpeedMax = 127;
inline constexpr std::uint8_t kIcsPositionCommand = 0x80;  ///< command bits 0b100 << 5
inline constexpr std::uint8_t kIcsWriteCommand = 0xC0;     ///< command bits 0b110 << 5
inline constexpr std::uint8_t kIcsSpeedSubCommand = 0x02;  ///< write sub-command "speed"
inline constexpr std::size_t kIcsFrameBytes = 3;           ///< position and speed frames, both ways

/// One 3-byte ICS frame (a command or a reply), in wire order.
struct IcsFrame {
  std::array<std::uint8_t, kIcsFrameBytes> bytes{};
  friend bool operator==(const IcsFrame&, const IcsFrame&) = default;
};

/// The position command for servo `id` (0–31): `position` 3500–11500, or 0 to free the servo.
/// nullopt when the id or the position is out of range.
std::optional<IcsFrame> ics_position_command(int id, int position);

/// The speed write for servo `id` (0–31), `speed` 1–127. nullopt when either is out of range.
std::optional<IcsFrame> ics_speed_command(int id, int speed);

/// A decoded position reply. `id` and `position` are filled as far as the bytes allow, also on errors.
struct IcsPositionReply {
  CodecStatus status = CodecStatus::kIncomplete;
  int id = -1;
  int position = 0;  ///< current position [raw], 0–16383; not checked against 3500–11500 (see below)
};

/// Decodes the servo's answer to a position command sent to `expected_id`.
/// `bytes` holds the 3-byte reply, preceded by the 3-byte echo of the command when `echo_included`
/// (the half-duplex loop-back). kIncomplete when too short, kBadLength when longer than that; a
/// header that is not a position reply (or, in the echo, not a position command) gives kBadHeader,
/// another id kWrongId, a data byte with bit 7 set kOutOfRange. The reported position is the servo's
/// measurement and may lie a little outside the commandable 3500–11500, so only the 14-bit encoding
/// limits it. An `expected_id` outside 0–31 gives kOutOfRange.
IcsPositionReply ics_decode_position_reply(std::span<const std::uint8_t> bytes, int expected_id, bool echo_included);

/// As above with the echo required to be exactly `sent` (a collision on the wire changes it):
/// `bytes` = echo of `sent` + reply. A different echo gives kBadHeader.
IcsPositionReply ics_decode_position_reply(std::span<const std::uint8_t> bytes, const IcsFrame& sent);

/// A decoded speed-write reply.
struct IcsSpeedReply {
  CodecStatus status = CodecStatus::kIncomplete;
  int id = -1;
  int speed = 0;  ///< the speed the servo acknowledged, 1–127
};

/// Decodes the servo's answer to a speed write sent to `expected_id`, with the same rules as
/// ics_decode_position_reply (echo, lengths, statuses); a speed outside 1–127 gives kOutOfRange.
IcsSpeedReply ics_decode_speed_reply(std::span<const std::uint8_t> bytes, int expected_id, bool echo_included);

/// A command as the servo receives it (the emulator's side).
struct IcsRequest {
  enum class Kind { kPosition, kSpeed };
  CodecStatus status = CodecStatus::kIncomplete;
  Kind kind = Kind::kPosition;
  int id = -1;
  int value = 0;  ///< position [raw] (0 = free) or speed (1–127)
};

/// Decodes one 3-byte command: a position command or a speed write. kIncomplete when shorter,
/// kBadLength when longer; kBadHeader when the first byte is not a command byte or is a command this
/// codec does not decode (read, id, other write sub-commands); kOutOfRange for a data byte with bit 7
/// set, a position other than 0 or 3500–11500, or a speed outside 1–127.
IcsRequest ics_decode_request(std::span<const std::uint8_t> bytes);

/// The servo's reply to a position command: [id, (pos >> 7) & 0x7F, pos & 0x7F]. Only the id's low 5
/// bits are sent, and the position is clamped to the 14 bits the frame carries (0–16383).
IcsFrame ics_position_reply(int id, int position);

/// The servo's reply to a speed write: [0x40 + id, 0x02, speed]. Only the id's low 5 bits are sent,
/// and the speed is clamped to 0–127.
IcsFrame ics_speed_reply(int id, int speed);

}  // namespace trady::hal
