// IcsDockingServos against IcsServoEmulator over a pseudo-terminal: commands, motion, every fault.

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "serial_test_support.hpp"
#include "trady/hal/device_handle.hpp"
#include "trady/hal/emulators/ics_servo_emulator.hpp"
#include "trady/hal/ics_docking_servos.hpp"

namespace trady::hal {
namespace {

using testing::Clock;
using testing::eventually;
using testing::seconds_since;

constexpr int kMagnetId = 3;
constexpr int kPegsId = 7;
// Raw positions from the makers' robot.
constexpr int kFemaleLock = 5600;
constexpr int kFemaleUnlock = 11000;
constexpr int kMaleLock = 8800;

struct IcsRig {
  explicit IcsRig(bool echo = true, double reply_timeout_s = 0.25) {
    IcsServoEmulatorConfig emulator_config;
    emulator_config.ids = {kMagnetId, kPegsId};
    emulator_config.speed_raw_per_s = 50000.0;  // fast: a full stroke in well under 0.2 s
    emulator_config.echo = echo;
    emulator_config.on_command = [this](int id, int target) {
      std::lock_guard lock(mutex);
      commands.emplace_back(id, target);
    };
    emulator = std::make_unique<IcsServoEmulator>(std::move(emulator_config));
    EXPECT_EQ(emulator->start(), HalStatus::kOk) << emulator->last_error();

    IcsDockingServosConfig config;
    config.port.device = emulator->device_path();
    config.magnet_id = kMagnetId;
    config.pegs_id = kPegsId;
    config.reply_timeout_s = reply_timeout_s;
    config.echo = echo;
    servos = std::make_unique<IcsDockingServos>("docking", config);
    EXPECT_EQ(servos->on_configure(), HalStatus::kOk) << servos->last_error();
  }

  std::vector<std::pair<int, int>> commands_seen() {
    std::lock_guard lock(mutex);
    return commands;
  }

