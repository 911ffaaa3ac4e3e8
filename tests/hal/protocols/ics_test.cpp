// KONDO ICS 3.5 codec: the manual's worked examples, echo handling, error statuses, and round trips
// over the full id/position/speed ranges.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rc_uniform.hpp"
#include "trady/hal/protocols/codec_status.hpp"
#include "trady/hal/protocols/ics.hpp"

namespace trady::hal {
namespace {

using test::uniform_in;

using Bytes = std::vector<std::uint8_t>;

Bytes bytes_of(const IcsFrame& frame) { return Bytes(frame.bytes.begin(), frame.bytes.end()); }

Bytes concat(const IcsFrame& first, const IcsFrame& second) {
  Bytes out = bytes_of(first);
  out.insert(out.end(), second.bytes.begin(), second.bytes.end());
  return out;
}

// A commandable position: 0 (free) or 3500–11500.
rc::Gen<int> command_position() {
  return rc::gen::oneOf(rc::gen::just(kIcsPositionFree), uniform_in(kIcsPositionMin, kIcsPositionMax + 1));
}

rc::Gen<int> servo_id() { return uniform_in(kIcsIdMin, kIcsIdMax + 1); }

// ---------------------------------------------------------------- documented frames

TEST(IcsPositionCommand, CentreOfServoZeroIsTheDocumentedBytes) {
  // GIVEN the centre position 7500 = 0b0111010_1001100 for id 0 ([0x80 + id, pos >> 7, pos & 0x7F])
  const auto frame = ics_position_command(0, kIcsPositionCentre);
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(bytes_of(*frame), (Bytes{0x80, 0x3A, 0x4C}));
}

TEST(IcsPositionCommand, ManualExampleIdOneTo7500AndItsReply) {
  // ICS3.5 manual p.14: TX 0x81 0x3A 0x4C, RX (after the loop-back) 0x01 0x3A 0x4C.
  EXPECT_EQ(bytes_of(*ics_position_command(1, 7500)), (Bytes{0x81, 0x3A, 0x4C}));
  const Bytes reply{0x01, 0x3A, 0x4C};
  const IcsPositionReply decoded = ics_decode_position_reply(reply, 1, false);
  EXPECT_EQ(decoded.status, CodecStatus::kOk);
  EXPECT_EQ(decoded.id, 1);
  EXPECT_EQ(decoded.position, 7500);
  EXPECT_EQ(ics_position_reply(1, 7500), (IcsFrame{{0x01, 0x3A, 0x4C}}));
}

TEST(IcsPositionCommand, FreeIsPositionZero) {
  EXPECT_EQ(bytes_of(*ics_position_command(5, kIcsPositionFree)), (Bytes{0x85, 0x00, 0x00}));
}

TEST(IcsSpeedCommand, ManualExampleSpeed100ToIdTen) {
  // ICS3.5 manual p.19: TX 0xCA 0x02 0x64, RX 0x4A 0x02 0x64.
  EXPECT_EQ(bytes_of(*ics_speed_command(10, 100)), (Bytes{0xCA, 0x02, 0x64}));
  const Bytes reply{0x4A, 0x02, 0x64};
  const IcsSpeedReply decoded = ics_decode_speed_reply(reply, 10, false);
  EXPECT_EQ(decoded.status, CodecStatus::kOk);
  EXPECT_EQ(decoded.id, 10);
  EXPECT_EQ(decoded.speed, 100);
  EXPECT_EQ(ics_speed_reply(10, 100), (IcsFrame{{0x4A, 0x02, 0x64}}));
}

TEST(IcsCommands, OutOfRangeArgumentsGiveNoFrame) {
  EXPECT_FALSE(ics_position_command(-1, 7500));
  EXPECT_FALSE(ics_position_command(32, 7500));
  EXPECT_FALSE(ics_position_command(0, 3499));
  EXPECT_FALSE(ics_position_command(0, 11501));
  EXPECT_FALSE(ics_position_command(0, 1));
  EXPECT_FALSE(ics_position_command(0, -7500));
  EXPECT_TRUE(ics_position_command(31, 3500));
  EXPECT_TRUE(ics_position_command(31, 11500));
  EXPECT_FALSE(ics_speed_command(0, 0));
  EXPECT_FALSE(ics_speed_command(0, 128));
  EXPECT_FALSE(ics_speed_command(32, 1));
  EXPECT_TRUE(ics_speed_command(0, 1));
  EXPECT_TRUE(ics_speed_command(0, 127));
}

// ---------------------------------------------------------------- echo and errors

TEST(IcsPositionReply, EchoPrefixIsSkippedWhenAnnounced) {
  // GIVEN the host's own command read back before the servo's reply (half duplex)
  const IcsFrame command = *ics_position_command(3, 9000);
  const Bytes line = concat(command, ics_position_reply(3, 8990));
  // WHEN decoded with the echo announced THEN the reply is found
  IcsPositionReply decoded = ics_decode_position_reply(line, 3, true);
  EXPECT_EQ(decoded.status, CodecStatus::kOk);
  EXPECT_EQ(decoded.position, 8990);
  decoded = ics_decode_position_reply(line, command);
  EXPECT_EQ(decoded.status, CodecStatus::kOk);
  EXPECT_EQ(decoded.position, 8990);
  // AND without it, six bytes are too many and three too few
  EXPECT_EQ(ics_decode_position_reply(line, 3, false).status, CodecStatus::kBadLength);
  EXPECT_EQ(ics_decode_position_reply(std::span(line).first(3), 3, true).status, CodecStatus::kIncomplete);
  EXPECT_EQ(ics_decode_position_reply(std::span(line).first(5), 3, true).status, CodecStatus::kIncomplete);
  EXPECT_EQ(ics_decode_position_reply(Bytes{}, 3, false).status, CodecStatus::kIncomplete);
}

TEST(IcsPositionReply, UnstrippedEchoIsABadHeader) {
  // The echo's first byte has bit 7 set: it is a command, not a reply.
  const Bytes echo_only = bytes_of(*ics_position_command(3, 9000));
  EXPECT_EQ(ics_decode_position_reply(echo_only, 3, false).status, CodecStatus::kBadHeader);
}

TEST(IcsPositionReply, ReplyOfAnotherKindIsABadHeader) {
  const Bytes speed_reply = bytes_of(ics_speed_reply(3, 20));
  EXPECT_EQ(ics_decode_position_reply(speed_reply, 3, false).status, CodecStatus::kBadHeader);
  const Bytes position_reply = bytes_of(ics_position_reply(3, 7500));
  EXPECT_EQ(ics_decode_speed_reply(position_reply, 3, false).status, CodecStatus::kBadHeader);
}

TEST(IcsPositionReply, CollisionInTheEchoIsCaughtWhenTheSentFrameIsKnown) {
  const IcsFrame command = *ics_position_command(3, 9000);
  IcsFrame garbled = command;
  garbled.bytes[2] ^= 0x01;
  const Bytes line = concat(garbled, ics_position_reply(3, 9000));
  EXPECT_EQ(ics_decode_position_reply(line, 3, true).status, CodecStatus::kOk);  // id and header still fit
  EXPECT_EQ(ics_decode_position_reply(line, command).status, CodecStatus::kBadHeader);
}

TEST(IcsPositionReply, EchoForAnotherIdIsAWrongId) {
  const Bytes line = concat(*ics_position_command(4, 9000), ics_position_reply(3, 9000));
  EXPECT_EQ(ics_decode_position_reply(line, 3, true).status, CodecStatus::kWrongId);
}

TEST(IcsPositionReply, ReportedPositionMayOvershootTheCommandRange) {
  // The servo reports its measured angle, which can lie a little outside 3500–11500.
  const Bytes reply = bytes_of(ics_position_reply(2, 3481));
  const IcsPositionReply decoded = ics_decode_position_reply(reply, 2, false);
  EXPECT_EQ(decoded.status, CodecStatus::kOk);
  EXPECT_EQ(decoded.position, 3481);
}

TEST(IcsPositionReply, ExpectedIdOutOfRangeIsRefused) {
  const Bytes reply = bytes_of(ics_position_reply(2, 7500));
  EXPECT_EQ(ics_decode_position_reply(reply, 32, false).status, CodecStatus::kOutOfRange);
  EXPECT_EQ(ics_decode_speed_reply(reply, -1, false).status, CodecStatus::kOutOfRange);
}

TEST(IcsSpeedReply, SpeedZeroOrOtherSubCommandIsRefused) {
  EXPECT_EQ(ics_decode_speed_reply(Bytes{0x4A, 0x02, 0x00}, 10, false).status, CodecStatus::kOutOfRange);
  EXPECT_EQ(ics_decode_speed_reply(Bytes{0x4A, 0x01, 0x1E}, 10, false).status, CodecStatus::kBadHeader);
  const Bytes line = concat(*ics_speed_command(10, 100), ics_speed_reply(10, 100));
  const IcsSpeedReply decoded = ics_decode_speed_reply(line, 10, true);
  EXPECT_EQ(decoded.status, CodecStatus::kOk);
  EXPECT_EQ(decoded.speed, 100);
}

TEST(IcsRequest, DecodesPositionSpeedAndFree) {
  IcsRequest request = ics_decode_request(Bytes{0x81, 0x3A, 0x4C});
  EXPECT_EQ(request.status, CodecStatus::kOk);
  EXPECT_EQ(request.kind, IcsRequest::Kind::kPosition);
  EXPECT_EQ(request.id, 1);
  EXPECT_EQ(request.value, 7500);
  request = ics_decode_request(Bytes{0xCA, 0x02, 0x64});
  EXPECT_EQ(request.status, CodecStatus::kOk);
  EXPECT_EQ(request.kind, IcsRequest::Kind::kSpeed);
  EXPECT_EQ(request.id, 10);
  EXPECT_EQ(request.value, 100);
  request = ics_decode_request(Bytes{0x9F, 0x00, 0x00});
  EXPECT_EQ(request.status, CodecStatus::kOk);
  EXPECT_EQ(request.id, 31);
  EXPECT_EQ(request.value, kIcsPositionFree);
}

TEST(IcsRequest, RefusesWhatItDoesNotDecode) {
  EXPECT_EQ(ics_decode_request(Bytes{0x81, 0x3A}).status, CodecStatus::kIncomplete);
  EXPECT_EQ(ics_decode_request(Bytes{0x81, 0x3A, 0x4C, 0x00}).status, CodecStatus::kBadLength);
  EXPECT_EQ(ics_decode_request(Bytes{0x01, 0x3A, 0x4C}).status, CodecStatus::kBadHeader);   // a reply
  EXPECT_EQ(ics_decode_request(Bytes{0xA1, 0x01, 0x00}).status, CodecStatus::kBadHeader);   // read
  EXPECT_EQ(ics_decode_request(Bytes{0xE1, 0x01, 0x01}).status, CodecStatus::kBadHeader);   // id command
  EXPECT_EQ(ics_decode_request(Bytes{0xC1, 0x01, 0x1E}).status, CodecStatus::kBadHeader);   // stretch write
  EXPECT_EQ(ics_decode_request(Bytes{0x81, 0x00, 0x01}).status, CodecStatus::kOutOfRange);  // position 1
  EXPECT_EQ(ics_decode_request(Bytes{0x81, 0x7F, 0x7F}).status, CodecStatus::kOutOfRange);  // 16383
  EXPECT_EQ(ics_decode_request(Bytes{0x81, 0xBA, 0x4C}).status, CodecStatus::kOutOfRange);  // bit 7 in data
  EXPECT_EQ(ics_decode_request(Bytes{0xC1, 0x02, 0x00}).status, CodecStatus::kOutOfRange);  // speed 0
  EXPECT_EQ(ics_decode_request(Bytes{0xC1, 0x02, 0x80}).status, CodecStatus::kOutOfRange);  // bit 7 in data
}

TEST(IcsReplies, ServoSideBuildersClampWhatTheFrameCannotCarry) {
  EXPECT_EQ(ics_position_reply(33, 20000), (IcsFrame{{0x01, 0x7F, 0x7F}}));
  EXPECT_EQ(ics_position_reply(0, -5), (IcsFrame{{0x00, 0x00, 0x00}}));
  EXPECT_EQ(ics_speed_reply(1, 500), (IcsFrame{{0x41, 0x02, 0x7F}}));
}

TEST(CodecStatus, EveryStatusHasAName) {
  EXPECT_EQ(std::string(to_string(CodecStatus::kOk)), "ok");
  EXPECT_EQ(std::string(to_string(CodecStatus::kIncomplete)), "incomplete");
  EXPECT_EQ(std::string(to_string(CodecStatus::kBadHeader)), "bad header");
  EXPECT_EQ(std::string(to_string(CodecStatus::kBadChecksum)), "bad checksum");
  EXPECT_EQ(std::string(to_string(CodecStatus::kWrongId)), "wrong id");
  EXPECT_EQ(std::string(to_string(CodecStatus::kBadLength)), "bad length");
  EXPECT_EQ(std::string(to_string(CodecStatus::kOutOfRange)), "out of range");
}

// ---------------------------------------------------------------- properties

RC_GTEST_PROP(IcsProperties, PositionCommandRoundTripsThroughTheServoSide, ()) {
  const int id = *servo_id();
  const int position = *command_position();
  const auto command = ics_position_command(id, position);
  RC_ASSERT(command.has_value());
  const IcsRequest request = ics_decode_request(command->bytes);
  RC_ASSERT(request.status == CodecStatus::kOk);
  RC_ASSERT(request.kind == IcsRequest::Kind::kPosition);
  RC_ASSERT(request.id == id);
  RC_ASSERT(request.value == position);
}

RC_GTEST_PROP(IcsProperties, SpeedCommandRoundTripsThroughTheServoSide, ()) {
  const int id = *servo_id();
  const int speed = *uniform_in(kIcsSpeedMin, kIcsSpeedMax + 1);
  const IcsRequest request = ics_decode_request(ics_speed_command(id, speed)->bytes);
  RC_ASSERT(request.status == CodecStatus::kOk);
  RC_ASSERT(request.kind == IcsRequest::Kind::kSpeed);
  RC_ASSERT(request.id == id);
  RC_ASSERT(request.value == speed);
  const Bytes line = concat(*ics_speed_command(id, speed), ics_speed_reply(id, speed));
  const IcsSpeedReply reply = ics_decode_speed_reply(line, id, true);
  RC_ASSERT(reply.status == CodecStatus::kOk);
  RC_ASSERT(reply.speed == speed);
}

RC_GTEST_PROP(IcsProperties, PositionReplyRoundTripsWithAndWithoutEcho, ()) {
  const int id = *servo_id();
  const int commanded = *command_position();
  const int reported = *uniform_in(0, 0x4000);  // any 14-bit measurement
  const IcsFrame command = *ics_position_command(id, commanded);
  const IcsFrame reply = ics_position_reply(id, reported);
  const IcsPositionReply bare = ics_decode_position_reply(reply.bytes, id, false);
  RC_ASSERT(bare.status == CodecStatus::kOk);
  RC_ASSERT(bare.id == id);
  RC_ASSERT(bare.position == reported);
  const Bytes line = concat(command, reply);
  RC_ASSERT(ics_decode_position_reply(line, id, true).position == reported);
  RC_ASSERT(ics_decode_position_reply(line, id, true).status == CodecStatus::kOk);
  RC_ASSERT(ics_decode_position_reply(line, command).status == CodecStatus::kOk);
}

RC_GTEST_PROP(IcsProperties, ReplyFromAnotherIdIsAWrongId, ()) {
  const int id = *servo_id();
  const int other = *rc::gen::distinctFrom(servo_id(), id);
  const IcsFrame reply = ics_position_reply(other, *command_position());
  const IcsPositionReply decoded = ics_decode_position_reply(reply.bytes, id, false);
  RC_ASSERT(decoded.status == CodecStatus::kWrongId);
  RC_ASSERT(decoded.id == other);
  const IcsFrame speed = ics_speed_reply(other, *uniform_in(kIcsSpeedMin, kIcsSpeedMax + 1));
  RC_ASSERT(ics_decode_speed_reply(speed.bytes, id, false).status == CodecStatus::kWrongId);
}

RC_GTEST_PROP(IcsProperties, DataByteWithBitSevenSetIsRefused, ()) {
  const int id = *servo_id();
  const std::size_t data_byte = *rc::gen::element<std::size_t>(1, 2);
  IcsFrame reply = ics_position_reply(id, *uniform_in(0, 0x4000));
  reply.bytes[data_byte] |= 0x80;
  RC_ASSERT(ics_decode_position_reply(reply.bytes, id, false).status == CodecStatus::kOutOfRange);
  IcsFrame command = *ics_position_command(id, *command_position());
  command.bytes[data_byte] |= 0x80;
  RC_ASSERT(ics_decode_request(command.bytes).status == CodecStatus::kOutOfRange);
}

RC_GTEST_PROP(IcsProperties, AcceptedRequestsAreExactlyTheEncodableOnes, (std::uint8_t b1, std::uint8_t b2)) {
  // Any command byte and any two bytes: whatever the servo side accepts, the host side encodes back to
  // the same bytes.
  const auto b0 = static_cast<std::uint8_t>(*uniform_in(0x80, 0x100));
  const std::array<std::uint8_t, 3> raw{b0, b1, b2};
  const IcsRequest request = ics_decode_request(raw);
  if (request.status != CodecStatus::kOk) return;
  const auto again = request.kind == IcsRequest::Kind::kPosition ? ics_position_command(request.id, request.value)
                                                                 : ics_speed_command(request.id, request.value);
  RC_ASSERT(again.has_value());
  RC_ASSERT(again->bytes == raw);
}

}  // namespace
}  // namespace trady::hal
