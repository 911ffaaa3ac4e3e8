#include "trady/examples/registry.hpp"

#include <stdexcept>

#include "trady/examples/bouncing_ball.hpp"
#include "trady/examples/cart_pole.hpp"
#include "trady/examples/merging_bodies.hpp"
#include "trady/examples/thermostat.hpp"

namespace trady::examples {
namespace {

[[noreturn]] void unknown(std::string_view name) {
  std::string known;
  for (const auto& n : example_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown example '" + std::string(name) + "'; known examples: " + known);
}

}  // namespace

std::vector<std::string> example_names() { return {"bouncing_ball", "thermostat", "merging_bodies", "cart_pole"}; }

HybridAutomaton make_example(std::string_view name) {
  if (name == "bouncing_ball") return make_bouncing_ball();
  if (name == "thermostat") return make_thermostat();
  if (name == "merging_bodies") return make_merging_bodies();
  if (name == "cart_pole") return make_cart_pole();
  unknown(name);
}

void register_examples(ModelRegistry& registry) {
  registry.add(Model::make(
      "bouncing_ball", "a ball dropped from a height, bouncing with restitution until Zeno",
      [](const ParameterValues& v) { return make_bouncing_ball(bouncing_ball_parameters(v)); },
      [](const ParameterValues& v) { return bouncing_ball_options(bouncing_ball_parameters(v)); }));
  registry.add(Model::make(
      "thermostat", "a heater switching on and off between two thresholds",
      [](const ParameterValues& v) { return make_thermostat(thermostat_parameters(v)); },
      [](const ParameterValues& v) { return thermostat_options(thermostat_parameters(v)); }));
  registry.add(Model::make(
      "merging_bodies", "two bodies on a line that merge on contact (dimension 4 → 2)",
      [](const ParameterValues& v) { return make_merging_bodies(merging_bodies_parameters(v)); },
      [](const ParameterValues& v) { return merging_bodies_options(merging_bodies_parameters(v)); }));
  registry.add(Model::make(
      "cart_pole", "a cart-pole swung up by an energy controller and balanced by an LQR; input: push(impulse_ns)",
      [](const ParameterValues& v) { return make_cart_pole(cart_pole_parameters(v)); },
      [](const ParameterValues& v) { return cart_pole_options(cart_pole_parameters(v)); }));
}

SimulationOptions example_options(std::string_view name) {
  if (name == "bouncing_ball") return bouncing_ball_options();
  if (name == "thermostat") return thermostat_options();
  if (name == "merging_bodies") return merging_bodies_options();
  if (name == "cart_pole") return cart_pole_options();
  unknown(name);
}

}  // namespace trady::examples
