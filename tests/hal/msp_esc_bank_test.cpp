// MspEscBank against MspFlightControllerEmulator over a pseudo-terminal: the thrust curve's pulses,
// v1 and v2 frames, every fault; the emulator's own MSP answers through a bare SerialPort.

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "serial_test_support.hpp"
#include "trady/hal/device_handle.hpp"
#include "trady/hal/emulators/msp_flight_controller_emulator.hpp"
#include "trady/hal/msp_esc_bank.hpp"
#include "trady/hal/protocols/msp.hpp"

namespace trady::hal {
namespace {

using testing::Clock;
using testing::eventually;
using testing::seconds_since;

using Pulses = std::vector<std::uint16_t>;

/// The makers' 5-inch fit at 15 V (from their ESC output code), written out here as a second formula.
double fit_thrust_n(double duty_percent, double voltage_v) {
  const double at_15v = 0.0009115 * duty_percent * duty_percent + 0.11319 * duty_percent - 9.3265;
  return at_15v * (voltage_v / 15.0) * (voltage_v / 15.0);
}

Pulses first(const std::array<std::uint16_t, kMspMaxMotors>& motors, std::size_t n) {
  return Pulses(motors.begin(), motors.begin() + static_cast<std::ptrdiff_t>(n));
}

struct MspRig {
  explicit MspRig(int msp_version = 1, double reply_timeout_s = 0.25) {
    MspFlightControllerEmulatorConfig emulator_config;
    emulator_config.on_motors = [this](std::span<const std::uint16_t> values) {
      std::lock_guard lock(mutex);
      applied.emplace_back(values.begin(), values.end());
    };
    emulator = std::make_unique<MspFlightControllerEmulator>(std::move(emulator_config));
    EXPECT_EQ(emulator->start(), HalStatus::kOk) << emulator->last_error();
    MspEscBankConfig config;
    config.port.device = emulator->device_path();
    config.msp_version = msp_version;
    config.reply_timeout_s = reply_timeout_s;
    bank = std::make_unique<MspEscBank>("escs", config);
    EXPECT_EQ(bank->on_configure(), HalStatus::kOk) << bank->last_error();
  }

  std::vector<Pulses> applied_values() {
    std::lock_guard lock(mutex);
    return applied;
  }

