// The executor on the sim backend (software in the loop): conformance with the simulator's
// sampled semantics, and the safety paths — watchdog, interlock, stop, arming, servo fault.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "sil_rig.hpp"
#include "trady/scenarios/scenario.hpp"

namespace trady::hal {
namespace {

using testing::SilRig;

struct Jump {
  double time_s;
  std::string from, to, label;
};

std::vector<Jump> simulated_jumps(const MissionConfig& config) {
  const MissionRun run = run_mission(config);
  std::vector<Jump> jumps;
  for (const auto& e : run.result.events) {
    jumps.push_back({e.time_s, run.automaton->location(e.from).name, run.automaton->location(e.to).name, e.label});
  }
  return jumps;
}

std::vector<Jump> executed_jumps(const ExecutorReport& report) {
  std::vector<Jump> jumps;
  for (const auto& e : report.events) {
    jumps.push_back({e.time_s, report.location_names[e.from], report.location_names[e.to], e.label});
  }
  return jumps;
}

std::string describe(const std::vector<Jump>& jumps) {
  std::ostringstream out;
  for (const Jump& j : jumps) out << "  " << j.time_s << " " << j.from << " → " << j.to << " (" << j.label << ")\n";
  return out.str();
}

/// Opens the executor's logs in `dir` (created).
void log_into(const std::filesystem::path& dir, ExecutorLog& log, MissionExecutor& executor) {
  std::filesystem::create_directories(dir);
  std::string error;
  ASSERT_TRUE(log.open(dir.string(), error)) << error;
  executor.set_log(&log);
}

MissionConfig sampled_default() {
  MissionConfig c = trady::default_scenario();
  c.semantics = GuardSemantics::kSampled;
  return c;
}

ExecutorConfig quick() {
  ExecutorConfig c;
  c.idle_spin_s = 0.1;
  c.descent_drain_n_per_s = 5.0;
  return c;
}

TEST(MissionExecutor, SoftwareInTheLoopTakesTheSimulatorsJumps) {
  // GIVEN the default mission WHEN simulated with sampled guards and WHEN run by the executor on the
  // simulated plant (same seed) THEN the same jumps at exactly the same times.
  const MissionConfig config = sampled_default();
  const std::vector<Jump> expected = simulated_jumps(config);
  SilRig rig(config, quick());
  const ExecutorReport report = rig.executor->run();
  const std::vector<Jump> got = executed_jumps(report);
  ASSERT_EQ(got.size(), expected.size()) << "simulator:\n" << describe(expected) << "executor:\n" << describe(got);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].from, expected[i].from) << i;
    EXPECT_EQ(got[i].to, expected[i].to) << i;
    EXPECT_EQ(got[i].label, expected[i].label) << i;
    EXPECT_EQ(got[i].time_s, expected[i].time_s) << i << ": " << got[i].label;
  }
  // AND the plant's state is the simulator's, bit for bit, at every jump: the onboard state at the
  // jump (bodies, rotor thrusts and clocks measured from the plant, latches onboard) equals the
  // simulator's pre- and post-jump states.
  const MissionRun run = run_mission(config);
  ASSERT_EQ(report.events.size(), run.result.events.size());
  for (std::size_t i = 0; i < report.events.size(); ++i) {
    const EventRecord& a = report.events[i];
    const EventRecord& b = run.result.events[i];
    ASSERT_EQ(a.pre_state.size(), b.pre_state.size()) << i;
    EXPECT_TRUE((a.pre_state.array() == b.pre_state.array()).all())
        << i << ": max |Δ| " << (a.pre_state - b.pre_state).cwiseAbs().maxCoeff();
    EXPECT_TRUE((a.post_state.array() == b.post_state.array()).all())
        << i << ": max |Δ| " << (a.post_state - b.post_state).cwiseAbs().maxCoeff();
  }
  EXPECT_EQ(report.outcome, ExecutorOutcome::kComplete) << report.message;
  EXPECT_EQ(report.final_location, mission_location::kComplete);
  EXPECT_TRUE(report.disarmed);
  EXPECT_EQ(report.refused_releases, 0);
  EXPECT_EQ(report.statistics.deadline_misses, 0);  // the simulated clock waits for the work
  for (double t : rig.escs->last_thrusts()) EXPECT_EQ(t, 0.0);
}

