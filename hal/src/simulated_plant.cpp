#include "trady/hal/simulated_plant.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>

#include "trady/automata/simulator.hpp"

namespace trady::hal {
namespace {

using L = MissionLayout;

const Location& find_location(const AutomatonSpec& spec, const std::string& name) {
  for (const Location& l : spec.locations) {
    if (l.name == name) return l;
  }
  throw std::logic_error("mission automaton has no location '" + name + "'");
}

const Edge& find_edge(const AutomatonSpec& spec, const std::string& source, const std::string& label) {
  for (const EdgeSpec& e : spec.edges) {
    if (e.source == source && e.edge.label == label) return e.edge;
  }
  throw std::logic_error("mission automaton has no edge '" + label + "' out of '" + source + "'");
}

Location plant_location(const AutomatonSpec& spec, const std::string& mission_name, const char* name) {
  Location l = find_location(spec, mission_name);
  l.name = name;
  l.entry_actions.clear();
  l.terminal = false;
  return l;
}

ResetFunction restart_clock(int clock) {
  return [clock](double, ConstStateRef x, StateRef) {
    StateVector y = x;
    y[clock] = 0.0;
    return y;
  };
}

// The mission automaton with the plant's modes, edges and I/O tick in place of the FSM and the
// control tick.
AutomatonSpec plant_spec(const MissionConfig& config, const std::function<void(Tick&)>& io) {
  const AutomatonSpec mission = mission_spec(config);
  namespace loc = mission_location;
  AutomatonSpec spec;
  spec.name = "trady_plant";
  spec.locations = {plant_location(mission, loc::kSeparated, plant_mode::kFree),
                    plant_location(mission, loc::kDocking, plant_mode::kEngaging),
                    plant_location(mission, loc::kAssembled, plant_mode::kDocked)};
  // The mechanism's edges read its commanded state, which the I/O tick sets from the devices.
  const StateLayout discrete = mission_discrete_layout();
  const int lock = discrete.component("magnet_engaged");
  auto edge = [&](const char* from, const char* to, Edge e) { spec.edges.push_back(EdgeSpec{from, to, std::move(e)}); };
  Edge engage;
  engage.label = "lock_commanded";
  engage.guard = Predicate::discrete_at_least("lock commanded", lock, 0.5);
  engage.reset = restart_clock(L::kSeparateClock);
  engage.urgent = true;
  edge(plant_mode::kFree, plant_mode::kEngaging, engage);
  Edge disengage;
  disengage.label = "release_commanded";
  disengage.guard = Predicate::discrete_at_most("lock not commanded", lock, 0.5);
  disengage.reset = restart_clock(L::kSeparateClock);
  disengage.urgent = true;
  edge(plant_mode::kEngaging, plant_mode::kFree, disengage);
  Edge captured = find_edge(mission, loc::kDocking, "captured");
  captured.urgent = true;
  captured.actions.clear();
  edge(plant_mode::kEngaging, plant_mode::kDocked, captured);
  Edge released = find_edge(mission, loc::kUndocking, "released");
  released.guard = released.guard && Predicate::discrete_at_most("release commanded", lock, 0.5);
  released.urgent = true;
  released.actions.clear();
  edge(plant_mode::kDocked, plant_mode::kFree, released);

  spec.initial_location = plant_mode::kFree;
  spec.initial_state = mission.initial_state;
  spec.discrete_layout = mission.discrete_layout;
  spec.initial_discrete = mission.initial_discrete;
  spec.abstract_state_factory = mission.abstract_state_factory;
  spec.declarations.inputs = mission.declarations.inputs;  // the scenario's pushes act on the plant
  for (const TimeEvent& event : mission.time_events) {
    if (event.name == kMissionControlEvent) {
      spec.time_events.push_back(TimeEvent{"hal_io", event.period_s, event.phase_s, io});
    } else {
      spec.time_events.push_back(event);
    }
  }
  return spec;
}

}  // namespace

SimulatedPlant::SimulatedPlant(const MissionConfig& config)
    : config_(config), models_(MissionModels::from(config)), inputs_(std::make_shared<Commands>()) {
  const std::shared_ptr<Commands> inputs = inputs_;
  // The I/O tick at the control period, where the control tick was: the commands the devices hold
  // become the held rotor commands, the mechanism's commanded state and the servo fault, which the
  // mechanism's edges and flows read. A release restarts the docked clock (the mechanism takes its
  // time to open).
  const StateLayout discrete = mission_discrete_layout();
  const SegmentView commands = discrete.view("rotor_command_n");
  const int magnet = discrete.component("magnet_engaged");
  const int pegs = discrete.component("pegs_engaged");
  const int stuck = discrete.component("servo_fault");
  const int docked_clock = mission_docked_layout().component("location_clock_s");
  const int docked_size = mission_docked_layout().dimension();
  auto io = [inputs, commands, magnet, pegs, stuck, docked_clock, docked_size](Tick& tick) {
    const bool docked = tick.state.size() == docked_size;
    for (int i = 0; i < commands.size; ++i) {
      commands.of(tick.discrete)[i] = inputs->thrust_n[static_cast<std::size_t>(i)];
    }
    const bool was_locked = tick.discrete[magnet] > 0.5;
    if (docked && was_locked && !inputs->lock_commanded) tick.state[docked_clock] = 0.0;
    tick.discrete[magnet] = inputs->lock_commanded ? 1.0 : 0.0;
    tick.discrete[pegs] = inputs->lock_commanded ? 1.0 : 0.0;
    tick.discrete[stuck] = inputs->servo_stuck ? 1.0 : 0.0;
  };
  automaton_ = std::make_shared<const HybridAutomaton>(HybridAutomaton::from_spec(plant_spec(config_, io)));
  options_ = mission_simulation_options(config_);
  timeline_ = mission_input_timeline(config_);
  // The plant's edges are urgent and their guards change only at the I/O tick (latches) or with
  // the clock it restarts there: checking them at every control tick is exact, and keeps CVODE free
  // of root functions, so the plant integrates step for step like `trady simulate` does.
  options_.guard_semantics = GuardSemantics::kSampled;
  options_.sample_period_s = config_.controllers.control_period_s;
  options_.output_period_s = 0.0;
  options_.terminal_dwell_s = 0.0;
  context_ = ExecutionContext::initial(*automaton_, config_.seed);
  for (int i = 0; i < L::kRotors; ++i) {
    inputs_->thrust_n[static_cast<std::size_t>(i)] = context_.discrete[L::kCommands + i];
  }
}

void SimulatedPlant::set_thrusts(int first_rotor, const double* thrust_n, int count) noexcept {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (int i = 0; i < count && first_rotor + i < L::kRotors; ++i) {
    if (first_rotor + i >= 0) inputs_->thrust_n[static_cast<std::size_t>(first_rotor + i)] = thrust_n[i];
  }
}

void SimulatedPlant::set_lock_commanded(bool locked) noexcept {
  const std::lock_guard<std::mutex> lock(mutex_);
  inputs_->lock_commanded = locked;
}

void SimulatedPlant::set_servo_stuck(bool stuck) noexcept {
  const std::lock_guard<std::mutex> lock(mutex_);
  inputs_->servo_stuck = stuck;
}

bool SimulatedPlant::advance_to(double time_s, std::string& error) noexcept {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!(time_s > context_.time_s)) return true;
  try {
    SimulationOptions options = options_;
    options.end_time_s = time_s;
    ExecutionContext next = context_;
    const SimulationResult result = Simulator(*automaton_, options).run(next, timeline_, carry_);
    if (result.status != RunStatus::kCompleted) {
      error = "plant simulation stopped at t = " + std::to_string(result.final_time_s) + ": " + result.message;
      return false;
    }
    context_ = std::move(next);
    return true;
  } catch (const std::exception& e) {
    error = std::string("plant simulation failed: ") + e.what();
    return false;
  }
}

