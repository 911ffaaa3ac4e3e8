// DShot codec: frames computed by hand from the documented CRC, the inverted CRC of bidirectional
// DShot, bit timing against the documented table, and round trips / corruption over all values.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "rc_uniform.hpp"
#include "trady/hal/protocols/codec_status.hpp"
#include "trady/hal/protocols/dshot.hpp"

namespace trady::hal {
namespace {

using test::uniform_in;

TEST(DShotEncode, HandComputedFrames) {
  // 1046 = 0b10000010110, telemetry 0: p = 0x82C, CRC = 0xC ^ 0x2 ^ 0x8 = 0x6 → 1000001011000110.
  EXPECT_EQ(dshot_encode(1046, false, false), std::uint16_t{0x82C6});
  // Bidirectional DShot sends the complement: 0x6 → 0x9.
  EXPECT_EQ(dshot_encode(1046, false, true), std::uint16_t{0x82C9});
  // Value 0 (motor stop): every nibble 0, CRC 0; inverted CRC 0xF.
  EXPECT_EQ(dshot_encode(kDShotMotorStop, false, false), std::uint16_t{0x0000});
  EXPECT_EQ(dshot_encode(kDShotMotorStop, false, true), std::uint16_t{0x000F});
  // Lowest throttle 48: p = 0x060, CRC 0x6.
  EXPECT_EQ(dshot_encode(kDShotMinThrottle, false, false), std::uint16_t{0x0606});
  // Highest throttle with telemetry: p = 0xFFF, CRC 0xF ^ 0xF ^ 0xF = 0xF.
  EXPECT_EQ(dshot_encode(kDShotMaxThrottle, true, false), std::uint16_t{0xFFFF});
  EXPECT_EQ(dshot_encode(kDShotMaxThrottle, true, true), std::uint16_t{0xFFF0});
  // Telemetry bit alone: p = 0x001, CRC 0x1.
  EXPECT_EQ(dshot_encode(0, true, false), std::uint16_t{0x0011});
}

TEST(DShotEncode, OutOfRangeValuesGiveNoFrame) {
  EXPECT_FALSE(dshot_encode(-1, false, false));
  EXPECT_FALSE(dshot_encode(2048, false, false));
}

TEST(DShotDecode, HandComputedFrameDecodes) {
  const DShotFrame frame = dshot_decode(0x82C6, false);
  EXPECT_EQ(frame.status, CodecStatus::kOk);
  EXPECT_EQ(frame.value, 1046);
  EXPECT_FALSE(frame.telemetry);
  // The same bits read as bidirectional fail: the CRC is not inverted.
  EXPECT_EQ(dshot_decode(0x82C6, true).status, CodecStatus::kBadChecksum);
  EXPECT_EQ(dshot_decode(0x82C9, true).status, CodecStatus::kOk);
}

TEST(DShotDecode, EverySingleBitFlipOfEveryFrameIsDetected) {
  // Exhaustive: 2048 values × telemetry × both CRC conventions × 16 bit positions.
  for (int value = 0; value <= kDShotMaxThrottle; ++value) {
    for (bool telemetry : {false, true}) {
      for (bool bidirectional : {false, true}) {
        const std::uint16_t frame = *dshot_encode(value, telemetry, bidirectional);
        for (int bit = 0; bit < kDShotFrameBits; ++bit) {
          const auto flipped = static_cast<std::uint16_t>(frame ^ (1u << bit));
          ASSERT_EQ(dshot_decode(flipped, bidirectional).status, CodecStatus::kBadChecksum)
              << "value " << value << " bit " << bit;
        }
      }
    }
  }
}

TEST(DShotThrottle, EndsAndClamping) {
  EXPECT_EQ(dshot_throttle_value(0.0), 48);
  EXPECT_EQ(dshot_throttle_value(1.0), 2047);
  EXPECT_EQ(dshot_throttle_value(0.5), 1048);  // 48 + round(999.5)
  EXPECT_EQ(dshot_throttle_value(-0.3), 48);
  EXPECT_EQ(dshot_throttle_value(7.0), 2047);
  EXPECT_EQ(dshot_throttle_value(std::numeric_limits<double>::quiet_NaN()), 48);
  EXPECT_EQ(dshot_throttle_value(std::numeric_limits<double>::infinity()), 2047);
  EXPECT_DOUBLE_EQ(dshot_throttle_fraction(48), 0.0);
  EXPECT_DOUBLE_EQ(dshot_throttle_fraction(2047), 1.0);
  EXPECT_DOUBLE_EQ(dshot_throttle_fraction(kDShotMotorStop), 0.0);
  EXPECT_DOUBLE_EQ(dshot_throttle_fraction(30), 0.0);
  EXPECT_DOUBLE_EQ(dshot_throttle_fraction(5000), 1.0);
}

TEST(DShotTiming, MatchesTheDocumentedTable) {
  // DShot150 6.67/5.00/2.50 µs, DShot300 3.33/2.50/1.25 µs, DShot600 1.67/1.25/0.625 µs
  // (period/T1H/T0H, the period rounded to 0.01 µs).
  struct Row {
    int speed;
    double period, t1h, t0h;
  };
  for (const Row& row : {Row{150, 6.67, 5.00, 2.50}, Row{300, 3.33, 2.50, 1.25}, Row{600, 1.67, 1.25, 0.625}}) {
    const DShotTiming timing = dshot_timing(row.speed);
    EXPECT_NEAR(timing.bit_period_us, row.period, 0.005) << row.speed;
    EXPECT_NEAR(timing.t1h_us, row.t1h, 1e-12) << row.speed;
    EXPECT_NEAR(timing.t0h_us, row.t0h, 1e-12) << row.speed;
  }
  const DShotTiming unsupported = dshot_timing(400);
  EXPECT_EQ(unsupported.bit_period_us, 0.0);
  EXPECT_EQ(unsupported.t1h_us, 0.0);
  EXPECT_EQ(unsupported.t0h_us, 0.0);
}

TEST(DShotTiming, HighTimesFollowTheFrameMsbFirst) {
  // 0x82C6 = 1000 0010 1100 0110
  const auto high = dshot_high_times_us(0x82C6, 600);
  const int bits[16] = {1, 0, 0, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0};
  for (int i = 0; i < 16; ++i) EXPECT_DOUBLE_EQ(high[i], bits[i] ? 1.25 : 0.625) << i;
  for (double t : dshot_high_times_us(0xFFFF, 123)) EXPECT_EQ(t, 0.0);
}

RC_GTEST_PROP(DShotProperties, EncodeThenDecodeIsIdentity, (bool telemetry, bool bidirectional)) {
  const int value = *uniform_in(0, kDShotMaxThrottle + 1);
  const auto frame = dshot_encode(value, telemetry, bidirectional);
  RC_ASSERT(frame.has_value());
  const DShotFrame decoded = dshot_decode(*frame, bidirectional);
  RC_ASSERT(decoded.status == CodecStatus::kOk);
  RC_ASSERT(decoded.value == value);
  RC_ASSERT(decoded.telemetry == telemetry);
}

RC_GTEST_PROP(DShotProperties, OneFlippedBitFailsTheCrc, (bool telemetry, bool bidirectional)) {
  const int value = *uniform_in(0, kDShotMaxThrottle + 1);
  const int bit = *uniform_in(0, kDShotFrameBits);
  const auto flipped = static_cast<std::uint16_t>(*dshot_encode(value, telemetry, bidirectional) ^ (1u << bit));
  RC_ASSERT(dshot_decode(flipped, bidirectional).status == CodecStatus::kBadChecksum);
}

RC_GTEST_PROP(DShotProperties, ThrottleValueAndFractionAreInverse, ()) {
  const int value = *uniform_in(kDShotMinThrottle, kDShotMaxThrottle + 1);
  RC_ASSERT(dshot_throttle_value(dshot_throttle_fraction(value)) == value);
  const double fraction = *rc::gen::map(uniform_in(0, 1'000'001), [](int n) { return n / 1e6; });
  const int throttle = dshot_throttle_value(fraction);
  RC_ASSERT(throttle >= kDShotMinThrottle);
  RC_ASSERT(throttle <= kDShotMaxThrottle);
  RC_ASSERT(std::abs(dshot_throttle_fraction(throttle) - fraction) <= 0.5 / 1999.0 + 1e-12);
}

}  // namespace
}  // namespace trady::hal
