#include "trady/examples/registry.hpp"

#include <stdexcept>

#include "trady/examples/bouncing_ball.hpp"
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

std::vector<std::string> example_names() { return {"bouncing_ball", "thermostat", "merging_bodies"}; }

HybridAutomaton make_example(std::string_view name) {
  if (name == "bouncing_ball") return make_bouncing_ball();
  if (name == "thermostat") return make_thermostat();
  if (name == "merging_bodies") return make_merging_bodies();
  unknown(name);
}

SimulationOptions example_options(std::string_view name) {
  if (name == "bouncing_ball") return bouncing_ball_options();
  if (name == "thermostat") return thermostat_options();
  if (name == "merging_bodies") return merging_bodies_options();
  unknown(name);
}

}  // namespace trady::examples
