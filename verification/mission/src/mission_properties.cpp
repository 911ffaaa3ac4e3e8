#include "trady/verification/mission_properties.hpp"

#include <fstream>
#include <sstream>

#include <rapidcheck.h>
#include <rapidcheck/state.h>

#include "trady/scenarios/scenario.hpp"

namespace trady {
namespace {

struct Model {
  double time_s = 0.0;
  double horizon_s = 45.0;
};

// Where the running case writes its replay scenario (set by mission_property_case).
thread_local const std::filesystem::path* failure_file_ = nullptr;

// On a violation: write the replay scenario and fail with the violations and its path.
void check_invariants(const MissionHarness& sut, const std::filesystem::path& file) {
  if (sut.violations().empty()) return;
  {
    std::ofstream out(file);
    out << "# A command sequence that broke an FSM invariant (mission_property_case):\n";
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
  void checkPreconditions(const Model& m) const override { RC_PRE(m.time_s + dt_s <= m.horizon_s); }
  void apply(Model& m) const override { m.time_s += dt_s; }
  void run(const Model&, MissionHarness& sut) const override {
    sut.advance(dt_s);
    check_invariants(sut, *failure_file_);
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

}  // namespace

std::filesystem::path default_property_failure_file() {
  if (const char* dir = std::getenv("TRADY_STATEFUL_OUT")) return std::filesystem::path(dir) / "stateful_failure.yaml";
  return std::filesystem::temp_directory_path() / "trady_stateful_failure.yaml";
}

void mission_property_case(const std::function<HybridAutomaton(const MissionConfig&)>& build,
                           const MissionPropertyOptions& options) {
  failure_file_ = &options.failure_file;
  MissionHarness sut(options.config, build);
  Model model;
  model.horizon_s = options.horizon_s;
  if (options.operators) {
    rc::state::check(model, sut,
                     rc::state::gen::execOneOfWithArgs<Advance, Advance, Advance, Push, Dropout, Operator>());
  } else {
    rc::state::check(model, sut, rc::state::gen::execOneOfWithArgs<Advance, Advance, Advance, Push, Dropout>());
  }
  // Then the mission runs out to the horizon, so that every case covers the whole mission.
  sut.advance(options.horizon_s - sut.time_s());
  check_invariants(sut, options.failure_file);
}

}  // namespace trady