TEST(MissionExecutor, ASafetySpecViolatedOnPurposeStartsTheDescent) {
  // GIVEN the spec "never in docking", which the default mission breaks on purpose WHEN it flies
  // THEN the first cycle in docking logs the violation with its robustness, and the executor
  // descends to idle and disarms.
  ExecutorConfig config = quick();
  config.safety_specs = {"H[0, 1](pair.position_m.z < 100 | female.position_m.z < 100)", "!in(docking)"};
  SilRig rig(sampled_default(), config);
  const ExecutorReport report = rig.executor->run();
  ASSERT_EQ(report.outcome, ExecutorOutcome::kSpecViolation) << report.message;
  EXPECT_EQ(report.violated_spec, "!in(docking)");
  EXPECT_EQ(report.spec_robustness, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(report.final_location, "docking");
  // The violation is the first cycle after the jump into docking.
  double entered = -1.0;
  for (const auto& e : report.events) {
    if (report.location_names[e.to] == "docking") {
      entered = e.time_s;
      break;
    }
  }
  ASSERT_GE(entered, 0.0);
  EXPECT_NEAR(report.spec_violation_time_s, entered, sampled_default().controllers.control_period_s + 1e-9);
  EXPECT_GT(report.idle_reached_s, report.spec_violation_time_s);
  EXPECT_TRUE(report.disarmed);
  for (double t : rig.escs->last_thrusts()) EXPECT_EQ(t, 0.0);
}

TEST(MissionExecutor, ASafetySpecWithAFutureOperatorIsRefusedBeforeArming) {
  ExecutorConfig config = quick();
  config.safety_specs = {"G[0, 1](pair.position_m.z > 0)"};
  EXPECT_THROW(SilRig(sampled_default(), config), specs::SpecError);
  config.safety_specs = {"H(pair.position_m.zz > 0)"};
  EXPECT_THROW(SilRig(sampled_default(), config), specs::SpecError);
}

TEST(MissionExecutor, WatchdogDrainsToIdleAndDisarms) {
  // GIVEN a flight WHEN the state stops arriving at 5 s THEN within the watchdog limit the executor
  // descends, every rotor drains to idle, and it disarms.
  ExecutorConfig config = quick();
  config.descent_drain_n_per_s = 2.0;
  SilRig rig(sampled_default(), config);
  rig.at(5.0, [&] { rig.state->set_fault(SimStateFault::kStale); });
  const ExecutorReport report = rig.executor->run();
  EXPECT_EQ(report.outcome, ExecutorOutcome::kWatchdog) << report.message;
  const double dt = sampled_default().controllers.control_period_s;
  EXPECT_GT(report.watchdog_time_s, 5.0);
  EXPECT_LE(report.watchdog_time_s - report.last_fresh_state_s, config.watchdog_timeout_s + 2 * dt);
  ASSERT_GT(report.idle_reached_s, report.watchdog_time_s);
  // Hover thrust (< 3.7 N) at 2 N/s reaches the 0.3 N idle within 2 s.
  EXPECT_LT(report.idle_reached_s - report.watchdog_time_s, 2.0);
  EXPECT_TRUE(report.disarmed);
  for (double t : rig.escs->last_thrusts()) EXPECT_EQ(t, 0.0);
}

TEST(MissionExecutor, LostLinkTriggersTheWatchdogAtOnce) {
  SilRig rig(sampled_default(), quick());
  rig.at(3.5, [&] { rig.state->set_fault(SimStateFault::kDisconnected); });
  const ExecutorReport report = rig.executor->run();
  EXPECT_EQ(report.outcome, ExecutorOutcome::kWatchdog);
  EXPECT_NEAR(report.watchdog_time_s, 3.5, 0.011);
  EXPECT_NE(report.message.find("lost"), std::string::npos) << report.message;
}

TEST(MissionExecutor, InterlockRefusesAReleaseWhileAssembled) {
  // GIVEN the default mission WHEN the operator asks to open the lock while the pair is assembled
  // THEN the interlock refuses it (logged), the servos stay locked, and the mission completes.
  const MissionConfig config = sampled_default();
  SilRig rig(config, quick());
  bool locked_when_asked = false;
  rig.at(18.0, [&] {
    locked_when_asked = rig.plant->docked();
    rig.executor->request_release();
  });
  const auto dir = std::filesystem::temp_directory_path() / "trady_interlock_test";
  ExecutorLog log;
  ASSERT_NO_FATAL_FAILURE(log_into(dir, log, *rig.executor));
  const ExecutorReport report = rig.executor->run();
  log.close();
  ASSERT_TRUE(locked_when_asked) << "the pair should be docked at 18 s in the default mission";
  EXPECT_EQ(report.refused_releases, 2);  // magnet and pegs
  EXPECT_EQ(report.outcome, ExecutorOutcome::kComplete);
  EXPECT_EQ(report.final_location, mission_location::kComplete);
  std::ifstream safety(dir / "safety.log");
  const std::string text((std::istreambuf_iterator<char>(safety)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("release requested by operator in assembled: refused"), std::string::npos) << text;
}

TEST(MissionExecutor, StopRequestIdlesDisarmsAndFlushesTheLog) {
  // GIVEN a flight WHEN a stop is requested mid-flight (what SIGTERM does) THEN idle, disarmed, and
  // the log is complete up to the stop.
  SilRig rig(sampled_default(), quick());
  rig.at(6.0, [&] { rig.executor->request_stop(); });
  const auto dir = std::filesystem::temp_directory_path() / "trady_stop_test";
  ExecutorLog log;
  ASSERT_NO_FATAL_FAILURE(log_into(dir, log, *rig.executor));
  const ExecutorReport report = rig.executor->run();
  EXPECT_EQ(report.outcome, ExecutorOutcome::kStopped);
  EXPECT_TRUE(report.disarmed);
  EXPECT_EQ(rig.executor->phase(), FlightPhase::kDisarmed);
  for (double t : rig.escs->last_thrusts()) EXPECT_EQ(t, 0.0);
  std::ifstream safety(dir / "safety.log");
  std::string line, last;
  while (std::getline(safety, line)) last = line;
  EXPECT_NE(last.find("disarmed"), std::string::npos) << last;
  std::ifstream cycles(dir / "cycles.csv");
  long lines = 0;
  while (std::getline(cycles, line)) ++lines;
  EXPECT_NEAR(static_cast<double>(lines - 1), 6.0 / 0.005, 2.0);  // one line per cycle up to the stop
}

TEST(MissionExecutor, RefusesToArmWithoutAFreshState) {
  SilRig rig(sampled_default(), quick());
  rig.state->set_fault(SimStateFault::kStale);
  const ExecutorReport report = rig.executor->run();
  EXPECT_EQ(report.outcome, ExecutorOutcome::kArmingRefused);
  EXPECT_NE(report.message.find("no fresh state"), std::string::npos) << report.message;
  EXPECT_TRUE(report.events.empty());
  EXPECT_TRUE(report.disarmed);
  for (double t : rig.escs->last_thrusts()) EXPECT_EQ(t, 0.0);  // never spun up
}

TEST(MissionExecutor, RefusesToArmWhileAnActionHasNoBinding) {
  // GIVEN a configuration without a binding for the declared action pegs_out
  ExecutorConfig config = quick();
  config.actions.erase("pegs_out");
  SilRig rig(sampled_default(), config);
  // WHEN asked to fly THEN it refuses to arm, naming the action and where to bind it, and never spins up
  const ExecutorReport report = rig.executor->run();
  EXPECT_EQ(report.outcome, ExecutorOutcome::kArmingRefused);
  EXPECT_NE(report.message.find("action 'pegs_out'"), std::string::npos) << report.message;
  EXPECT_NE(report.message.find("hal.actions"), std::string::npos) << report.message;
  EXPECT_TRUE(report.events.empty());
  EXPECT_TRUE(report.disarmed);
  for (double t : rig.escs->last_thrusts()) EXPECT_EQ(t, 0.0);
}

TEST(MissionExecutor, ABindingOfAnUndeclaredActionIsAConfigurationError) {
  ExecutorConfig config = quick();
  config.actions["pegs_inn"] = ActionCommand::kPegsLock;
  try {
    SilRig rig(sampled_default(), config);
    FAIL() << "an executor was made with a binding of an action the mission does not declare";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hal.actions.pegs_inn"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pegs_in"), std::string::npos) << e.what();
  }
}

