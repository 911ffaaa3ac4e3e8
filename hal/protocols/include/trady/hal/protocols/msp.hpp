#pragma once
// MultiWii Serial Protocol (MSP) v1 and v2 as spoken by Betaflight/INAV flight controllers: frame
// encoders, CRC-8/DVB-S2, a streaming parser that resynchronises after garbage, and the motor payloads.
// No I/O, no exceptions.
//
// Frames (Betaflight src/main/msp/msp_serial.c, mspSerialEncode and
// mspSerialProcessReceivedData):
// - v1: '$' 'M' dir size cmd payload checksum, checksum = XOR of size, cmd and the payload bytes;
//   a payload of 255 bytes or more is sent as a "jumbo" frame: size byte 255, cmd, the real size as
//   u16 little-endian, payload, with the two size bytes inside the XOR too;
// - v2: '$' 'X' dir flag function(u16 LE) size(u16 LE) payload crc, crc = CRC-8/DVB-S2 (polynomial
//   0xD5, initial value 0, no reflection, no final XOR) over flag … payload;
// - dir is '<' to the flight controller, '>' from it, '!' from it when the command failed.
// Neither checksum covers the direction byte, and '<' (0x3C) and '>' (0x3E) differ in one bit: only a
// caller that knows which direction to expect can reject such a flip. A bit flip in a size field moves
// the frame's end, so the byte compared with the checksum is then another byte of the stream and
// matches with probability 1/256: no MSP framing can detect that every time.
// Command ids (Betaflight src/main/msp/msp_protocol.h): MSP_API_VERSION 1, MSP_MOTOR 104 (out: the
// motor outputs), MSP_SET_MOTOR 214 (in: u16 motor values, 1000–2000, applied only while disarmed).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

namespace trady::hal {

inline constexpr std::uint8_t kMspApiVersion = 1;
inline constexpr std::uint8_t kMspMotor = 104;
inline constexpr std::uint8_t kMspSetMotor = 214;

inline constexpr char kMspToFlightController = '<';
inline constexpr char kMspFromFlightController = '>';
inline constexpr char kMspErrorReply = '!';

inline constexpr std::size_t kMspV1JumboSize = 255;   ///< v1 size byte announcing a 16-bit size
inline constexpr std::size_t kMspMaxPayload = 65535;  ///< largest payload either version can carry
inline constexpr std::size_t kMspDefaultParserMaxPayload = 4096;

inline constexpr std::size_t kMspMaxMotors = 8;        ///< MSP_SET_MOTOR carries at most 8 values
inline constexpr std::uint16_t kMspMotorMinUs = 1000;  ///< MSP_SET_MOTOR values: 1000 = stop
inline constexpr std::uint16_t kMspMotorMaxUs = 2000;

/// One step of CRC-8/DVB-S2 (poly 0xD5, MSB first): the CRC after `byte`, starting from `crc`.
/// Over the ASCII bytes "123456789" from 0 it gives the catalogue check value 0xBC.
std::uint8_t crc8_dvb_s2(std::uint8_t crc, std::uint8_t byte);

/// CRC-8/DVB-S2 of `bytes`, continuing from `crc`.
std::uint8_t crc8_dvb_s2_update(std::uint8_t crc, std::span<const std::uint8_t> bytes);

/// An MSP v1 frame. `direction` is '<', '>' or '!'; payloads of 255–65535 bytes become jumbo frames.
/// Empty when the direction is unknown or the payload is longer than 65535 bytes. Command 255 is
/// how Betaflight tunnels v2 inside v1; this encoder writes whatever command it is given.
std::vector<std::uint8_t> msp_v1_encode(char direction, std::uint8_t command, std::span<const std::uint8_t> payload);

/// An MSP v2 frame ('$' 'X'). Empty when the direction is unknown or the payload exceeds 65535 bytes.
std::vector<std::uint8_t> msp_v2_encode(char direction, std::uint16_t function, std::span<const std::uint8_t> payload,
                                        std::uint8_t flag = 0);

/// The MSP_SET_MOTOR payload: each value as u16 little-endian. Empty unless there are 1–8 values, each
/// in 1000–2000 [µs]. (INAV accepts the command only with exactly 8 values; Betaflight reads as many as
/// it has motors.)
std::vector<std::uint8_t> msp_set_motor_payload(std::span<const std::uint16_t> values);

/// The u16 little-endian values of an MSP_MOTOR reply (or an MSP_SET_MOTOR payload); nullopt for an
/// empty or odd-sized payload. Values are not range-checked: a flight controller reports 0 for the
/// outputs it does not drive.
std::optional<std::vector<std::uint16_t>> msp_decode_motor_values(std::span<const std::uint8_t> payload);

/// Byte-at-a-time MSP v1/v2 parser.
///
/// Resynchronisation: bytes outside a frame are skipped until the next '$'. When a frame candidate
/// fails (an unknown version or direction byte, a size above the parser's limit, a checksum that does
/// not match) its bytes after the '$' are parsed again, so a false '$' in garbage never hides a real
/// frame that follows it: the real frame is decoded, at the latest once the false candidate's declared
/// length has gone by. Frames completed during such a re-parse queue up: feed() returns one frame at a
/// time, next_frame() drains the rest. A v1 frame with command 255 (v2 tunnelled in v1) is returned as
/// a v1 frame with function 255 and the tunnelled frame as its payload.
class MspParser {
 public:
  struct Frame {
    int version = 1;             ///< 1 or 2
    char direction = '<';        ///< '<', '>' or '!'
    std::uint16_t function = 0;  ///< v1 command or v2 function
    std::uint8_t flag = 0;       ///< v2 flag; 0 for v1
    std::vector<std::uint8_t> payload;
    friend bool operator==(const Frame&, const Frame&) = default;
  };