void SimulatedPlant::follow_automaton(const ExecutionContext& onboard) noexcept {
  const std::lock_guard<std::mutex> lock(mutex_);
  following_ = true;
  if (onboard.state.size() != context_.state.size()) return;  // between the FSM's and the plant's capture
  const bool docked = context_.state.size() == L::kDockedSize;
  for (int i :
       {docked ? L::kDockedClock : L::kSeparateClock, docked ? L::kDockedAssemblyClock : L::kSeparateAssemblyClock}) {
    context_.state[i] = onboard.state[i];
  }
}

StateSample SimulatedPlant::measurement() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  StateSample sample;
  sample.stamp_s = context_.time_s;
  const bool docked = context_.state.size() == L::kDockedSize;
  const auto [female, male] = unit_states(models_, docked, context_.state);
  sample.female = female;
  sample.male = male;
  if (docked) {
    sample.has_pair = true;
    sample.pair = context_.state.segment<RigidBodyState::kSize>(L::kPair);
  }
  sample.has_clocks = following_;
  sample.location_clock_s = context_.state[docked ? L::kDockedClock : L::kSeparateClock];
  sample.assembly_clock_s = context_.state[docked ? L::kDockedAssemblyClock : L::kSeparateAssemblyClock];
  sample.has_rotor_thrusts = true;
  const int thrusts = docked ? L::kDockedThrusts : L::kSeparateThrusts;
  for (int i = 0; i < L::kRotors; ++i) sample.rotor_thrust_n[static_cast<std::size_t>(i)] = context_.state[thrusts + i];
  return sample;
}

double SimulatedPlant::time_s() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return context_.time_s;
}

std::string SimulatedPlant::mode() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return automaton_->location(context_.location).name;
}

bool SimulatedPlant::docked() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return context_.state.size() == L::kDockedSize;
}

}  // namespace trady::hal
