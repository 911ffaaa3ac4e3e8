// The deployment configuration: defaults, a round trip through YAML, errors that name the key, and
// the UDP state datagrams.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "trady/hal/clocks.hpp"
#include "trady/hal/deploy_config.hpp"
#include "trady/hal/udp_state_source.hpp"

namespace trady::hal {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    (void)parse_deploy_config(yaml, "deploy.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(DeployConfig, DefaultsAreTheMakersHardware) {
  const DeployConfig d = DeployConfig::defaults();
  EXPECT_EQ(d.backend, HalBackend::kSim);
  EXPECT_DOUBLE_EQ(d.executor.watchdog_timeout_s, 0.1);
  EXPECT_EQ(d.executor.servos.magnet_lock_raw, 5600);  // female lock 5600 / unlock 11000
  EXPECT_EQ(d.executor.servos.magnet_unlock_raw, 11000);
  EXPECT_EQ(d.executor.servos.pegs_lock_raw, 8800);  // male lock 8800 / unlock 7000
  EXPECT_EQ(d.executor.servos.pegs_unlock_raw, 7000);
  EXPECT_EQ(d.servos.port.parity, SerialConfig::Parity::kEven);  // ICS: 8E1
  EXPECT_DOUBLE_EQ(d.female_escs.curve.a, 0.0009115);
}

TEST(DeployConfig, RoundTripsThroughYaml) {
  DeployConfig d = DeployConfig::defaults();
  d.backend = HalBackend::kSerial;
  d.realtime = true;
  d.executor.watchdog_timeout_s = 0.25;
  d.servos.port.device = "/dev/ttyUSB3";
  d.servos.magnet_id = 4;
  d.female_escs.port.device = "/dev/ttyACM0";
  d.male_escs.port.device = "/dev/ttyACM1";
  d.female_escs.voltage_v = d.male_escs.voltage_v = 14.2;
  d.state.port = 6006;
  const DeployConfig back = parse_deploy_config(to_yaml(d), "printed");
  EXPECT_EQ(back.backend, HalBackend::kSerial);
  EXPECT_TRUE(back.realtime);
  EXPECT_DOUBLE_EQ(back.executor.watchdog_timeout_s, 0.25);
  EXPECT_EQ(back.servos.port.device, "/dev/ttyUSB3");
  EXPECT_EQ(back.servos.magnet_id, 4);
  EXPECT_EQ(back.male_escs.port.device, "/dev/ttyACM1");
  EXPECT_DOUBLE_EQ(back.male_escs.voltage_v, 14.2);
  EXPECT_EQ(back.state.port, 6006);
  EXPECT_EQ(to_yaml(back), to_yaml(d));
}

TEST(DeployConfig, ActionBindingsOverrideTheDefaultsAndBadCommandsAreNamed) {
  // GIVEN a configuration that logs abort (the default) and binds pegs_out to the magnet
  const DeployConfig d = parse_deploy_config("hal:\n  actions:\n    pegs_out: magnet_unlock\n", "deploy.yaml");
  EXPECT_EQ(d.executor.actions.at("pegs_out"), ActionCommand::kMagnetUnlock);
  EXPECT_EQ(d.executor.actions.at("magnet_on"), ActionCommand::kMagnetLock);  // untouched default
  EXPECT_EQ(d.executor.actions.at("abort"), ActionCommand::kLog);
  // AND the printed configuration reads back with the same bindings
  EXPECT_EQ(parse_deploy_config(to_yaml(d), "printed").executor.actions, d.executor.actions);
  // AND an unknown command names the file, line and key, and the commands there are
  try {
    (void)parse_deploy_config("hal:\n  actions:\n    pegs_out: pegs_wiggle\n", "deploy.yaml");
    FAIL() << "an unknown action command was accepted";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("deploy.yaml:3"), std::string::npos) << what;
    EXPECT_NE(what.find("hal.actions.pegs_out"), std::string::npos) << what;
    EXPECT_NE(what.find("pegs_unlock"), std::string::npos) << what;
  }
}

