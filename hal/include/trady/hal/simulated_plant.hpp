#pragma once
// The simulated plant behind the `sim` and `emulated` backends: both TRADY units in flight, their
// rotors and the docking mechanism, integrated with CVODE, without the robot's FSM or controllers.
// It is derived from the mission automaton itself (trady/robot/mission.hpp): the same flows, the
// same capture (momentum-conserving merge) and release resets, the same disturbance tick; only the
// control tick is replaced by the commands the HAL's devices receive, and the mechanism's mode
// follows the docking servos instead of the FSM:
//   free --lock commanded--> engaging --magnet and pegs engaged (mechanism time), servos moving--> docked
//   engaging --release commanded--> free;  docked --release commanded, mechanism time--> free
// Thread-safe: device emulators set the commands from their own threads.

#include <array>
#include <memory>
#include <mutex>
#include <random>
#include <string>

#include "trady/automata/execution_context.hpp"
#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/simulation_options.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/hal/simulated_world.hpp"
#include "trady/hal/state_source.hpp"
#include "trady/robot/mission.hpp"

namespace trady::hal {

/// Plant mode names.
namespace plant_mode {
inline constexpr const char* kFree = "free";
inline constexpr const char* kEngaging = "engaging";
inline constexpr const char* kDocked = "docked";
}  // namespace plant_mode

class SimulatedPlant final : public SimulatedWorld {
 public:
  /// @throws std::invalid_argument from MissionConfig::validate().
  explicit SimulatedPlant(const MissionConfig& config);

  /// Rotor thrust commands [N] (female 0–3, male 4–7), held until the next call.
  void set_thrusts(int first_rotor, const double* thrust_n, int count) noexcept;
  /// Both docking servos commanded to their lock positions (true) or released (false).
  void set_lock_commanded(bool locked) noexcept;
  /// A servo that does not move: the magnet does not engage, the lock does not open.
  void set_servo_stuck(bool stuck) noexcept;

  /// Advances the plant to `time_s` under the commands in effect (one call per control period).
  /// @return false, with `error` set, when the simulation failed (the plant then stays put).
  bool advance_to(double time_s, std::string& error) noexcept override;
  /// Takes the FSM's location and assembly clocks into the plant's state (same layout), so that the
  /// plant's solver sees the state the simulator's does and takes the same steps. Right only where
  /// the FSM's clock resets and the mechanism's coincide (the sim backend's servos act at once).
  void follow_automaton(const ExecutionContext& onboard) noexcept override;

  /// Both units' true 13-states and rotor thrusts at the plant's time (stamped with it), and the
  /// FSM's clocks once the plant follows the automaton (follow_automaton()).
  [[nodiscard]] StateSample measurement() const;
  [[nodiscard]] double time_s() const;
  [[nodiscard]] std::string mode() const;
  [[nodiscard]] bool docked() const;
  /// The plant's random stream (seeded with the mission's seed). The disturbance tick draws from
  /// it; a software-in-the-loop executor draws its simulated sensor noise from it too, before the
  /// plant's tick at each instant, so that a run reproduces `trady simulate` with the same seed.
  [[nodiscard]] std::mt19937_64& random() noexcept { return context_.random; }
  [[nodiscard]] const HybridAutomaton& automaton() const noexcept { return *automaton_; }

 private:
  struct Commands {
    std::array<double, MissionLayout::kRotors> thrust_n{};
    bool lock_commanded = false;
    bool servo_stuck = false;
  };

  MissionConfig config_;
  MissionModels models_;
  std::shared_ptr<Commands> inputs_;  // read by the automaton's I/O tick
  std::shared_ptr<const HybridAutomaton> automaton_;
  SimulationOptions options_;
  InputTimeline timeline_;  ///< the scenario's inputs (the plant acts on its pushes)
  ExecutionContext context_;
  SolverCarry carry_;       // the plant integrates in control-period segments with one integrator
  bool following_ = false;  ///< follow_automaton() was called: the plant's clocks are the FSM's
  mutable std::mutex mutex_;
};

}  // namespace trady::hal
