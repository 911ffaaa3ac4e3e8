// Switching contracts of the TRADY mission (sec. System Switching), as RapidCheck properties over
// missions with random seeds, model errors and disturbance levels:
//  - at every switch the first transition-scaled total equals the total commanded just before,
//    S_trans = S_unit (W(0) = 0 in equation:trans_sum);
//  - the position integral terms carry over unchanged as accelerations (CarryOverPolicy);
//  - every held rotor command stays in [0, λ_max] after saturation, and nothing in the trace is NaN.
// Each mission costs about 0.3 s; case counts from RC_PARAMS (default here: 5 cases).

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cstdlib>

#include "trady/robot/mission.hpp"

namespace trady {
namespace {

struct ModestCaseCount {
  ModestCaseCount() { ::setenv("RC_PARAMS", "max_success=5 seed=2026121502", /*overwrite=*/0); }
};
const ModestCaseCount modest_case_count;

MissionConfig random_mission() {
  MissionConfig c = MissionConfig::paper_default();
  c.seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  c.female.mass_scale = 1.0 + 0.01 * *rc::gen::inRange(-5, 6);
  c.male.mass_scale = 1.0 + 0.01 * *rc::gen::inRange(-5, 6);
  for (int i = 0; i < 4; ++i) {
    c.female.efficiency[i] = 1.0 + 0.01 * *rc::gen::inRange(-4, 5);
    c.male.efficiency[i] = 1.0 + 0.01 * *rc::gen::inRange(-4, 5);
  }
  c.disturbances.gust.scale = 0.25 * *rc::gen::inRange(0, 7);
  c.controllers.transition.enabled = *rc::gen::weightedElement<bool>({{3, true}, {1, false}});
  c.output_period_s = 0.02;
  return c;
}

void check_contracts(const MissionConfig& c, const MissionRun& run) {
  for (const SwitchRecord& s : run.log.switches) {
    if (c.controllers.transition.enabled) {
      RC_ASSERT(std::abs(s.total_new_applied_n - s.total_before_n) <= 1e-9 * s.total_before_n);
    } else {
      RC_ASSERT(s.total_new_applied_n == s.total_new_raw_n);
    }
    for (int u = 0; u < 2; ++u) {
      RC_ASSERT((s.position_integral_after_mps2[u] - s.position_integral_before_mps2[u]).norm() <=
                1e-12 * (1.0 + s.position_integral_before_mps2[u].norm()));
    }
  }
  for (const TraceSample& sample : run.result.trace) {
    RC_ASSERT(sample.state.allFinite());
    RC_ASSERT(sample.discrete.allFinite());
    const auto commands = sample.discrete.segment<MissionLayout::kRotors>(MissionLayout::kCommands);
    RC_ASSERT(commands.minCoeff() >= 0.0);
    RC_ASSERT(commands.maxCoeff() <= c.max_thrust_n);
  }
}

RC_GTEST_PROP(SwitchingContracts, HoldAtEverySwitch, ()) {
  const MissionConfig c = random_mission();
  const MissionRun run = run_mission(c);
  RC_TAG(run.log.switches.size());
  check_contracts(c, run);
}

// A broken variant: a carry-over policy that drops the position integral (the assembled controllers
// start without gravity compensation) — the carry-over contract must fail.
TEST(SwitchingContracts, ADroppedIntegralIsCaught) {
  const bool passed = rc::check("carry-over contract with the position integral dropped", [] {
    MissionConfig c = random_mission();
    c.controllers.carry_over.position = false;
    check_contracts(c, run_mission(c));
  });
  EXPECT_FALSE(passed);
}

}  // namespace
}  // namespace trady