TEST(DeployConfig, ErrorsNameFileLineAndKey) {
  EXPECT_NE(error_of("hal:\n  servos:\n    magnet_id: 40\n")
                .find("deploy.yaml:3:5: hal.servos.magnet_id: expected a "
                      "whole number in [0, 31]"),
            std::string::npos);
  EXPECT_NE(error_of("hal:\n  backend: can\n").find("hal.backend: expected sim, emulated, serial or pwm"),
            std::string::npos);
  EXPECT_NE(error_of("hal:\n  escs:\n    thrust_curve: {a: -1}\n").find("hal.escs.thrust_curve"), std::string::npos);
  EXPECT_NE(error_of("hall: {}\n").find("did you mean 'hal'"), std::string::npos);
  EXPECT_NE(error_of("hal: [1\n").find("YAML syntax error"), std::string::npos);
}

TEST(DeployConfig, HardwareBackendsNeedTheirPortsAndRealTime) {
  DeployConfig d = DeployConfig::defaults();
  d.backend = HalBackend::kSerial;
  const MissionConfig mission = MissionConfig::paper_default();
  EXPECT_THROW(d.validate(mission), std::invalid_argument);  // not real time
  d.realtime = true;
  try {
    d.validate(mission);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hal.servos.port"), std::string::npos) << e.what();
  }
  d.servos.port.device = "/dev/ttyUSB0";
  d.female_escs.port.device = d.male_escs.port.device = "/dev/ttyACM0";
  EXPECT_THROW(d.validate(mission), std::invalid_argument);  // one device for both units
  d.male_escs.port.device = "/dev/ttyACM1";
  EXPECT_NO_THROW(d.validate(mission));
}

TEST(UdpStateSource, DatagramsRoundTripAndGarbageIsRejected) {
  StateSample s;
  for (int i = 0; i < 13; ++i) {
    s.female[i] = 0.1 * i;
    s.male[i] = -0.2 * i + 1e-9;
  }
  StateSample back;
  ASSERT_TRUE(parse_state_datagram(format_state_datagram(s), back));
  EXPECT_EQ(back.female, s.female);
  EXPECT_EQ(back.male, s.male);
  EXPECT_FALSE(back.has_pair);
  s.has_pair = true;
  s.pair.setConstant(0.5);
  ASSERT_TRUE(parse_state_datagram(format_state_datagram(s), back));
  EXPECT_TRUE(back.has_pair);
  EXPECT_EQ(back.pair, s.pair);
  StateSample untouched = back;
  EXPECT_FALSE(parse_state_datagram("trady_state 1 2 3", untouched));
  EXPECT_FALSE(parse_state_datagram("hello", untouched));
  EXPECT_FALSE(parse_state_datagram(format_state_datagram(s) + " nan", untouched));
  EXPECT_EQ(untouched.pair, back.pair);
}

TEST(UdpStateSource, ReadsTheNewestDatagramStampedOnArrival) {
  SimulatedClock clock;
  clock.advance(2.5);
  UdpStateSource source("state", {"127.0.0.1", 0}, clock);
  ASSERT_EQ(source.on_configure(), HalStatus::kOk) << source.last_error();
  StateSample sample;
  EXPECT_EQ(source.read(sample), HalStatus::kTimeout);
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(source.bound_port()));
  ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  auto send = [&](const std::string& text) {
    ::sendto(fd, text.data(), text.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  };
  StateSample first, second;
  first.female.setConstant(1.0);
  second.female.setConstant(2.0);
  send(format_state_datagram(first));
  send("garbage");
  send(format_state_datagram(second));
  ::usleep(20000);
  ASSERT_EQ(source.read(sample), HalStatus::kOk);
  EXPECT_EQ(sample.female, second.female);  // the newest
  EXPECT_DOUBLE_EQ(sample.stamp_s, 2.5);
  EXPECT_EQ(source.malformed(), 1);
  EXPECT_EQ(source.read(sample), HalStatus::kTimeout);  // nothing new
  ::close(fd);
}

}  // namespace
}  // namespace trady::hal
