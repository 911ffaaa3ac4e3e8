// Properties over random parameters and tolerances: simulated event times match the closed forms,
// no event is reported twice, event times are strictly ordered.
// Case counts and seeds: RC_PARAMS="max_success=N seed=S" (RapidCheck prints the seed and the
// shrunk parameters of a failure).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <iomanip>

#include "trady/automata/simulator.hpp"
#include "trady/examples/bouncing_ball.hpp"
#include "trady/examples/thermostat.hpp"

namespace trady::examples {
namespace {

// A double uniformly in [lo, hi] with 1e-6 resolution (shrinks towards lo).
rc::Gen<double> in_range(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange<int>(0, 1'000'001),
                      [lo, hi](int k) { return lo + (hi - lo) * static_cast<double>(k) / 1e6; });
}

rc::Gen<double> tolerance() { return rc::gen::element(1e-8, 1e-9, 1e-10); }

Integrator integrator_of(bool adams) { return adams ? Integrator::kAdams : Integrator::kBdf; }

void assert_strictly_ordered(const SimulationResult& r) {
  for (std::size_t k = 1; k < r.events.size(); ++k) {
    RC_ASSERT(r.events[k].time_s > r.events[k - 1].time_s);
  }
}

RC_GTEST_PROP(ClosedFormProperty, BouncingBallEventTimes, ()) {
  BouncingBallParameters p;
  p.initial_height_m = *in_range(0.5, 50.0);
  p.restitution = *in_range(0.3, 0.9);
  p.gravity_mps2 = *in_range(1.0, 25.0);
  const double rtol = *tolerance();
  const bool adams = *rc::gen::arbitrary<bool>();
  SimulationOptions o = bouncing_ball_options(p);
  o.relative_tolerance = rtol;
  o.absolute_tolerance = rtol * 1e-2;
  o.integrator = integrator_of(adams);
  const SimulationResult r = Simulator(make_bouncing_ball(p), o).run();
  RC_LOG() << std::setprecision(17) << "h0 " << p.initial_height_m << " e " << p.restitution << " g " << p.gravity_mps2
           << " rtol " << rtol << (adams ? " adams" : " bdf") << "; status " << to_string(r.status)
           << " at t = " << r.final_time_s << " after " << r.events.size() << " bounces; " << r.message;

  RC_ASSERT(r.status == RunStatus::kZeno);
  const int compared = 5;
  RC_ASSERT(r.events.size() >= static_cast<std::size_t>(compared));
  const auto expected = bouncing_ball_bounce_times(p, compared);
  const double bound = 1e3 * rtol * expected.back();  // observed errors are far below this
  for (int k = 0; k < compared; ++k) RC_ASSERT(std::abs(r.events[k].time_s - expected[k]) <= bound);
  assert_strictly_ordered(r);
  const double t_zeno = bouncing_ball_zeno_time(p);
  RC_ASSERT(r.final_time_s <= t_zeno + bound);
  RC_ASSERT(std::abs(r.zeno->accumulation_time_estimate_s - t_zeno) <= 1e-2 * t_zeno);
}

RC_GTEST_PROP(ClosedFormProperty, ThermostatSwitchingIntervals, ()) {
  ThermostatParameters p;
  p.low_threshold = *in_range(10.0, 20.0);
  p.high_threshold = p.low_threshold + *in_range(1.0, 10.0);
  p.decay_rate_per_s = *in_range(0.05, 0.5);
  p.heating_rate = p.decay_rate_per_s * (p.high_threshold + *in_range(2.0, 30.0));
  p.initial_temperature = p.low_threshold + (p.high_threshold - p.low_threshold) * *in_range(0.01, 1.0);
  const double rtol = *tolerance();
  const bool adams = *rc::gen::arbitrary<bool>();
  SimulationOptions o = thermostat_options(p);
  o.relative_tolerance = rtol;
  o.integrator = integrator_of(adams);
  const SimulationResult r = Simulator(make_thermostat(p), o).run();
  RC_LOG() << "rtol " << rtol << (adams ? " adams" : " bdf") << "; " << r.message;

  RC_ASSERT(r.status == RunStatus::kCompleted);
  const int compared = 10;
  RC_ASSERT(r.events.size() >= static_cast<std::size_t>(compared));
  const auto expected = thermostat_switch_times(p, compared);
  for (int k = 0; k < compared; ++k) {
    const double simulated = r.events[k].time_s - (k ? r.events[k - 1].time_s : 0.0);
    const double exact = expected[k] - (k ? expected[k - 1] : 0.0);
    RC_ASSERT(std::abs(simulated - exact) <= 1e3 * rtol * std::max(1.0, exact));
    RC_ASSERT(r.events[k].label == (k % 2 == 0 ? std::string("heat") : std::string("rest")));
  }
  assert_strictly_ordered(r);
}

}  // namespace
}  // namespace trady::examples
