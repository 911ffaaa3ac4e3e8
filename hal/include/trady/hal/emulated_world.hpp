#pragma once
// Hardware in the loop on one machine: the simulated plant behind device emulators on
// pseudo-terminals. Each unit's MSP flight controller and the ICS docking servos speak their real
// byte protocols; the executor reaches them through the same serial backends it uses on the robot
// (`trady deploy --hal emulated`). The emulators feed the plant: the motor values an emulated flight
// controller applies become rotor thrusts through the calibrated curve, the servo targets become the
// mechanism's lock command. The state source is the plant's (the motion-capture link stays in-process).

#include <array>
#include <atomic>
#include <memory>
#include <string>

#include "trady/hal/deploy_config.hpp"
#include "trady/hal/emulators/ics_servo_emulator.hpp"
#include "trady/hal/emulators/msp_flight_controller_emulator.hpp"
#include "trady/hal/mission_executor.hpp"
#include "trady/hal/simulated_plant.hpp"

namespace trady::hal {

class EmulatedWorld final : public SimulatedWorld {
 public:
  /// Builds the plant and starts the emulators.
  /// @throws std::runtime_error when a pseudo-terminal or thread cannot be had; std::invalid_argument
  ///         for a bad configuration.
  EmulatedWorld(const MissionConfig& mission, const DeployConfig& deploy);
  ~EmulatedWorld() override;

  /// The executor's devices, on the emulators' device paths (configured from `deploy`, ports replaced).
  std::unique_ptr<EscBank> make_escs() const;
  std::unique_ptr<DockingServos> make_servos() const;
  std::unique_ptr<StateSource> make_state_source(const Clock& clock) const;

  /// Does not follow the automaton (SimulatedWorld::follow_automaton): the emulated servos answer
  /// with their own latency, so the plant's mechanism clock runs apart from the FSM's.
  bool advance_to(double time_s, std::string& error) noexcept override;

  [[nodiscard]] SimulatedPlant& plant() noexcept { return *plant_; }
  [[nodiscard]] IcsServoEmulator& servo_emulator() noexcept { return *servos_; }
  /// 0: the female's flight controller, 1: the male's.
  [[nodiscard]] MspFlightControllerEmulator& flight_controller(int unit) noexcept { return *fcs_.at(unit); }

 private:
  void on_servo(int id, int target_raw) noexcept;
  void on_motors(int unit, std::span<const std::uint16_t> pulses_us) noexcept;

  DeployConfig deploy_;
  std::shared_ptr<SimulatedPlant> plant_;
  std::atomic<int> magnet_target_raw_;
  std::atomic<int> pegs_target_raw_;
  std::unique_ptr<IcsServoEmulator> servos_;
  std::array<std::unique_ptr<MspFlightControllerEmulator>, 2> fcs_;
};

}  // namespace trady::hal
