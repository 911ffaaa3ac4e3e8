#include "trady/examples/thermostat.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "parameter_table.hpp"
#include "trady/automata/builder.hpp"

namespace trady::examples {
namespace {

// Ranges a campaign may draw from: any combination switches periodically (h/a ≥ 25 > high,
// initial in (low, high]).
const std::array<detail::ParameterField<ThermostatParameters>, 5> kParameters = {{
    {"initial_temperature", "degC", &ThermostatParameters::initial_temperature, 19.5, 21.0,
     "temperature at t = 0 (off)"},
    {"low_threshold", "degC", &ThermostatParameters::low_threshold, 15.0, 19.0, "off → on at this temperature"},
    {"high_threshold", "degC", &ThermostatParameters::high_threshold, 21.5, 24.0, "on → off at this temperature"},
    {"decay_rate_per_s", "1/s", &ThermostatParameters::decay_rate_per_s, 0.05, 0.2, "a in x' = -a x (+ h)"},
    {"heating_rate", "degC/s", &ThermostatParameters::heating_rate, 5.0, 10.0, "h while on"},
}};

void check(const ThermostatParameters& p) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("thermostat: " + what); };
  if (!(p.decay_rate_per_s > 0.0)) fail("decay_rate_per_s must be > 0");
  if (!(p.low_threshold > 0.0)) fail("low_threshold must be > 0 (the off flow decays towards 0)");
  if (!(p.high_threshold > p.low_threshold)) fail("high_threshold must be greater than low_threshold");
  if (!(p.heating_rate / p.decay_rate_per_s > p.high_threshold)) {
    fail("heating_rate / decay_rate_per_s must exceed high_threshold, or the heater never reaches it");
  }
  if (!(p.initial_temperature > p.low_threshold && p.initial_temperature <= p.high_threshold)) {
    fail("initial_temperature must lie in (low_threshold, high_threshold]");
  }
}

}  // namespace

HybridAutomaton make_thermostat(const ThermostatParameters& p) {
  check(p);
  const double a = p.decay_rate_per_s;
  const double h = p.heating_rate;
  AutomatonBuilder b("thermostat");
  b.location("off")
      .states({"x"})
      .flow([a](double, ConstStateRef x, StateRef xdot) { xdot[0] = -a * x[0]; })
      .invariant(Predicate::component_at_least("x ≥ low", 0, p.low_threshold));
  b.location("on")
      .states({"x"})
      .flow([a, h](double, ConstStateRef x, StateRef xdot) { xdot[0] = h - a * x[0]; })
      .invariant(Predicate::component_at_most("x ≤ high", 0, p.high_threshold));
  b.edge("off", "on").on("heat").when(Predicate::component_at_most("x ≤ low", 0, p.low_threshold)).action("heater_on");
  b.edge("on", "off")
      .on("rest")
      .when(Predicate::component_at_least("x ≥ high", 0, p.high_threshold))
      .action("heater_off");
  b.action("heater_on", "switch the heater on").action("heater_off", "switch the heater off");
  detail::declare_parameters(b, kParameters, p);
  b.initial("off", (StateVector(1) << p.initial_temperature).finished());
  return b.build();
}

ThermostatParameters thermostat_parameters(const ParameterValues& values) {
  return detail::parameters_from(kParameters, values);
}

std::vector<double> thermostat_switch_times(const ThermostatParameters& p, int count) {
  check(p);
  const double a = p.decay_rate_per_s;
  const double equilibrium = p.heating_rate / a;
  const double heating = std::log((equilibrium - p.low_threshold) / (equilibrium - p.high_threshold)) / a;
  const double cooling = std::log(p.high_threshold / p.low_threshold) / a;
  std::vector<double> times;
  double t = std::log(p.initial_temperature / p.low_threshold) / a;
  for (int k = 0; k < count; ++k) {
    times.push_back(t);
    t += (k % 2 == 0) ? heating : cooling;
  }
  return times;
}

SimulationOptions thermostat_options(const ThermostatParameters& p) {
  SimulationOptions o;
  const auto times = thermostat_switch_times(p, 21);
  o.end_time_s = times.back() + 1.0;
  // Non-stiff: Adams is the right method; 3–10× more accurate than BDF here at equal rtol (bench).
  o.integrator = Integrator::kAdams;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  o.output_period_s = 0.1;
  return o;
}

}  // namespace trady::examples
