// Uses an installed trady: builds a two-location thermostat and prints its location count.
#include <iostream>

#include "trady/automata/builder.hpp"

int main() {
  using trady::ConstStateRef;
  using trady::Predicate;
  using trady::StateRef;

  trady::AutomatonBuilder b("thermostat");
  b.location("off").states({"temperature_c"}).flow([](double, ConstStateRef x, StateRef xdot) {
    xdot[0] = -0.1 * x[0];  // cools towards 0 °C [°C/s]
  });
  b.location("on").states({"temperature_c"}).flow([](double, ConstStateRef x, StateRef xdot) {
    xdot[0] = 5.0 - 0.1 * x[0];  // heats towards 50 °C [°C/s]
  });
  b.edge("off", "on").on("heat").when(Predicate::component_at_most("cold", 0, 18.0));
  b.edge("on", "off").on("rest").when(Predicate::component_at_least("warm", 0, 22.0));
  trady::StateVector x0(1);
  x0 << 20.0;
  b.initial("off", x0);

  const trady::HybridAutomaton h = b.build();
  std::cout << "locations: " << h.location_count() << '\n';
  return h.location_count() == 2 ? 0 : 1;
}
