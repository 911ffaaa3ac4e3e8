// SerialPort over a PtyPair: round trip, timeouts that return within their limit, hang-up.

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <vector>

#include "serial_test_support.hpp"
#include "trady/hal/pty_pair.hpp"
#include "trady/hal/serial_port.hpp"

namespace trady::hal {
namespace {

using testing::Clock;
using testing::seconds_since;

struct PortOnPty : ::testing::Test {
  void SetUp() override {
    ASSERT_EQ(pty.open(), HalStatus::kOk) << pty.last_error();
    config.device = pty.device_path();
    config.baud = 115200;
    ASSERT_EQ(port.open(config), HalStatus::kOk) << port.last_error();
  }

  /// Reads what the backend wrote from the master side (the emulator's view).
  std::vector<std::uint8_t> read_master(std::size_t count) {
    std::vector<std::uint8_t> bytes;
    const auto start = Clock::now();
    while (bytes.size() < count && seconds_since(start) < 2.0) {
      std::array<std::uint8_t, 64> chunk{};
      const ssize_t n = ::read(pty.master_fd(), chunk.data(), chunk.size());
      if (n > 0) bytes.insert(bytes.end(), chunk.begin(), chunk.begin() + n);
      if (n <= 0) ::usleep(1000);
    }
    return bytes;
  }

