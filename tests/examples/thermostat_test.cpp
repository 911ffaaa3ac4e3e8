// The thermostat against its closed-form switching times.

#include <gtest/gtest.h>

#include <string>

#include "trady/automata/simulator.hpp"
#include "trady/examples/thermostat.hpp"

namespace trady::examples {
namespace {

// Each switch starts its segment exactly on a threshold, so every switching interval is an
// independent closed-form check; absolute times add up the interval errors (≈ 4.6e-10 s per
// switch at rtol 1e-10, measured), so the absolute check of all twenty runs at rtol 1e-12.
TEST(Thermostat, FirstTwentySwitchingIntervalsMatchClosedFormAtRtol1e10) {
  const ThermostatParameters p;
  const HybridAutomaton thermostat = make_thermostat(p);
  const SimulationOptions options = thermostat_options(p);
  ASSERT_EQ(options.relative_tolerance, 1e-10);
  const SimulationResult result = Simulator(thermostat, options).run();
  ASSERT_EQ(result.status, RunStatus::kCompleted) << result.message;
  const auto expected = thermostat_switch_times(p, 20);
  ASSERT_GE(result.events.size(), 20u);
  for (int k = 0; k < 20; ++k) {
    const double simulated_interval = result.events[k].time_s - (k ? result.events[k - 1].time_s : 0.0);
    const double exact_interval = expected[k] - (k ? expected[k - 1] : 0.0);
    EXPECT_NEAR(simulated_interval, exact_interval, 1e-9) << "interval ending at switch " << k + 1;
    EXPECT_EQ(result.events[k].label, k % 2 == 0 ? "heat" : "rest");
  }
}

TEST(Thermostat, FirstTwentySwitchTimesMatchClosedFormAtRtol1e12) {
  const ThermostatParameters p;
  SimulationOptions options = thermostat_options(p);
  options.relative_tolerance = 1e-12;
  const SimulationResult result = Simulator(make_thermostat(p), options).run();
  ASSERT_EQ(result.status, RunStatus::kCompleted) << result.message;
  const auto expected = thermostat_switch_times(p, 20);
  ASSERT_GE(result.events.size(), 20u);
  for (int k = 0; k < 20; ++k) EXPECT_NEAR(result.events[k].time_s, expected[k], 1e-9) << "switch " << k + 1;
}

// The first 20 switching intervals of `result` against the closed form, each within `tolerance_s`.
void expect_intervals_match(const SimulationResult& result, const ThermostatParameters& p, double tolerance_s) {
  const auto expected = thermostat_switch_times(p, 20);
  ASSERT_GE(result.events.size(), 20u);
  for (int k = 0; k < 20; ++k) {
    const double simulated_interval = result.events[k].time_s - (k ? result.events[k - 1].time_s : 0.0);
    const double exact_interval = expected[k] - (k ? expected[k - 1] : 0.0);
    EXPECT_NEAR(simulated_interval, exact_interval, tolerance_s) << "interval ending at switch " << k + 1;
  }
}

// ARKODE's explicit Runge–Kutta tables at the thermostat's options keep its interval bound.
class ThermostatErk : public ::testing::TestWithParam<Integrator> {};

TEST_P(ThermostatErk, SwitchingIntervalsMatchTheClosedForm) {
  const ThermostatParameters p;
  SimulationOptions options = thermostat_options(p);
  options.integrator = GetParam();
  const SimulationResult result = Simulator(make_thermostat(p), options).run();
  ASSERT_EQ(result.status, RunStatus::kCompleted) << result.message;
  expect_intervals_match(result, p, 1e-9);
}

// Verner 6(5) is left out: ARKODE's dense output (on which the roots are located) has degree at
// most 5, so with the long steps an order-6 method takes at rtol 1e-10 the switching times are off
// by up to 5e-8 s per interval (measured); VernerLocatesRootsOnlyToItsInterpolant states that bound.
INSTANTIATE_TEST_SUITE_P(Tables, ThermostatErk,
                         ::testing::Values(Integrator::kErkBogackiShampine, Integrator::kErkDormandPrince),
                         [](const ::testing::TestParamInfo<Integrator>& info) {
                           return std::string(to_string(info.param));
                         });

TEST(Thermostat, VernerLocatesRootsOnlyToItsInterpolant) {
  const ThermostatParameters p;
  SimulationOptions options = thermostat_options(p);
  options.integrator = Integrator::kErkVerner;
  const SimulationResult result = Simulator(make_thermostat(p), options).run();
  ASSERT_EQ(result.status, RunStatus::kCompleted) << result.message;
  expect_intervals_match(result, p, 1e-7);
}

TEST(Thermostat, ClosedFormOfTheFirstSwitch) {
  // x(t) = 20 e^{−0.1 t} = 18  ⇒  t = 10 ln(20/18)
  EXPECT_DOUBLE_EQ(thermostat_switch_times({}, 1)[0], 10.0 * std::log(20.0 / 18.0));
}

TEST(Thermostat, SampledSemanticsSwitchesAtTheNextTickAfterTheCrossing) {
  const ThermostatParameters p;
  SimulationOptions options = thermostat_options(p);
  options.guard_semantics = GuardSemantics::kSampled;
  options.sample_period_s = 0.025;
  options.end_time_s = 10.0;
  const HybridAutomaton thermostat = make_thermostat(p);
  const SimulationResult result = Simulator(thermostat, options).run();
  ASSERT_EQ(result.status, RunStatus::kCompleted) << result.message;
  const auto exact = thermostat_switch_times(p, 1);
  ASSERT_FALSE(result.events.empty());
  const double t = result.events[0].time_s;
  EXPECT_GE(t, exact[0] - 1e-9);
  EXPECT_LE(t, exact[0] + options.sample_period_s + 1e-9);
  // The sampled switch happens on a tick.
  const double ticks = t / options.sample_period_s;
  EXPECT_NEAR(ticks, std::round(ticks), 1e-9);
}

}  // namespace
}  // namespace trady::examples
