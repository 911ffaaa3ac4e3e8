// Hardware in the loop on one machine: the executor drives the emulated flight controllers and
// docking servos over pseudo-terminals with the real byte protocols, in front of the simulated plant.
#include <gtest/gtest.h>

#include <cmath>

#include "trady/hal/clocks.hpp"
#include "trady/hal/emulated_world.hpp"
#include "trady/hal/msp_esc_bank.hpp"
#include "trady/hal/sim_devices.hpp"
#include "trady/hal/split_esc_bank.hpp"
#include "trady/scenarios/scenario.hpp"

namespace trady::hal {
namespace {

MissionConfig sampled_default() {
  MissionConfig c = trady::default_scenario();
  c.semantics = GuardSemantics::kSampled;
  return c;
}

/// Reply timeouts: generous by default, because on a loaded machine a pseudo-terminal's round
/// trip can take longer than a real line's and a retried command shifts the run; the tests of mute
/// devices use short ones to stay fast.
DeployConfig quick_deploy(double esc_timeout_s = 0.25, double servo_timeout_s = 0.25) {
  DeployConfig d = DeployConfig::defaults();
  d.backend = HalBackend::kEmulated;
  d.executor.idle_spin_s = 0.1;
  d.executor.descent_drain_n_per_s = 5.0;
  for (MspEscBankConfig* e : {&d.female_escs, &d.male_escs}) {
    e->retries = 1;
    e->reply_timeout_s = esc_timeout_s;
  }
  d.servos.retries = 1;
  d.servos.reply_timeout_s = servo_timeout_s;
  return d;
}

/// The emulated world with hooks at mission times and a record of what the flight controllers hold.
class HilRig : public SimulatedWorld {
 public:
  explicit HilRig(const MissionConfig& mission, const DeployConfig& deploy = quick_deploy()) : world(mission, deploy) {
    auto state_owned = world.make_state_source(clock);
    state = dynamic_cast<SimStateSource*>(state_owned.get());
    auto escs_owned = world.make_escs();
    escs = dynamic_cast<SplitEscBank*>(escs_owned.get());
    executor = std::make_unique<MissionExecutor>(mission, deploy.executor, std::move(escs_owned), world.make_servos(),
                                                 std::move(state_owned), clock);
    executor->set_world(this, &world.plant().random());
  }
  bool advance_to(double time_s, std::string& error) noexcept override {
    for (auto& [at, action, done] : hooks) {
      if (!done && time_s >= at) {
        done = true;
        action();
      }
    }
    male_fc_pulse.push_back(world.flight_controller(1).motors()[0]);
    return world.advance_to(time_s, error);
  }
  void at(double t, std::function<void()> f) { hooks.push_back({t, std::move(f), false}); }

