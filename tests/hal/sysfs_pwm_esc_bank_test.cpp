// SysfsPwmEscBank on a fake sysfs PWM tree in a temporary directory.

#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp

#include <array>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "trady/hal/device_handle.hpp"
#include "trady/hal/sysfs_pwm_esc_bank.hpp"

namespace trady::hal {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  return text;
}

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

/// <root>/pwmchip0 with an export file, and a "kernel" thread that creates pwmN (period, duty_cycle,
/// enable) when N is written to export.
class FakeSysfs {
 public:
  explicit FakeSysfs(bool kernel_exports = true) {
    std::string pattern = (fs::temp_directory_path() / "trady-sysfs-pwm-XXXXXX").string();
    root_ = ::mkdtemp(pattern.data());
    fs::create_directories(chip());
    write_file(chip() / "export", "");
    if (kernel_exports) kernel_ = std::thread([this] { serve_exports(); });
  }
  FakeSysfs(const FakeSysfs&) = delete;
  FakeSysfs& operator=(const FakeSysfs&) = delete;
  ~FakeSysfs() {
    stop_ = true;
    if (kernel_.joinable()) kernel_.join();
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  [[nodiscard]] const fs::path& root() const { return root_; }
  [[nodiscard]] fs::path chip() const { return root_ / "pwmchip0"; }
  [[nodiscard]] fs::path channel(int n) const { return chip() / ("pwm" + std::to_string(n)); }
  /// A channel exported earlier, with settings left by another program.
  /// Built aside and renamed into place, so that the bank never sees a half-made channel.
  void make_channel(int n, const std::string& period, const std::string& duty, const std::string& enable) const {
    const fs::path staging = root_ / ("staging" + std::to_string(n));
    fs::create_directories(staging);
    write_file(staging / "period", period);
    write_file(staging / "duty_cycle", duty);
    write_file(staging / "enable", enable);
    fs::rename(staging, channel(n));
  }

 private:
  void serve_exports() {
    while (!stop_) {
      const std::string text = read_file(chip() / "export");
      if (!text.empty() && !fs::exists(channel(std::stoi(text)))) make_channel(std::stoi(text), "0", "0", "0");
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  fs::path root_;
  std::atomic<bool> stop_{false};
  std::thread kernel_;
};

SysfsPwmEscBankConfig config_for(const FakeSysfs& sysfs) {
  SysfsPwmEscBankConfig config;
  config.root = sysfs.root().string();
  config.chip = 0;
  config.channels = {0, 1, 2, 3};
  config.export_timeout_s = 1.0;
  return config;
}

TEST(SysfsPwmEscBank, ConfigureExportsAndSetsUpEveryChannel) {
  // GIVEN channel 0 already exported with a 50 Hz period and a 1.5 ms pulse, 1–3 not exported
  FakeSysfs sysfs;
  sysfs.make_channel(0, "20000000", "1500000", "1");
  SysfsPwmEscBank bank("escs", config_for(sysfs));
  // WHEN configured
  ASSERT_EQ(bank.on_configure(), HalStatus::kOk) << bank.last_error();
  // THEN every channel runs at 500 Hz (2 ms), enabled, at the stop pulse of 1 ms
  for (int n = 0; n < 4; ++n) {
    EXPECT_EQ(read_file(sysfs.channel(n) / "period"), "2000000") << n;
    EXPECT_EQ(read_file(sysfs.channel(n) / "duty_cycle"), "1000000") << n;
    EXPECT_EQ(read_file(sysfs.channel(n) / "enable"), "1") << n;
  }
  EXPECT_EQ(read_file(sysfs.chip() / "export"), "3");  // the last one exported
}

TEST(SysfsPwmEscBank, ThrustBecomesDutyCycleNanoseconds) {
  FakeSysfs sysfs;
  DeviceHandle<SysfsPwmEscBank> handle(std::make_unique<SysfsPwmEscBank>("escs", config_for(sysfs)));
  ASSERT_EQ(handle.configure(), HalStatus::kOk) << handle.get()->last_error();
  ASSERT_EQ(handle.activate(), HalStatus::kOk);
  // 0.75 N ↔ 1200 µs and 10.4 N ↔ 1950 µs at 15 V (the makers' ESC output code); 80 % duty ↔ 1600 µs.
  const double at_80_percent = 0.0009115 * 80.0 * 80.0 + 0.11319 * 80.0 - 9.3265;
  const std::array<double, 4> thrust{0.75, 10.4, at_80_percent, 0.0};
  ASSERT_EQ(handle.write([&](EscBank& b) { return b.write_thrusts(thrust); }), HalStatus::kOk);
  EXPECT_NEAR(std::stod(read_file(sysfs.channel(0) / "duty_cycle")), 1200000.0, 1000.0);
  EXPECT_NEAR(std::stod(read_file(sysfs.channel(1) / "duty_cycle")), 1950000.0, 1000.0);
  EXPECT_NEAR(std::stod(read_file(sysfs.channel(2) / "duty_cycle")), 1600000.0, 1000.0);
  EXPECT_NEAR(std::stod(read_file(sysfs.channel(3) / "duty_cycle")), 1200000.0, 1000.0);
  EXPECT_NEAR(static_cast<double>(handle.get()->last_duty_cycle_ns()[1]), 1950000.0, 1000.0);
  // idle = the duty of zero thrust (the curve's lowest, 1200 µs); deactivate stops at 1000 µs
  ASSERT_EQ(handle.write([](EscBank& b) { return b.write_idle(); }), HalStatus::kOk);
  EXPECT_EQ(read_file(sysfs.channel(2) / "duty_cycle"), "1200000");
  EXPECT_EQ(handle.deactivate(), HalStatus::kOk);
  for (int n = 0; n < 4; ++n) EXPECT_EQ(read_file(sysfs.channel(n) / "duty_cycle"), "1000000") << n;
  EXPECT_EQ(handle.write([](EscBank& b) { return b.write_idle(); }), HalStatus::kNotActive);
}

TEST(SysfsPwmEscBank, MissingChipIsDisconnected) {
  FakeSysfs sysfs;
  SysfsPwmEscBankConfig config = config_for(sysfs);
  config.chip = 7;
  SysfsPwmEscBank bank("escs", config);
  EXPECT_EQ(bank.on_configure(), HalStatus::kDisconnected);
  EXPECT_NE(bank.last_error().find("pwmchip7"), std::string::npos) << bank.last_error();
}

TEST(SysfsPwmEscBank, ChannelThatNeverAppearsTimesOut) {
  FakeSysfs sysfs(/*kernel_exports=*/false);
  SysfsPwmEscBankConfig config = config_for(sysfs);
  config.channels = {5};
  config.export_timeout_s = 0.05;
  SysfsPwmEscBank bank("escs", config);
  EXPECT_EQ(bank.on_configure(), HalStatus::kTimeout);
  EXPECT_EQ(read_file(sysfs.chip() / "export"), "5");
  const std::array<double, 1> thrust{1.0};
  EXPECT_EQ(bank.write_thrusts(thrust), HalStatus::kNotActive);
}

TEST(SysfsPwmEscBank, AVanishedChannelIsReportedAndTheOthersStillWritten) {
  FakeSysfs sysfs;
  SysfsPwmEscBank bank("escs", config_for(sysfs));
  ASSERT_EQ(bank.on_configure(), HalStatus::kOk) << bank.last_error();
  fs::remove_all(sysfs.channel(1));
  const std::array<double, 4> thrust{10.4, 10.4, 10.4, 10.4};
  EXPECT_EQ(bank.write_thrusts(thrust), HalStatus::kDisconnected);
  EXPECT_EQ(read_file(sysfs.channel(0) / "duty_cycle"), "1950000");
  EXPECT_EQ(read_file(sysfs.channel(3) / "duty_cycle"), "1950000");
  EXPECT_NE(bank.last_error().find("pwm1"), std::string::npos) << bank.last_error();
}

TEST(SysfsPwmEscBank, WrongSizeOrNonFiniteThrustIsNotWritten) {
  FakeSysfs sysfs;
  SysfsPwmEscBank bank("escs", config_for(sysfs));
  ASSERT_EQ(bank.on_configure(), HalStatus::kOk);
  const std::array<double, 2> two{1.0, 1.0};
  EXPECT_EQ(bank.write_thrusts(two), HalStatus::kOutOfRange);
  const std::array<double, 4> inf{1.0, 1.0, 1.0, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(bank.write_thrusts(inf), HalStatus::kOutOfRange);
  EXPECT_EQ(read_file(sysfs.channel(0) / "duty_cycle"), "1000000");
}

TEST(SysfsPwmEscBank, BadConfigurationThrows) {
  const auto throws = [](auto change) {
    SysfsPwmEscBankConfig config;
    config.channels = {0, 1};
    change(config);
    try {
      SysfsPwmEscBank bank("escs", config);
    } catch (const std::invalid_argument&) {
      return true;
    }
    return false;
  };
  EXPECT_TRUE(throws([](SysfsPwmEscBankConfig& c) { c.channels = {}; }));
  EXPECT_TRUE(throws([](SysfsPwmEscBankConfig& c) { c.channels = {1, 1}; }));
  EXPECT_TRUE(throws([](SysfsPwmEscBankConfig& c) { c.channels = {-1}; }));
  EXPECT_TRUE(throws([](SysfsPwmEscBankConfig& c) { c.chip = -1; }));
  EXPECT_TRUE(throws([](SysfsPwmEscBankConfig& c) { c.period_us = 1500.0; }));  // shorter than 2000 µs pulses
  EXPECT_TRUE(throws([](SysfsPwmEscBankConfig& c) { c.stop_us = 900.0; }));
  EXPECT_TRUE(throws([](SysfsPwmEscBankConfig& c) { c.voltage_v = 0.0; }));
  EXPECT_TRUE(throws([](SysfsPwmEscBankConfig& c) { c.curve.min_duty_percent = 120.0; }));
  EXPECT_FALSE(throws([](SysfsPwmEscBankConfig&) {}));
}

}  // namespace
}  // namespace trady::hal
