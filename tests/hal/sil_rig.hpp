#pragma once
// A software-in-the-loop rig for executor tests: the simulated plant, the sim devices on it, a
// simulated clock and the executor, with hooks that act at given mission times.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "trady/hal/clocks.hpp"
#include "trady/hal/mission_executor.hpp"
#include "trady/hal/sim_devices.hpp"
#include "trady/hal/simulated_plant.hpp"

namespace trady::hal::testing {

class SilRig : public SimulatedWorld {
 public:
  explicit SilRig(const MissionConfig& mission, ExecutorConfig config = {}) {
    plant = std::make_shared<SimulatedPlant>(mission);
    auto escs_owned = std::make_unique<SimEscBank>(plant, config.idle_thrust_n);
    auto servos_owned = std::make_unique<SimDockingServos>(plant, config.servos);
    auto state_owned = std::make_unique<SimStateSource>(plant, clock);
    escs = escs_owned.get();
    servos = servos_owned.get();
    state = state_owned.get();
    executor = std::make_unique<MissionExecutor>(mission, config, std::move(escs_owned), std::move(servos_owned),
                                                 std::move(state_owned), clock);
    executor->set_world(this, &plant->random());
  }

  bool advance_to(double time_s, std::string& error) noexcept override {
    for (auto& [at, action, done] : hooks) {
      if (!done && time_s >= at) {
        done = true;
        action();
      }
    }
    modes.push_back(plant->mode());
    return plant->advance_to(time_s, error);
  }

  void follow_automaton(const ExecutionContext& onboard) noexcept override { plant->follow_automaton(onboard); }

  /// Runs `action` once, when the world first advances past mission time `at`.
  void at(double at_s, std::function<void()> action) { hooks.push_back({at_s, std::move(action), false}); }

  struct Hook {
    double at_s;
    std::function<void()> action;
    bool done;
  };
  SimulatedClock clock;
  std::shared_ptr<SimulatedPlant> plant;
  SimEscBank* escs = nullptr;
  SimDockingServos* servos = nullptr;
  SimStateSource* state = nullptr;
  std::unique_ptr<MissionExecutor> executor;
  std::vector<Hook> hooks;
  std::vector<std::string> modes;
};

}  // namespace trady::hal::testing