  struct Hook {
    double at;
    std::function<void()> action;
    bool done;
  };
  SimulatedClock clock;
  EmulatedWorld world;
  SimStateSource* state = nullptr;
  SplitEscBank* escs = nullptr;
  std::unique_ptr<MissionExecutor> executor;
  std::vector<Hook> hooks;
  std::vector<std::uint16_t> male_fc_pulse;
};

TEST(EmulatedHal, TakesTheSimulatorsJumpsWithinFourGuardPeriods) {
  // GIVEN the default mission WHEN simulated with sampled guards and WHEN flown through the emulated
  // flight controllers and servos (MSP and ICS over pseudo-terminals; the motor values are whole
  // microseconds, so thrusts differ from the simulation's by the curve's quantisation, about 0.1 %,
  // which moves a slowly crossed guard by more than one sample) THEN the same jumps, each within four
  // periods of the 40 Hz guard loop (measured: at most three, docs/architecture.md).
  const MissionConfig config = sampled_default();
  const MissionRun simulated = run_mission(config);
  HilRig rig(config);
  const ExecutorReport report = rig.executor->run();
  ASSERT_EQ(report.events.size(), simulated.result.events.size()) << report.message;
  for (std::size_t i = 0; i < report.events.size(); ++i) {
    const auto& got = report.events[i];
    const auto& want = simulated.result.events[i];
    EXPECT_EQ(report.location_names[got.to], simulated.automaton->location(want.to).name) << i;
    EXPECT_EQ(got.label, want.label) << i;
    EXPECT_LE(std::abs(got.time_s - want.time_s), 4.0 * config.controllers.position_period_s + 1e-9)
        << i << " " << got.label;
  }
  EXPECT_EQ(report.outcome, ExecutorOutcome::kComplete) << report.message;
  EXPECT_EQ(report.esc_write_failures, 0);
  EXPECT_EQ(report.servo_command_failures, 0);
  EXPECT_GT(rig.world.flight_controller(0).requests_seen(), 5000);
  EXPECT_GE(rig.world.servo_emulator().requests_seen(), 4);  // lock and release, both servos
}

TEST(EmulatedHal, SilentFlightControllerTriggersTheWatchdog) {
  // GIVEN a flight WHEN the female's flight controller stops replying at 5 s THEN within the
  // watchdog limit the executor descends, drains the thrust it sends (the male's controller, still
  // answering, gets every rotor down to idle) and disarms.
  // 20 ms per attempt: short enough to keep the test quick, long enough for the arming check's
  // acknowledgement on a loaded machine; a fast descent keeps the silent writes few.
  DeployConfig deploy = quick_deploy(0.02);
  deploy.executor.descent_drain_n_per_s = 20.0;
  HilRig rig(sampled_default(), deploy);
  rig.at(5.0, [&] { rig.world.flight_controller(0).set_fault(EmulatorFault::kNoReply); });
  const ExecutorReport report = rig.executor->run();
  EXPECT_EQ(report.outcome, ExecutorOutcome::kWatchdog) << report.message;
  EXPECT_NE(report.message.find("not acknowledged"), std::string::npos) << report.message;
  EXPECT_GE(report.watchdog_time_s, 5.0);
  EXPECT_LE(report.watchdog_time_s, 5.0 + deploy.executor.watchdog_timeout_s + 0.011);
  EXPECT_GT(report.idle_reached_s, report.watchdog_time_s);
  EXPECT_GT(report.esc_write_failures, 0);
  EXPECT_TRUE(report.disarmed);
  const auto* male = dynamic_cast<const MspEscBank*>(&rig.escs->part(1));
  ASSERT_NE(male, nullptr);
  const std::uint16_t idle_pulse = male->pulse_for_thrust(deploy.executor.idle_thrust_n);
  ASSERT_GE(rig.male_fc_pulse.size(), 2U);
  EXPECT_EQ(rig.male_fc_pulse.back(), idle_pulse);                                  // the last cycle before disarming
  EXPECT_EQ(rig.world.flight_controller(1).motors()[0], deploy.male_escs.stop_us);  // disarmed: stopped
}

TEST(EmulatedHal, StaleStateDrainsTheMotorsThroughTheFlightControllers) {
  const DeployConfig deploy = quick_deploy();
  HilRig rig(sampled_default(), deploy);
  rig.at(4.0, [&] { rig.state->set_fault(SimStateFault::kStale); });
  const ExecutorReport report = rig.executor->run();
  EXPECT_EQ(report.outcome, ExecutorOutcome::kWatchdog) << report.message;
  EXPECT_LE(report.watchdog_time_s - report.last_fresh_state_s, deploy.executor.watchdog_timeout_s + 0.011);
  const auto* male = dynamic_cast<const MspEscBank*>(&rig.escs->part(1));
  ASSERT_NE(male, nullptr);
  ASSERT_FALSE(rig.male_fc_pulse.empty()) << report.message;
  EXPECT_EQ(rig.male_fc_pulse.back(), male->pulse_for_thrust(deploy.executor.idle_thrust_n));
  for (int unit = 0; unit < 2; ++unit) {
    for (std::uint16_t v : rig.world.flight_controller(unit).motors()) {
      if (v != 0) {
        EXPECT_EQ(v, deploy.female_escs.stop_us);  // disarmed
      }
    }
  }
}

TEST(EmulatedHal, GarbledRepliesAreCountedAndRetried) {
  // GIVEN replies garbled by both emulators WHEN flying the default mission THEN each is counted and
  // retried, and the mission completes as without them.
  HilRig rig(sampled_default());
  for (double t : {6.0, 6.5, 7.0, 7.5, 8.0}) {  // single garbled acknowledgements: each retry succeeds
    rig.at(t, [&] { rig.world.flight_controller(0).set_fault(EmulatorFault::kCorruptReply, 1); });
  }
  // A burst longer than the retries: those writes fail (counted), the flight goes on.
  rig.at(9.0, [&] { rig.world.flight_controller(1).set_fault(EmulatorFault::kCorruptReply, 4); });
  rig.at(12.0, [&] { rig.world.servo_emulator().set_fault(EmulatorFault::kCorruptReply, 1); });
  const ExecutorReport report = rig.executor->run();
  EXPECT_EQ(report.outcome, ExecutorOutcome::kComplete) << report.message;
  EXPECT_EQ(report.final_location, mission_location::kComplete);
  EXPECT_GE(rig.escs->telemetry().replies_corrupted, 5);
  EXPECT_GE(rig.escs->telemetry().replies_corrupted, 9);
  EXPECT_GE(report.esc_write_failures, 1);  // the burst: retries exhausted twice at most
  EXPECT_LE(report.esc_write_failures, 2);
  const long servo_corrupted = rig.executor->servos()->feedback(DockingServo::kMagnet).corrupted +
                               rig.executor->servos()->feedback(DockingServo::kPegs).corrupted;
  EXPECT_GE(servo_corrupted, 1);
}

TEST(EmulatedHal, MuteServosEndInAbortWithoutCapture) {
  HilRig rig(sampled_default(), quick_deploy(0.25, 0.005));
  rig.world.servo_emulator().set_fault(EmulatorFault::kNoReply);
  const ExecutorReport report = rig.executor->run();
  EXPECT_EQ(report.outcome, ExecutorOutcome::kComplete) << report.message;
  EXPECT_EQ(report.final_location, mission_location::kAbort);
  EXPECT_GT(report.servo_command_failures, 0);
  EXPECT_FALSE(rig.world.plant().docked());
}

}  // namespace
}  // namespace trady::hal
