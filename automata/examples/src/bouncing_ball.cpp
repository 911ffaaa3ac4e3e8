#include "trady/examples/bouncing_ball.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "parameter_table.hpp"
#include "trady/automata/builder.hpp"

namespace trady::examples {
namespace {

// Ranges a campaign may draw from: any combination is a valid ball.
const std::array<detail::ParameterField<BouncingBallParameters>, 3> kParameters = {{
    {"initial_height_m", "m", &BouncingBallParameters::initial_height_m, 0.1, 100.0, "height it is dropped from"},
    {"gravity_mps2", "m/s^2", &BouncingBallParameters::gravity_mps2, 0.1, 100.0, "gravitational acceleration"},
    {"restitution", "", &BouncingBallParameters::restitution, 0.05, 0.95, "rebound speed / impact speed"},
}};

void check(const BouncingBallParameters& p) {
  if (!(p.initial_height_m > 0.0)) {
    throw std::invalid_argument("bouncing ball: initial_height_m must be > 0, got " +
                                std::to_string(p.initial_height_m));
  }
  if (!(p.gravity_mps2 > 0.0)) {
    throw std::invalid_argument("bouncing ball: gravity_mps2 must be > 0, got " + std::to_string(p.gravity_mps2));
  }
  if (!(p.restitution > 0.0 && p.restitution < 1.0)) {
    throw std::invalid_argument("bouncing ball: restitution must lie in (0, 1), got " + std::to_string(p.restitution));
  }
}

}  // namespace

HybridAutomaton make_bouncing_ball(const BouncingBallParameters& p) {
  check(p);
  const double g = p.gravity_mps2;
  const double e = p.restitution;
  AutomatonBuilder b("bouncing_ball");
  b.location("falling")
      .states({"h", "v"})
      .flow([g](double, ConstStateRef x, StateRef xdot) {
        xdot[0] = x[1];
        xdot[1] = -g;
      })
      .invariant(Predicate::component_at_least("h ≥ 0", 0, 0.0).with_arity(2));
  b.edge("falling", "falling")
      .on("bounce")
      .when((Predicate::component_at_most("h ≤ 0", 0, 0.0) && Predicate::component_at_most("v ≤ 0", 1, 0.0))
                .with_arity(2))
      .reset([e](double, ConstStateRef x) {
        StateVector y(2);
        y << 0.0, -e * x[1];  // the ground is at h = 0: clamp the located root onto it
        return y;
      })
      .action("impact");
  b.action("impact", "the ball hits the ground");
  detail::declare_parameters(b, kParameters, p);
  b.initial("falling", (StateVector(2) << p.initial_height_m, 0.0).finished());
  return b.build();
}

BouncingBallParameters bouncing_ball_parameters(const ParameterValues& values) {
  return detail::parameters_from(kParameters, values);
}

std::vector<double> bouncing_ball_bounce_times(const BouncingBallParameters& p, int count) {
  check(p);
  std::vector<double> times;
  const double v_impact = std::sqrt(2.0 * p.gravity_mps2 * p.initial_height_m);
  double t = std::sqrt(2.0 * p.initial_height_m / p.gravity_mps2);
  double v = v_impact;
  for (int k = 0; k < count; ++k) {
    times.push_back(t);
    v *= p.restitution;             // rebound speed after bounce k+1
    t += 2.0 * v / p.gravity_mps2;  // flight time up and down
  }
  return times;
}

double bouncing_ball_zeno_time(const BouncingBallParameters& p) {
  check(p);
  const double t1 = std::sqrt(2.0 * p.initial_height_m / p.gravity_mps2);
  return t1 * (1.0 + p.restitution) / (1.0 - p.restitution);
}

SimulationOptions bouncing_ball_options(const BouncingBallParameters& p) {
  SimulationOptions o;
  o.end_time_s = 2.0 * bouncing_ball_zeno_time(p);
  // Non-stiff: Adams is about 90× more accurate than BDF here at equal rtol (bench/event_accuracy).
  o.integrator = Integrator::kAdams;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  o.output_period_s = 0.01;
  return o;
}

}  // namespace trady::examples