  /// A parser that refuses (as a framing error) frames announcing more than `max_payload_bytes`.
  explicit MspParser(std::size_t max_payload_bytes = kMspDefaultParserMaxPayload);

  /// Feeds one byte; returns a frame when one is complete (the oldest queued one).
  std::optional<Frame> feed(std::uint8_t byte);

  /// The next frame already complete but not yet returned (see the class comment), if any.
  std::optional<Frame> next_frame();

  /// Frames complete and waiting for next_frame() (or the next feed()).
  std::size_t queued_frames() const { return ready_.size(); }

  /// Frames whose checksum (v1) or CRC (v2) did not match.
  long checksum_errors() const { return checksum_errors_; }

  /// Runs of bytes outside any frame, and frame headers that broke off (unknown version or direction
  /// byte, announced payload above the limit).
  long framing_errors() const { return framing_errors_; }

  /// Frames decoded so far.
  long frames_decoded() const { return frames_decoded_; }

  /// Drops the partial frame, the queued frames and the counters.
  void reset();

 private:
  enum class State {
    kIdle,
    kVersion,
    kDirection,
    kV1Size,
    kV1Command,
    kV1JumboSizeLow,
    kV1JumboSizeHigh,
    kV2Flag,
    kV2FunctionLow,
    kV2FunctionHigh,
    kV2SizeLow,
    kV2SizeHigh,
    kPayload,
    kChecksum,
  };

  void process_input();
  void step(std::uint8_t byte, bool replayed);
  void checksum_byte(std::uint8_t byte);
  void after_header();
  void fail(bool checksum);
  void complete();

  std::size_t max_payload_;
  State state_ = State::kIdle;
  Frame frame_;
  std::size_t size_ = 0;
  std::uint8_t checksum_ = 0;
  std::vector<std::uint8_t> candidate_;  // raw bytes of the frame being parsed, from its '$'
  std::deque<std::uint8_t> input_;       // bytes still to parse: re-parsed candidate bytes first
  std::size_t replay_pending_ = 0;       // how many bytes at the front of input_ are re-parsed ones
  bool in_garbage_ = false;
  std::deque<Frame> ready_;
  long checksum_errors_ = 0;
  long framing_errors_ = 0;
  long frames_decoded_ = 0;
};

}  // namespace trady::hal