  std::mutex mutex;
  std::vector<std::pair<int, int>> commands;
  std::unique_ptr<IcsServoEmulator> emulator;
  std::unique_ptr<IcsDockingServos> servos;
};

TEST(IcsDockingServos, CommandsReachTheServosAndPositionsMove) {
  IcsRig rig;
  // GIVEN both servos at the centre WHEN the magnet is commanded to lock
  ASSERT_EQ(rig.servos->command(DockingServo::kMagnet, kFemaleLock), HalStatus::kOk) << rig.servos->last_error();
  // THEN the servo takes the target, reports where it was, and moves there
  const ServoFeedback first = rig.servos->feedback(DockingServo::kMagnet);
  EXPECT_TRUE(first.replied);
  EXPECT_EQ(first.target_raw, kFemaleLock);
  EXPECT_NEAR(first.position_raw, 7500, 7500 - kFemaleLock);
  EXPECT_EQ(rig.emulator->target(kMagnetId), kFemaleLock);
  EXPECT_TRUE(eventually([&] { return rig.emulator->position(kMagnetId) == kFemaleLock; }));
  // AND a repeated command reads back the reached position; the other servo did not move
  ASSERT_EQ(rig.servos->command(DockingServo::kMagnet, kFemaleLock), HalStatus::kOk);
  EXPECT_EQ(rig.servos->feedback(DockingServo::kMagnet).position_raw, kFemaleLock);
  EXPECT_EQ(rig.emulator->position(kPegsId), 7500);
  // AND the pegs are driven by their own id
  ASSERT_EQ(rig.servos->command(DockingServo::kPegs, kMaleLock), HalStatus::kOk);
  EXPECT_TRUE(eventually([&] { return rig.emulator->position(kPegsId) == kMaleLock; }));
  const std::vector<std::pair<int, int>> expected{
      {kMagnetId, kFemaleLock}, {kMagnetId, kFemaleLock}, {kPegsId, kMaleLock}};
  EXPECT_EQ(rig.commands_seen(), expected);
  EXPECT_EQ(rig.emulator->requests_seen(), 3);
  EXPECT_EQ(rig.emulator->replies_sent(), 3);
  EXPECT_EQ(rig.servos->feedback(DockingServo::kMagnet).timeouts, 0);
  EXPECT_EQ(rig.servos->feedback(DockingServo::kMagnet).corrupted, 0);
}

TEST(IcsDockingServos, WorksWithoutEchoToo) {
  IcsRig rig(/*echo=*/false);
  ASSERT_EQ(rig.servos->command(DockingServo::kPegs, kMaleLock), HalStatus::kOk) << rig.servos->last_error();
  EXPECT_TRUE(rig.servos->feedback(DockingServo::kPegs).replied);
  EXPECT_EQ(rig.emulator->target(kPegsId), kMaleLock);
}

TEST(IcsDockingServos, NoReplyTimesOutAfterTheRetriesAndCountsEachTimeout) {
  IcsRig rig(true, /*reply_timeout_s=*/0.02);
  // GIVEN a servo that hears but never answers
  rig.emulator->set_fault(EmulatorFault::kNoReply);
  const auto start = Clock::now();
  // WHEN a command is sent THEN it fails with kTimeout after 1 + 2 attempts, within generous bounds
  EXPECT_EQ(rig.servos->command(DockingServo::kMagnet, kFemaleLock), HalStatus::kTimeout);
  const double elapsed = seconds_since(start);
  EXPECT_GE(elapsed, 3 * 0.02 * 0.9);
  EXPECT_LT(elapsed, 10 * 3 * 0.02);
  const ServoFeedback feedback = rig.servos->feedback(DockingServo::kMagnet);
  EXPECT_FALSE(feedback.replied);
  EXPECT_EQ(feedback.timeouts, 3);
  EXPECT_EQ(feedback.corrupted, 0);
  EXPECT_TRUE(eventually([&] { return rig.emulator->requests_seen() == 3; })) << rig.emulator->requests_seen();
  EXPECT_NE(rig.servos->last_error().find("no reply"), std::string::npos) << rig.servos->last_error();
  // AND once the servo answers again, so does the command
  rig.emulator->set_fault(EmulatorFault::kNone);
  EXPECT_EQ(rig.servos->command(DockingServo::kMagnet, kFemaleLock), HalStatus::kOk);
  EXPECT_EQ(rig.servos->feedback(DockingServo::kMagnet).timeouts, 3);
}

TEST(IcsDockingServos, OneCorruptReplyIsCountedAndRetried) {
  IcsRig rig;
  rig.emulator->set_fault(EmulatorFault::kCorruptReply, 1);
  EXPECT_EQ(rig.servos->command(DockingServo::kMagnet, kFemaleUnlock), HalStatus::kOk) << rig.servos->last_error();
  const ServoFeedback feedback = rig.servos->feedback(DockingServo::kMagnet);
  EXPECT_TRUE(feedback.replied);
  EXPECT_EQ(feedback.corrupted, 1);
  EXPECT_EQ(feedback.timeouts, 0);
  EXPECT_EQ(rig.emulator->requests_seen(), 2);
  EXPECT_EQ(rig.emulator->fault(), EmulatorFault::kNone);  // the one-shot fault is used up
}

TEST(IcsDockingServos, PersistentCorruptionEndsAsCorrupted) {
  IcsRig rig;
  rig.emulator->set_fault(EmulatorFault::kCorruptReply);
  EXPECT_EQ(rig.servos->command(DockingServo::kPegs, kMaleLock), HalStatus::kCorrupted);
  EXPECT_EQ(rig.servos->feedback(DockingServo::kPegs).corrupted, 3);
  EXPECT_FALSE(rig.servos->feedback(DockingServo::kPegs).replied);
}

TEST(IcsDockingServos, ReplyFromAnotherIdIsCorrupted) {
  IcsRig rig;
  rig.emulator->set_fault(EmulatorFault::kWrongId);
  EXPECT_EQ(rig.servos->command(DockingServo::kMagnet, kFemaleLock), HalStatus::kCorrupted);
  EXPECT_EQ(rig.servos->feedback(DockingServo::kMagnet).corrupted, 3);
  EXPECT_NE(rig.servos->last_error().find("wrong id"), std::string::npos) << rig.servos->last_error();
}

TEST(IcsDockingServos, DisconnectIsReportedAtOnce) {
  IcsRig rig;
  rig.emulator->set_fault(EmulatorFault::kDisconnect);  // returns once the line is down
  const auto start = Clock::now();
  EXPECT_EQ(rig.servos->command(DockingServo::kMagnet, kFemaleLock), HalStatus::kDisconnected);
  EXPECT_LT(seconds_since(start), 0.5);
  EXPECT_EQ(rig.servos->feedback(DockingServo::kMagnet).timeouts, 0);  // not retried as timeouts
}

TEST(IcsDockingServos, OutOfRangePositionsAreRefusedAndNothingIsSent) {
  IcsRig rig;
  for (const int position : {0, 3499, 11501, -1}) {
    EXPECT_EQ(rig.servos->command(DockingServo::kMagnet, position), HalStatus::kOutOfRange) << position;
  }
  EXPECT_NE(rig.servos->last_error().find("3500-11500"), std::string::npos);
  // The limits themselves are commandable.
  EXPECT_EQ(rig.servos->command(DockingServo::kMagnet, 3500), HalStatus::kOk);
  EXPECT_EQ(rig.servos->command(DockingServo::kMagnet, 11500), HalStatus::kOk);
  EXPECT_EQ(rig.emulator->requests_seen(), 2);
  EXPECT_EQ(rig.emulator->rejected_frames(), 0);
}

TEST(IcsDockingServos, StuckServoAnswersWithoutMoving) {
  IcsRig rig;
  rig.emulator->set_fault(EmulatorFault::kStuck);
  ASSERT_EQ(rig.servos->command(DockingServo::kMagnet, kFemaleLock), HalStatus::kOk);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(rig.servos->command(DockingServo::kMagnet, kFemaleLock), HalStatus::kOk);
  EXPECT_EQ(rig.servos->feedback(DockingServo::kMagnet).position_raw, 7500);
  EXPECT_EQ(rig.emulator->position(kMagnetId), 7500);
  EXPECT_TRUE(rig.commands_seen().empty());
}

TEST(IcsDockingServos, DeactivateLeavesTheServosWhereTheyAre) {
  IcsServoEmulatorConfig emulator_config;
  emulator_config.ids = {0, 1};
  IcsServoEmulator emulator(emulator_config);
  ASSERT_EQ(emulator.start(), HalStatus::kOk);
  IcsDockingServosConfig config;
  config.port.device = emulator.device_path();
  config.reply_timeout_s = 0.25;
  DeviceHandle<IcsDockingServos> handle(std::make_unique<IcsDockingServos>("docking", config));
  ASSERT_EQ(handle.configure(), HalStatus::kOk) << handle.get()->last_error();
  ASSERT_EQ(handle.activate(), HalStatus::kOk);
  EXPECT_EQ(handle.write([](DockingServos& s) { return s.command(DockingServo::kMagnet, kFemaleLock); }),
            HalStatus::kOk);
  EXPECT_EQ(handle.deactivate(), HalStatus::kOk);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(emulator.requests_seen(), 1);  // no release, no "free" command on the way down
  EXPECT_EQ(emulator.target(0), kFemaleLock);
  EXPECT_EQ(handle.write([](DockingServos& s) { return s.command(DockingServo::kMagnet, kFemaleUnlock); }),
            HalStatus::kNotActive);
}

TEST(IcsDockingServos, UnconfiguredServosRefuseCommands) {
  IcsDockingServos servos("docking", IcsDockingServosConfig{});
  EXPECT_EQ(servos.command(DockingServo::kMagnet, kFemaleLock), HalStatus::kNotActive);
}

TEST(IcsDockingServos, MissingPortFailsConfigure) {
  IcsDockingServosConfig config;
  config.port.device = "/dev/trady-no-such-port";
  IcsDockingServos servos("docking", config);
  EXPECT_EQ(servos.on_configure(), HalStatus::kDisconnected);
  EXPECT_NE(servos.last_error().find("/dev/trady-no-such-port"), std::string::npos);
}

TEST(IcsDockingServos, BadConfigurationThrowsWithTheKey) {
  const auto message_of = [](IcsDockingServosConfig config) {
    try {
      IcsDockingServos servos("docking", std::move(config));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  IcsDockingServosConfig config;
  config.magnet_id = 32;
  EXPECT_NE(message_of(config).find("magnet_id"), std::string::npos);
  config = {};
  config.pegs_id = config.magnet_id;
  EXPECT_NE(message_of(config).find("both"), std::string::npos);
  config = {};
  config.retries = -1;
  EXPECT_NE(message_of(config).find("retries"), std::string::npos);
  config = {};
  config.reply_timeout_s = 0.0;
  EXPECT_NE(message_of(config).find("reply_timeout_s"), std::string::npos);
  EXPECT_EQ(IcsDockingServosConfig{}.port.parity, SerialConfig::Parity::kEven);  // ICS is 8E1
}

TEST(IcsServoEmulator, BadConfigurationThrows) {
  IcsServoEmulatorConfig config;
  config.ids = {};
  EXPECT_THROW(IcsServoEmulator{config}, std::invalid_argument);
  config.ids = {1, 1};
  EXPECT_THROW(IcsServoEmulator{config}, std::invalid_argument);
  config.ids = {40};
  EXPECT_THROW(IcsServoEmulator{config}, std::invalid_argument);
  config.ids = {1};
  config.speed_raw_per_s = 0.0;
  EXPECT_THROW(IcsServoEmulator{config}, std::invalid_argument);
}

TEST(IcsServoEmulator, StopsCleanlyAndTwice) {
  IcsServoEmulator emulator(IcsServoEmulatorConfig{});
  ASSERT_EQ(emulator.start(), HalStatus::kOk);
  EXPECT_FALSE(emulator.device_path().empty());
  emulator.stop();
  emulator.stop();
  EXPECT_EQ(emulator.position(99), -1);
}

}  // namespace
}  // namespace trady::hal
