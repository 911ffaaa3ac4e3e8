// Stateful property tests of the TRADY mission (RapidCheck rc::state): random sequences of commands —
// advance time, push a unit, drop the sensors for some ticks, operator assemble / disassemble /
// abort, a docking-servo fault and its repair — run against the mission automaton in the simulator;
// after every command, and after running out to a 45 s horizon, the FSM invariants of mission_invariant_violations()
// must hold (jumps allowed by the abstract FSM, Approach only on #1, Docking only on #2, the lock released only in
// Undocking, the altitude above the floor). A failure is shrunk to a minimal command sequence and written as a scenario
// (`trady simulate FILE` replays it); the path is in the failure message.
//
// Case counts: RC_PARAMS (default here "max_success=6 max_size=30"; e.g. RC_PARAMS="max_success=200").

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>
#include <rapidcheck/state.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "trady/robot/mission.hpp"
#include "trady/scenarios/scenario.hpp"
#include "trady/verification/mission_harness.hpp"

namespace trady {
namespace {

// A modest default for CI; RapidCheck reads RC_PARAMS on the first property.
struct ModestCaseCount {
  ModestCaseCount() { ::setenv("RC_PARAMS", "max_success=6 max_size=30 seed=2026121501", /*overwrite=*/0); }
};
const ModestCaseCount modest_case_count;

constexpr double kHorizon_s = 45.0;  // simulated time per case at most

struct Model {
  double time_s = 0.0;
};

std::filesystem::path failure_file() {
  if (const char* dir = std::getenv("TRADY_STATEFUL_OUT")) return std::filesystem::path(dir) / "stateful_failure.yaml";
  return std::filesystem::temp_directory_path() / "trady_stateful_failure.yaml";
}

// On a violation: write the replay scenario and fail with the violations and its path.
void check_invariants(const MissionHarness& sut) {
  if (sut.violations().empty()) return;
  const std::filesystem::path file = failure_file();
  {
    std::ofstream out(file);
    out << "# A command sequence that broke an FSM invariant (tests/verification/mission_stateful_test.cpp):\n";
    for (const std::string& v : sut.violations()) out << "#   " << v << '\n';
    out << to_yaml(sut.replay_config());
  }
  std::ostringstream message;
  for (const std::string& v : sut.violations()) message << v << "; ";
  message << "replay: trady simulate " << file.string();
  RC_FAIL(message.str());
}

using Command = rc::state::Command<Model, MissionHarness>;

struct Advance : Command {
  double dt_s = 0.25 * *rc::gen::inRange(1, 17);  // 0.25 … 4 s
  void checkPreconditions(const Model& m) const override { RC_PRE(m.time_s + dt_s <= kHorizon_s); }
  void apply(Model& m) const override { m.time_s += dt_s; }
  void run(const Model&, MissionHarness& sut) const override {
    sut.advance(dt_s);
    check_invariants(sut);
  }
  void show(std::ostream& os) const override { os << "advance " << dt_s << " s"; }
};

struct Push : Command {
  bool on_male = *rc::gen::arbitrary<bool>();
  double fy = 0.5 * *rc::gen::inRange(-8, 9);  // −4 … 4 N
  double fz = 0.5 * *rc::gen::inRange(-4, 5);
  long ticks = *rc::gen::inRange(10, 101);
  void run(const Model&, MissionHarness& sut) const override {
    TimedInput in;
    in.command = MissionCommand::kPush;
    in.on_male = on_male;
    in.force_n = Eigen::Vector3d(0.0, fy, fz);
    in.ticks = ticks;
    sut.apply(in);
  }
  void show(std::ostream& os) const override {
    os << "push " << (on_male ? "male" : "female") << " (0, " << fy << ", " << fz << ") N for " << ticks << " ticks";
  }
};

struct Dropout : Command {
  long ticks = *rc::gen::inRange(1, 41);
  void run(const Model&, MissionHarness& sut) const override {
    TimedInput in;
    in.command = MissionCommand::kSensorDropout;
    in.ticks = ticks;
    sut.apply(in);
  }
  void show(std::ostream& os) const override { os << "sensor dropout for " << ticks << " ticks"; }
};

struct Operator : Command {
  MissionCommand command =
      *rc::gen::element(MissionCommand::kAssemble, MissionCommand::kDisassemble, MissionCommand::kAbort,
                        MissionCommand::kServoFault, MissionCommand::kServoRepaired);
  void run(const Model&, MissionHarness& sut) const override {
    TimedInput in;
    in.command = command;
    sut.apply(in);
  }
  void show(std::ostream& os) const override {
    const char* names[] = {"assemble", "disassemble", "abort", "servo fault", "servo repaired"};
    os << "operator: " << names[static_cast<int>(command)];
  }
};

// `operators`: include the operator commands and servo faults (an early abort ends a case, so the
// broken-variant test below leaves them out to reach the docked locations in every case).
bool run_stateful(const std::function<HybridAutomaton(const MissionConfig&)>& build, bool operators) {
  return rc::check("mission invariants under random commands", [build, operators] {
    MissionHarness sut(MissionConfig::paper_default(), build);
    if (operators) {
      rc::state::check(Model{}, sut,
                       rc::state::gen::execOneOfWithArgs<Advance, Advance, Advance, Push, Dropout, Operator>());
    } else {
      rc::state::check(Model{}, sut, rc::state::gen::execOneOfWithArgs<Advance, Advance, Advance, Push, Dropout>());
    }
    // Then the mission runs out to the horizon, so that every case covers the whole mission.
    sut.advance(kHorizon_s - sut.time_s());
    check_invariants(sut);
  });
}

TEST(MissionStateful, InvariantsHoldUnderRandomCommands) { EXPECT_TRUE(run_stateful(make_mission, true)); }

// The same property on a deliberately broken automaton — the capture edge leaves the lock released,
// so the pair flies docked without it — must fail, and the written scenario must replay to the same
// violation.
HybridAutomaton lock_released_early(const MissionConfig& config) {
  AutomatonSpec spec = mission_spec(config);
  for (EdgeSpec& e : spec.edges) {
    if (e.edge.label != "captured") continue;
    e.edge.reset = [reset = e.edge.reset](double t, ConstStateRef x, StateRef d) {
      StateVector y = reset ? reset(t, x, d) : StateVector(x);
      d[MissionLayout::kMagnet] = 0.0;
      d[MissionLayout::kPegs] = 0.0;
      return y;
    };
  }
  return HybridAutomaton::from_spec(std::move(spec));
}

TEST(MissionStateful, ALockReleasedEarlyIsFoundShrunkAndReplayed) {
  std::filesystem::remove(failure_file());
  EXPECT_FALSE(run_stateful(lock_released_early, false)) << "the property must be able to fail";
  ASSERT_TRUE(std::filesystem::exists(failure_file()));
  const MissionConfig replay = load_scenario(failure_file());
  MissionHarness again(replay, lock_released_early);
  again.advance(replay.end_time_s);
  ASSERT_FALSE(again.violations().empty()) << "the replay must fail the same way";
  EXPECT_NE(again.violations().front().find("lock is released"), std::string::npos) << again.violations().front();
}

}  // namespace
}  // namespace trady