TEST(MissionExecutor, StuckServoEndsInAbortByTheDockingTimeout) {
  // GIVEN docking servos that acknowledge but never move WHEN the FSM reaches Docking THEN the servo
  // fault holds the capture back and the docking timeout aborts the mission.
  SilRig rig(sampled_default(), quick());
  rig.servos->set_fault(SimServoFault::kStuck);
  const ExecutorReport report = rig.executor->run();
  EXPECT_EQ(report.outcome, ExecutorOutcome::kComplete) << report.message;
  EXPECT_EQ(report.final_location, mission_location::kAbort);
  bool docking = false, timeout = false;
  for (const auto& e : report.events) {
    docking = docking || report.location_names[e.to] == mission_location::kDocking;
    timeout = timeout || e.label == "timeout";
  }
  EXPECT_TRUE(docking);
  EXPECT_TRUE(timeout);
  EXPECT_FALSE(rig.plant->docked());
}

TEST(ExecutorConfig, RejectsBadValuesNamingTheKey) {
  ExecutorConfig c;
  c.watchdog_timeout_s = 0.0;
  try {
    c.validate(sampled_default());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hal.watchdog_timeout_s"), std::string::npos) << e.what();
  }
  c = ExecutorConfig{};
  c.servos.magnet_lock_raw = 20000;
  EXPECT_THROW(c.validate(sampled_default()), std::invalid_argument);
}

}  // namespace
}  // namespace trady::hal