  std::mutex mutex;
  std::vector<Pulses> applied;
  std::unique_ptr<MspFlightControllerEmulator> emulator;
  std::unique_ptr<MspEscBank> bank;
};

TEST(MspEscBank, ThrustBecomesThePulsesTheCurvePredicts) {
  MspRig rig;
  // GIVEN the makers' fit at 15 V: 0.75 N ↔ 1200 µs (60 %), 10.4 N ↔ 1950 µs (97.5 %, the top)
  const double mid_thrust_n = fit_thrust_n(80.0, 15.0);  // 80 % of 2000 µs = 1600 µs
  const std::array<double, 4> thrust{0.75, 10.4, mid_thrust_n, 0.0};
  // WHEN the bank writes them
  ASSERT_EQ(rig.bank->write_thrusts(thrust), HalStatus::kOk) << rig.bank->last_error();
  // THEN the flight controller holds those pulses (zero thrust: the lowest duty, still spinning)
  const Pulses expected{1200, 1950, 1600, 1200};
  EXPECT_EQ(first(rig.emulator->motors(), 4), expected);
  EXPECT_EQ(rig.emulator->motors_set(), 4);
  EXPECT_EQ(Pulses(rig.bank->last_pulses_us().begin(), rig.bank->last_pulses_us().end()), expected);
  ASSERT_EQ(rig.applied_values().size(), 1u);
  EXPECT_EQ(rig.applied_values()[0], expected);
  const EscTelemetry telemetry = rig.bank->telemetry();
  EXPECT_EQ(telemetry.replies_ok, 1);
  EXPECT_EQ(telemetry.replies_corrupted, 0);
  EXPECT_EQ(telemetry.timeouts, 0);
  EXPECT_EQ(rig.emulator->requests_seen(), 1);
  EXPECT_EQ(rig.emulator->replies_sent(), 1);
}

TEST(MspEscBank, LowerVoltageNeedsMoreDutyForTheSameThrust) {
  MspRig rig;
  // At 12 V the fit gives (12/15)² of its 15 V thrust: the thrust of 80 % at 12 V needs 1600 µs there.
  rig.bank->set_battery_voltage(12.0);
  const double thrust_at_12v = fit_thrust_n(80.0, 12.0);
  EXPECT_EQ(rig.bank->pulse_for_thrust(thrust_at_12v), 1600);
  // and the same thrust at 15 V needs less
  rig.bank->set_battery_voltage(15.0);
  EXPECT_LT(rig.bank->pulse_for_thrust(thrust_at_12v), 1600);
  rig.bank->set_battery_voltage(-1.0);  // ignored
  EXPECT_EQ(rig.bank->battery_voltage(), 15.0);
}

TEST(MspEscBank, MspV2FramesWorkToo) {
  MspRig rig(/*msp_version=*/2);
  const std::array<double, 4> thrust{0.75, 0.75, 10.4, 10.4};
  ASSERT_EQ(rig.bank->write_thrusts(thrust), HalStatus::kOk) << rig.bank->last_error();
  EXPECT_EQ(first(rig.emulator->motors(), 4), (Pulses{1200, 1200, 1950, 1950}));
}

TEST(MspEscBank, IdleStopAndDeactivateSendTheirPulses) {
  MspFlightControllerEmulator emulator;
  ASSERT_EQ(emulator.start(), HalStatus::kOk);
  MspEscBankConfig config;
  config.port.device = emulator.device_path();
  config.idle_thrust_n = fit_thrust_n(70.0, 15.0);  // idle at 1400 µs
  config.reply_timeout_s = 0.25;
  DeviceHandle<MspEscBank> handle(std::make_unique<MspEscBank>("escs", config));
  ASSERT_EQ(handle.configure(), HalStatus::kOk) << handle.get()->last_error();
  ASSERT_EQ(handle.activate(), HalStatus::kOk) << handle.get()->last_error();  // checks the link: stop
  EXPECT_EQ(first(emulator.motors(), 4), (Pulses{1000, 1000, 1000, 1000}));
  EXPECT_EQ(handle.write([](EscBank& b) { return b.write_idle(); }), HalStatus::kOk);
  EXPECT_EQ(first(emulator.motors(), 4), (Pulses{1400, 1400, 1400, 1400}));
  EXPECT_EQ(handle.write([](EscBank& b) { return b.write_stop(); }), HalStatus::kOk);
  EXPECT_EQ(first(emulator.motors(), 4), (Pulses{1000, 1000, 1000, 1000}));
  EXPECT_EQ(handle.write([](EscBank& b) { return b.write_idle(); }), HalStatus::kOk);
  EXPECT_EQ(handle.deactivate(), HalStatus::kOk);
  EXPECT_EQ(first(emulator.motors(), 4), (Pulses{1000, 1000, 1000, 1000}));
  EXPECT_TRUE(handle.get()->range_configured());
}

TEST(MspEscBank, GarbledAcknowledgementIsCountedAndRetried) {
  MspRig rig;
  rig.emulator->set_fault(EmulatorFault::kCorruptReply, 1);
  const std::array<double, 4> thrust{0.75, 0.75, 0.75, 0.75};
  EXPECT_EQ(rig.bank->write_thrusts(thrust), HalStatus::kOk) << rig.bank->last_error();
  EXPECT_EQ(rig.bank->telemetry().replies_corrupted, 1);
  EXPECT_EQ(rig.bank->telemetry().replies_ok, 1);
  EXPECT_EQ(rig.emulator->requests_seen(), 2);
}

TEST(MspEscBank, PersistentGarbageEndsAsCorruptedWithoutACrash) {
  MspRig rig;
  const std::array<double, 4> thrust{1.0, 2.0, 3.0, 4.0};
  for (const EmulatorFault fault : {EmulatorFault::kCorruptReply, EmulatorFault::kWrongId}) {
    rig.emulator->set_fault(fault);
    EXPECT_EQ(rig.bank->write_thrusts(thrust), HalStatus::kCorrupted) << to_string(fault);
  }
  EXPECT_EQ(rig.bank->telemetry().replies_corrupted, 6);
  EXPECT_EQ(rig.bank->telemetry().timeouts, 0);
  rig.emulator->set_fault(EmulatorFault::kNone);
  EXPECT_EQ(rig.bank->write_thrusts(thrust), HalStatus::kOk);
}

TEST(MspEscBank, NoReplyTimesOutAfterTheRetries) {
  MspRig rig(1, /*reply_timeout_s=*/0.02);
  rig.emulator->set_fault(EmulatorFault::kNoReply);
  const std::array<double, 4> thrust{1.0, 1.0, 1.0, 1.0};
  const auto start = Clock::now();
  EXPECT_EQ(rig.bank->write_thrusts(thrust), HalStatus::kTimeout);
  const double elapsed = seconds_since(start);
  EXPECT_GE(elapsed, 3 * 0.02 * 0.9);
  EXPECT_LT(elapsed, 10 * 3 * 0.02);
  EXPECT_EQ(rig.bank->telemetry().timeouts, 3);
  EXPECT_TRUE(eventually([&] { return rig.emulator->requests_seen() == 3; })) << rig.emulator->requests_seen();
  EXPECT_EQ(rig.emulator->motors_set(), 0);  // a mute flight controller applied nothing
  EXPECT_NE(rig.bank->last_error().find("acknowledgement"), std::string::npos);
}

TEST(MspEscBank, StuckFlightControllerAcknowledgesWithoutApplying) {
  MspRig rig;
  rig.emulator->set_fault(EmulatorFault::kStuck);
  const std::array<double, 4> thrust{10.4, 10.4, 10.4, 10.4};
  EXPECT_EQ(rig.bank->write_thrusts(thrust), HalStatus::kOk);
  EXPECT_EQ(first(rig.emulator->motors(), 4), (Pulses{1000, 1000, 1000, 1000}));
  EXPECT_TRUE(rig.applied_values().empty());
}

TEST(MspEscBank, DisconnectIsReportedAtOnce) {
  MspRig rig;
  rig.emulator->set_fault(EmulatorFault::kDisconnect);
  const std::array<double, 4> thrust{1.0, 1.0, 1.0, 1.0};
  const auto start = Clock::now();
  EXPECT_EQ(rig.bank->write_thrusts(thrust), HalStatus::kDisconnected);
  EXPECT_LT(seconds_since(start), 0.5);
  EXPECT_EQ(rig.bank->write_stop(), HalStatus::kDisconnected);
}

TEST(MspEscBank, WrongSizeOrNonFiniteThrustIsNotSent) {
  MspRig rig;
  const std::array<double, 3> three{1.0, 1.0, 1.0};
  EXPECT_EQ(rig.bank->write_thrusts(three), HalStatus::kOutOfRange);
  const std::array<double, 4> nan{1.0, std::nan(""), 1.0, 1.0};
  EXPECT_EQ(rig.bank->write_thrusts(nan), HalStatus::kOutOfRange);
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(rig.emulator->requests_seen(), 0);
}

TEST(MspEscBank, UnconfiguredBankRefusesWrites) {
  MspEscBank bank("escs", MspEscBankConfig{});
  EXPECT_EQ(bank.write_stop(), HalStatus::kNotActive);
  EXPECT_EQ(bank.rotor_count(), 4);
}

TEST(MspEscBank, BadConfigurationThrows) {
  const auto throws = [](auto change) {
    MspEscBankConfig config;
    change(config);
    try {
      MspEscBank bank("escs", config);
    } catch (const std::invalid_argument&) {
      return true;
    }
    return false;
  };
  EXPECT_TRUE(throws([](MspEscBankConfig& c) { c.motor_count = 9; }));
  EXPECT_TRUE(throws([](MspEscBankConfig& c) { c.motor_count = 0; }));
  EXPECT_TRUE(throws([](MspEscBankConfig& c) { c.voltage_v = 0.0; }));
  EXPECT_TRUE(throws([](MspEscBankConfig& c) { c.stop_us = 900; }));
  EXPECT_TRUE(throws([](MspEscBankConfig& c) { c.msp_version = 3; }));
  EXPECT_TRUE(throws([](MspEscBankConfig& c) { c.retries = -1; }));
  EXPECT_TRUE(throws([](MspEscBankConfig& c) { c.reply_timeout_s = 0.0; }));
  EXPECT_TRUE(throws([](MspEscBankConfig& c) { c.curve.a = -1.0; }));  // thrust no longer increasing
  EXPECT_FALSE(throws([](MspEscBankConfig&) {}));
}

/// A bare port to the emulator, for requests the bank never sends.
struct RawMsp : ::testing::Test {
  void SetUp() override {
    ASSERT_EQ(emulator.start(), HalStatus::kOk);
    SerialConfig config;
    config.device = emulator.device_path();
    ASSERT_EQ(port.open(config), HalStatus::kOk) << port.last_error();
  }
  /// Sends `frame` and returns the first reply frame, if one comes within `wait_s`.
  std::optional<MspParser::Frame> exchange(const std::vector<std::uint8_t>& frame, double wait_s = 1.0) {
    EXPECT_EQ(port.write_all(frame), HalStatus::kOk);
    MspParser parser;
    const auto start = Clock::now();
    while (seconds_since(start) < wait_s) {
      std::array<std::uint8_t, 64> chunk{};
      std::size_t got = 0;
      if (port.read_some(chunk, 0.01, got) == HalStatus::kDisconnected) break;
      for (std::size_t i = 0; i < got; ++i) {
        if (auto reply = parser.feed(chunk[i])) return reply;
      }
    }
    return std::nullopt;
  }
  MspFlightControllerEmulator emulator;
  SerialPort port;
};

TEST_F(RawMsp, MotorQueryReturnsTheStoredValues) {
  const std::array<std::uint16_t, 3> values{1100, 1500, 1900};
  const auto ack = exchange(msp_v1_encode('<', kMspSetMotor, msp_set_motor_payload(values)));
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->direction, '>');
  EXPECT_EQ(ack->function, kMspSetMotor);
  EXPECT_TRUE(ack->payload.empty());
  const auto motors = exchange(msp_v2_encode('<', kMspMotor, {}));
  ASSERT_TRUE(motors);
  EXPECT_EQ(motors->version, 2);
  const auto decoded = msp_decode_motor_values(motors->payload);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(*decoded, (Pulses{1100, 1500, 1900, 1000, 1000, 1000, 1000, 1000}));
}

TEST_F(RawMsp, ApiVersionAndUnknownCommands) {
  const auto version = exchange(msp_v1_encode('<', kMspApiVersion, {}));
  ASSERT_TRUE(version);
  EXPECT_EQ(version->payload, (std::vector<std::uint8_t>{0, 1, 46}));
  const auto unknown = exchange(msp_v1_encode('<', 200, {}));
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->direction, '!');
  EXPECT_EQ(unknown->function, 200);
}

