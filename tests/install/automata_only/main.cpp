// Uses an installed trady through find_package(trady COMPONENTS automata): a body that cools until
// a heater switches on, with a declared input (an operator's "open_window", which drops the
// temperature by a given amount) and declared actions, driven by an input timeline. Checks the
// event times against the closed form, and that an undeclared action and a bad timeline are refused.
#include <cmath>
#include <iostream>
#include <span>
#include <stdexcept>

#include "trady/automata/builder.hpp"
#include "trady/automata/simulator.hpp"

namespace {

constexpr double kRate = 0.1;        // Newton cooling towards 0 °C: ẋ = −k x [1/s]
constexpr double kInitial = 20.0;    // [°C]
constexpr double kThreshold = 18.0;  // the heater switches on at this temperature [°C]
constexpr double kWindowAt = 0.5;    // the operator opens the window at this time [s]
constexpr double kDrop = 1.0;        // and the temperature drops by this much [°C]

trady::AutomatonBuilder cooling(bool declare_actions) {
  using trady::ConstStateRef;
  using trady::StateRef;
  trady::AutomatonBuilder b("cooling");
  b.location("off").states({"temperature_c"}).flow([](double, ConstStateRef x, StateRef xdot) {
    xdot[0] = -kRate * x[0];
  });
  b.location("on")
      .states({"temperature_c"})
      .terminal()
      .on_entry("heater_on")
      .flow([](double, ConstStateRef, StateRef xdot) { xdot.setZero(); });
  b.edge("off", "on").on("heat").when(trady::Predicate::component_at_most("cold", 0, kThreshold)).action("beep");
  b.input("open_window")
      .parameter("drop_c", "°C", 1.0, 0.0, 5.0, "how much colder the room gets at once")
      .apply([](trady::Tick& tick, std::span<const double> args) { tick.state[0] -= args[0]; })
      .describe("the operator opens the window");
  if (declare_actions) b.action("heater_on", "switch the heater on").action("beep", "sound the buzzer");
  trady::StateVector x0(1);
  x0 << kInitial;
  b.initial("off", x0);
  return b;
}

}  // namespace

int main() {
  // An action nobody declared is refused when the automaton is built.
  try {
    (void)cooling(false).build();
    std::cout << "an undeclared action was accepted\n";
    return 1;
  } catch (const trady::InvalidAutomaton& e) {
    if (std::string(e.what()).find("'heater_on'") == std::string::npos) {
      std::cout << "unexpected message: " << e.what() << '\n';
      return 1;
    }
  }

  const trady::HybridAutomaton h = cooling(true).build();
  trady::SimulationOptions options;
  options.end_time_s = 5.0;
  const trady::Simulator simulator(h, options);

  // A timeline that names an undeclared input is refused with the nearest name.
  try {
    (void)simulator.run(trady::InputTimeline{{kWindowAt, "open_widow", {kDrop}}});
    std::cout << "an undeclared input was accepted\n";
    return 1;
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).find("did you mean 'open_window'") == std::string::npos) {
      std::cout << "unexpected message: " << e.what() << '\n';
      return 1;
    }
  }

  const trady::SimulationResult result = simulator.run(trady::InputTimeline{{kWindowAt, "open_window", {kDrop}}});
  if (!result.ok() || result.events.size() != 1 || result.statistics.inputs != 1) {
    std::cout << "unexpected run: " << result.message << ", " << result.events.size() << " events\n";
    return 1;
  }
  // x(t) = x0 e^(−k t) until the window opens; x drops by kDrop there, then cools on to the
  // threshold: t* = t_w + ln((x0 e^(−k t_w) − drop) / threshold) / k.
  const double at_window = kInitial * std::exp(-kRate * kWindowAt);
  const double expected_s = kWindowAt + std::log((at_window - kDrop) / kThreshold) / kRate;
  const trady::EventRecord& heat = result.events[0];
  const double error_s = std::abs(heat.time_s - expected_s);
  std::cout.precision(10);
  std::cout << "event " << heat.label << " at " << heat.time_s << " s (closed form " << expected_s << " s, error "
            << error_s << " s), actions";
  for (const std::string& a : heat.actions) std::cout << ' ' << a;
  std::cout << '\n';
  const bool actions_ok = heat.actions.size() == 2 && heat.actions[0] == "beep" && heat.actions[1] == "heater_on";
  return error_s < 1e-6 && actions_ok ? 0 : 1;
}
