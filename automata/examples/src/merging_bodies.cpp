#include "trady/examples/merging_bodies.hpp"

#include <stdexcept>

#include "parameter_table.hpp"
#include "trady/automata/builder.hpp"

namespace trady::examples {
namespace {

// Ranges a campaign may draw from: any combination approaches (x2 > x1, v2 < v1).
const std::array<detail::ParameterField<MergingBodiesParameters>, 6> kParameters = {{
    {"mass_1_kg", "kg", &MergingBodiesParameters::mass_1_kg, 0.1, 10.0, "mass of body 1"},
    {"mass_2_kg", "kg", &MergingBodiesParameters::mass_2_kg, 0.1, 10.0, "mass of body 2"},
    {"position_1_m", "m", &MergingBodiesParameters::position_1_m, -1.0, 1.0, "start position of body 1"},
    {"velocity_1_mps", "m/s", &MergingBodiesParameters::velocity_1_mps, 1.0, 2.0, "velocity of body 1"},
    {"position_2_m", "m", &MergingBodiesParameters::position_2_m, 3.0, 5.0, "start position of body 2"},
    {"velocity_2_mps", "m/s", &MergingBodiesParameters::velocity_2_mps, -1.0, 0.5, "velocity of body 2"},
}};

void check(const MergingBodiesParameters& p) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("merging bodies: " + what); };
  if (!(p.mass_1_kg > 0.0 && p.mass_2_kg > 0.0)) fail("masses must be > 0");
  if (!(p.position_2_m > p.position_1_m)) fail("position_2_m must be greater than position_1_m");
  if (!(p.velocity_1_mps > p.velocity_2_mps)) fail("velocity_1_mps must exceed velocity_2_mps, or they never meet");
}

}  // namespace

HybridAutomaton make_merging_bodies(const MergingBodiesParameters& p) {
  check(p);
  const double m1 = p.mass_1_kg;
  const double m2 = p.mass_2_kg;
  AutomatonBuilder b("merging_bodies");
  b.location("separate")
      .states({"x1", "v1", "x2", "v2"})
      .flow([](double, ConstStateRef x, StateRef xdot) { xdot << x[1], 0.0, x[3], 0.0; })
      .invariant(
          Predicate::at_least_zero("x2 − x1 ≥ 0", [](double, ConstStateRef x) { return x[2] - x[0]; }).with_arity(4));
  b.location("merged")
      .states({"x", "v"})
      .flow([](double, ConstStateRef x, StateRef xdot) { xdot << x[1], 0.0; })
      .terminal();
  b.edge("separate", "merged")
      .on("merge")
      .when(Predicate::at_least_zero("x1 − x2 ≥ 0", [](double, ConstStateRef x) { return x[0] - x[2]; }).with_arity(4))
      .reset([m1, m2](double, ConstStateRef x) {
        // Perfectly inelastic: the centre of mass and the momentum m1 v1 + m2 v2 are kept.
        StateVector y(2);
        y << (m1 * x[0] + m2 * x[2]) / (m1 + m2), (m1 * x[1] + m2 * x[3]) / (m1 + m2);
        return y;
      })
      .action("latch");
  b.action("latch", "the coupling latches the two bodies together");
  detail::declare_parameters(b, kParameters, p);
  b.initial("separate",
            (StateVector(4) << p.position_1_m, p.velocity_1_mps, p.position_2_m, p.velocity_2_mps).finished());
  return b.build();
}

MergingBodiesParameters merging_bodies_parameters(const ParameterValues& values) {
  return detail::parameters_from(kParameters, values);
}

double merging_bodies_contact_time(const MergingBodiesParameters& p) {
  check(p);
  return (p.position_2_m - p.position_1_m) / (p.velocity_1_mps - p.velocity_2_mps);
}

SimulationOptions merging_bodies_options(const MergingBodiesParameters& p) {
  SimulationOptions o;
  o.end_time_s = 2.0 * merging_bodies_contact_time(p);
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  o.output_period_s = 0.05;
  return o;
}

}  // namespace trady::examples