TEST_F(RawMsp, OutOfRangeMotorValuesAreRefused) {
  // The payload encoder refuses 2500 µs, so the frame is built by hand: u16 LE 2500 = C4 09.
  const std::vector<std::uint8_t> payload{0xC4, 0x09};
  const auto reply = exchange(msp_v1_encode('<', kMspSetMotor, payload));
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->direction, '!');
  EXPECT_EQ(emulator.motors_set(), 0);
}

TEST_F(RawMsp, BadChecksumsAreCountedAndNotAnswered) {
  std::vector<std::uint8_t> frame = msp_v1_encode('<', kMspMotor, {});
  frame.back() ^= 0x01;
  EXPECT_FALSE(exchange(frame, 0.05));
  std::vector<std::uint8_t> v2 = msp_v2_encode('<', kMspMotor, {});
  v2.back() ^= 0x80;
  EXPECT_FALSE(exchange(v2, 0.05));
  // and the next good frame is answered
  EXPECT_TRUE(exchange(msp_v1_encode('<', kMspMotor, {})));
  EXPECT_TRUE(eventually([&] { return emulator.checksum_errors() == 2; })) << emulator.checksum_errors();
  EXPECT_EQ(emulator.replies_sent(), 1);
}

}  // namespace
}  // namespace trady::hal
