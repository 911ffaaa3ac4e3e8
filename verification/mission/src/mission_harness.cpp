#include "trady/verification/mission_harness.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <utility>

#include "trady/automata/simulator.hpp"
#include "trady/guards/docking_guards.hpp"

namespace trady {
namespace {

namespace loc = mission_location;
using L = MissionLayout;

std::string at(double t) {
  std::ostringstream out;
  out.precision(9);
  out << t << " s";
  return out.str();
}

bool locked(const StateVector& discrete) { return discrete[L::kMagnet] > 0.5 || discrete[L::kPegs] > 0.5; }

bool docked(const HybridAutomaton& automaton, LocationId id) {
  return automaton.location(id).dimension == L::kDockedSize;
}

}  // namespace

bool abstract_fsm_allows(const std::string& from, const std::string& to) {
  static const std::set<std::pair<std::string, std::string>> allowed = {
      {loc::kSeparated, loc::kStandby},   {loc::kSeparated, loc::kAbort},       {loc::kStandby, loc::kApproach},
      {loc::kStandby, loc::kAbort},       {loc::kApproach, loc::kStandby},      {loc::kApproach, loc::kDocking},
      {loc::kApproach, loc::kAbort},      {loc::kDocking, loc::kApproach},      {loc::kDocking, loc::kToAssembled},
      {loc::kDocking, loc::kAbort},       {loc::kToAssembled, loc::kAssembled}, {loc::kToAssembled, loc::kAbortDocked},
      {loc::kAssembled, loc::kToUnit},    {loc::kAssembled, loc::kAbortDocked}, {loc::kToUnit, loc::kUndocking},
      {loc::kToUnit, loc::kAbortDocked},  {loc::kUndocking, loc::kSeparation},  {loc::kUndocking, loc::kAbortDocked},
      {loc::kSeparation, loc::kComplete}, {loc::kSeparation, loc::kAbort},
  };
  return allowed.count({from, to}) > 0;
}

std::vector<std::string> mission_invariant_violations(const MissionConfig& config, const HybridAutomaton& automaton,
                                                      const SimulationResult& result, double tolerance,
                                                      double floor_margin_m) {
  std::vector<std::string> v;
  const MissionModels models = MissionModels::from(config);
  if (result.status != RunStatus::kCompleted) {
    v.push_back("the run ended with status " + std::string(to_string(result.status)) + ": " + result.message);
  }
  for (const EventRecord& e : result.events) {
    const std::string& from = automaton.location(e.from).name;
    const std::string& to = automaton.location(e.to).name;
    if (!abstract_fsm_allows(from, to)) {
      v.push_back("jump " + from + " → " + to + " ('" + e.label + "') at " + at(e.time_s) +
                  " is not in the abstract FSM");
    }
    if ((from == loc::kStandby && to == loc::kApproach) || (from == loc::kApproach && to == loc::kDocking)) {
      const bool alignment = to == loc::kApproach;
      const UnitFrames f = measured_frames(config, models, false, e.pre_state);
      const RelativePose pose = relative_pose(f.female, f.male);
      const double r = robustness(alignment ? config.tolerances.alignment : config.tolerances.docking, pose);
      if (r < -tolerance) {
        v.push_back(std::string(alignment ? "Approach" : "Docking") + " entered at " + at(e.time_s) + " while " +
                    (alignment ? "#1" : "#2") + " does not hold (robustness " + std::to_string(r) + ")");
      }
    }
  }
  // The lock, from the trace: pre/post-jump pairs and the docked locations.
  const std::vector<TraceSample>& trace = result.trace;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const TraceSample& s = trace[i];
    const std::string& name = automaton.location(s.location).name;
    if ((name == loc::kToAssembled || name == loc::kAssembled || name == loc::kToUnit) && !locked(s.discrete)) {
      v.push_back("the docking lock is released in " + name + " at " + at(s.time_s));
      break;
    }
    if (s.kind == SampleKind::kPreJump && i + 1 < trace.size() && trace[i + 1].kind == SampleKind::kPostJump &&
        locked(s.discrete) && !locked(trace[i + 1].discrete)) {
      const std::string& to = automaton.location(trace[i + 1].location).name;
      if (to != loc::kUndocking && name != loc::kDocking) {
        v.push_back("the docking lock is released on the jump " + name + " → " + to + " at " + at(s.time_s));
      }
    }
    if (s.kind == SampleKind::kOutput) {
      const auto [female, male] = unit_states(models, docked(automaton, s.location), s.state);
      const double lowest = std::min(female[RigidBodyState::kPosition + 2], male[RigidBodyState::kPosition + 2]);
      if (lowest < config.safety.floor_m - floor_margin_m) {
        v.push_back("a unit is at " + std::to_string(lowest) + " m, below the floor " +
                    std::to_string(config.safety.floor_m) + " m − " + std::to_string(floor_margin_m) + " m, at " +
                    at(s.time_s) + " in " + name);
        break;
      }
    }
  }
  return v;
}

MissionHarness::MissionHarness(MissionConfig config, std::function<HybridAutomaton(const MissionConfig&)> build)
    : config_(std::move(config)),
      automaton_(build(config_)),
      context_(ExecutionContext::initial(automaton_, config_.seed)),
      inputs_(mission_input_timeline(config_)) {}

std::string MissionHarness::location() const { return automaton_.location(context_.location).name; }

bool MissionHarness::finished() const { return automaton_.location(context_.location).terminal; }

void MissionHarness::advance(double dt_s) {
  if (finished() || !(dt_s > 0.0)) return;
  SimulationOptions options = mission_simulation_options(config_);
  options.end_time_s = context_.time_s + dt_s;
  const SimulationResult r = Simulator(automaton_, options).run(context_, inputs_);
  for (std::string& message : mission_invariant_violations(config_, automaton_, r)) {
    violations_.push_back(std::move(message));
  }
  events_.insert(events_.end(), r.events.begin(), r.events.end());
}

void MissionHarness::apply(TimedInput input) {
  input.time_s = context_.time_s;
  mission_inputs(context_).apply(input);
  applied_.push_back(input);
}

MissionConfig MissionHarness::replay_config() const {
  MissionConfig c = config_;
  c.inputs.insert(c.inputs.end(), applied_.begin(), applied_.end());
  c.end_time_s = std::max(context_.time_s, 1e-3);
  return c;
}

}  // namespace trady