  PtyPair pty;
  SerialConfig config;
  SerialPort port;
};

TEST_F(PortOnPty, BytesMakeTheRoundTripUnchanged) {
  // GIVEN every byte value, including the ones a cooked terminal would interpret (CR, LF, ^C, ^S)
  std::vector<std::uint8_t> bytes(256);
  for (int i = 0; i < 256; ++i) bytes[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
  // WHEN the backend writes them THEN the emulator reads them unchanged
  ASSERT_EQ(port.write_all(bytes), HalStatus::kOk) << port.last_error();
  EXPECT_EQ(read_master(bytes.size()), bytes);
  // AND WHEN the emulator answers THEN the backend reads the answer unchanged
  ASSERT_EQ(::write(pty.master_fd(), bytes.data(), bytes.size()), 256);
  std::vector<std::uint8_t> back(256);
  std::size_t got = 0;
  ASSERT_EQ(port.read_exact(back, 1.0, got), HalStatus::kOk) << port.last_error();
  EXPECT_EQ(got, 256u);
  EXPECT_EQ(back, bytes);
}

TEST_F(PortOnPty, ReadTimesOutWithinItsLimitAndKeepsWhatArrived) {
  // GIVEN two of three expected bytes on the line
  const std::array<std::uint8_t, 2> partial{0x01, 0x3A};
  ASSERT_EQ(::write(pty.master_fd(), partial.data(), partial.size()), 2);
  std::array<std::uint8_t, 3> out{};
  std::size_t got = 0;
  // WHEN the backend waits 20 ms for three
  const auto start = Clock::now();
  const HalStatus status = port.read_exact(out, 0.02, got);
  const double elapsed = seconds_since(start);
  // THEN it times out, not before the limit and well before ten times it, with the two bytes kept
  EXPECT_EQ(status, HalStatus::kTimeout);
  EXPECT_EQ(got, 2u);
  EXPECT_EQ(out[0], 0x01);
  EXPECT_EQ(out[1], 0x3A);
  EXPECT_GE(elapsed, 0.019);
  EXPECT_LT(elapsed, 0.2);
}

TEST_F(PortOnPty, ReadWithoutDataNeverBlocks) {
  std::array<std::uint8_t, 1> out{};
  std::size_t got = 0;
  const auto start = Clock::now();
  EXPECT_EQ(port.read_exact(out, 0.0, got), HalStatus::kTimeout);
  EXPECT_EQ(got, 0u);
  EXPECT_LT(seconds_since(start), 0.1);
}

TEST_F(PortOnPty, FlushInputDropsStaleBytes) {
  const std::array<std::uint8_t, 3> stale{1, 2, 3};
  ASSERT_EQ(::write(pty.master_fd(), stale.data(), stale.size()), 3);
  ::usleep(5000);  // let the pty deliver them
  port.flush_input();
  std::array<std::uint8_t, 1> out{};
  std::size_t got = 0;
  EXPECT_EQ(port.read_exact(out, 0.01, got), HalStatus::kTimeout);
  EXPECT_EQ(got, 0u);
}

TEST_F(PortOnPty, HangUpIsReportedAsDisconnected) {
  // GIVEN a backend waiting for a reply WHEN the other end goes away (the master closes)
  pty.close_master();
  std::array<std::uint8_t, 3> out{};
  std::size_t got = 0;
  const auto start = Clock::now();
  // THEN reads and writes report kDisconnected at once, not a timeout
  EXPECT_EQ(port.read_exact(out, 0.5, got), HalStatus::kDisconnected);
  EXPECT_LT(seconds_since(start), 0.25);
  const std::array<std::uint8_t, 3> frame{0x81, 0x3A, 0x4C};
  EXPECT_EQ(port.write_all(frame), HalStatus::kDisconnected);
  EXPECT_FALSE(port.last_error().empty());
}

TEST_F(PortOnPty, NonStandardIcsRatesAndParityAreAccepted) {
  // ICS 3.5: 8E1 at 625000 and 1250000 baud; 625000 has no Bxxx constant.
  for (const int baud : {625000, 1250000}) {
    SerialConfig ics = config;
    ics.baud = baud;
    ics.parity = SerialConfig::Parity::kEven;
    ASSERT_EQ(port.open(ics), HalStatus::kOk) << baud << ": " << port.last_error();
    EXPECT_TRUE(port.is_open());
  }
}

TEST_F(PortOnPty, ReopeningAfterCloseWorks) {
  port.close();
  EXPECT_FALSE(port.is_open());
  EXPECT_EQ(port.open(config), HalStatus::kOk) << port.last_error();
}

TEST_F(PortOnPty, MovedPortKeepsTheDevice) {
  SerialPort moved = std::move(port);
  EXPECT_TRUE(moved.is_open());
  EXPECT_FALSE(port.is_open());  // NOLINT(bugprone-use-after-move): a moved-from port is closed
  const std::array<std::uint8_t, 2> bytes{0x24, 0x4D};
  EXPECT_EQ(moved.write_all(bytes), HalStatus::kOk);
  EXPECT_EQ(read_master(2), std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
}

TEST(SerialPort, BadConfigurationIsRefusedWithoutOpening) {
  SerialPort port;
  SerialConfig config;
  EXPECT_EQ(port.open(config), HalStatus::kOutOfRange);  // no device
  config.device = "/dev/null";
  config.data_bits = 9;
  EXPECT_EQ(port.open(config), HalStatus::kOutOfRange);
  config.data_bits = 8;
  config.stop_bits = 3;
  EXPECT_EQ(port.open(config), HalStatus::kOutOfRange);
  config.stop_bits = 1;
  config.baud = 0;
  EXPECT_EQ(port.open(config), HalStatus::kOutOfRange);
  EXPECT_FALSE(port.is_open());
  EXPECT_FALSE(port.last_error().empty());
}

TEST(SerialPort, MissingDeviceIsDisconnectedAndNotATerminalIsAnError) {
  SerialPort port;
  SerialConfig config;
  config.device = "/dev/trady-no-such-port";
  EXPECT_EQ(port.open(config), HalStatus::kDisconnected);
  config.device = "/dev/null";
  EXPECT_EQ(port.open(config), HalStatus::kError);
  EXPECT_NE(port.last_error().find("/dev/null"), std::string::npos);
}

TEST(SerialPort, ClosedPortReportsDisconnected) {
  SerialPort port;
  std::array<std::uint8_t, 1> out{};
  std::size_t got = 0;
  EXPECT_EQ(port.read_exact(out, 0.01, got), HalStatus::kDisconnected);
  EXPECT_EQ(port.write_all(out), HalStatus::kDisconnected);
}

}  // namespace
}  // namespace trady::hal
