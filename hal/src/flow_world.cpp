#include "trady/hal/flow_world.hpp"

#include <exception>
#include <limits>

#include "trady/automata/automaton_spec.hpp"
#include "trady/automata/simulator.hpp"

namespace trady::hal {
namespace {

HybridAutomaton flows_of(const HybridAutomaton& automaton) {
  AutomatonSpec spec = automaton.to_spec();
  spec.name += " (flows)";
  for (Location& location : spec.locations) location.invariant = Predicate{};
  spec.edges.clear();
  spec.time_events.clear();
  spec.declarations.inputs.clear();
  spec.abstract_state_factory = nullptr;
  return HybridAutomaton::from_spec(std::move(spec));
}

}  // namespace

FlowWorld::FlowWorld(const HybridAutomaton& automaton, SimulationOptions integration)
    : flows_(std::make_shared<const HybridAutomaton>(flows_of(automaton))), integration_(std::move(integration)) {
  integration_.guard_semantics = GuardSemantics::kContinuous;  // no guards left to check
  integration_.output_period_s = 0.0;
  integration_.terminal_dwell_s = std::numeric_limits<double>::infinity();
}

bool FlowWorld::measure(ExecutionContext& onboard, std::string& error) noexcept {
  if (!world_) return true;  // before the first advance the onboard state is the world's
  if (world_->location != onboard.location || world_->state.size() != onboard.state.size()) {
    error = "the world is in another location than the executor";
    return false;
  }
  onboard.state = world_->state;
  return true;
}

bool FlowWorld::advance_to(const ExecutionContext& onboard, double time_s, std::string& error) noexcept {
  try {
    ExecutionContext next;
    next.time_s = onboard.time_s;
    next.location = onboard.location;
    next.state = onboard.state;
    next.discrete = onboard.discrete;
    if (time_s > onboard.time_s) {
      SimulationOptions options = integration_;
      options.start_time_s = onboard.time_s;
      options.end_time_s = time_s;
      const SimulationResult result = Simulator(*flows_, options).run(next);
      if (result.status != RunStatus::kCompleted) {
        error = "integrating the flow of '" + flows_->location(onboard.location).name + "' stopped: " + result.message;
        return false;
      }
    }
    world_ = std::move(next);
    return true;
  } catch (const std::exception& e) {
    error = std::string("integrating the flow failed: ") + e.what();
    return false;
  }
}

}  // namespace trady::hal
