#pragma once
// The simulated world a software- or hardware-in-the-loop run steps after each executor cycle (the
// plant, and the emulators in front of it). Absent on the robot.

#include <string>

#include "trady/automata/execution_context.hpp"

namespace trady::hal {

class SimulatedWorld {
 public:
  SimulatedWorld() = default;
  SimulatedWorld(const SimulatedWorld&) = delete;
  SimulatedWorld& operator=(const SimulatedWorld&) = delete;
  virtual ~SimulatedWorld() = default;
  /// Advances to the mission time `time_s`. @return false with `error` set on failure.
  virtual bool advance_to(double time_s, std::string& error) noexcept = 0;
  /// Called before each advance with the onboard automaton's context after its instant: a world
  /// whose state carries copies of what the automaton owns (the mission plant's clocks) takes them
  /// from here. A solver's step control sees every component of the state, so a plant integrated
  /// apart from the automaton takes the simulator's steps only when those copies agree.
  virtual void follow_automaton(const ExecutionContext& onboard) noexcept { (void)onboard; }
};

}  // namespace trady::hal
