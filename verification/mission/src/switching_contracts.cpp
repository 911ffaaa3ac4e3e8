#include "trady/verification/switching_contracts.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <ostream>

#include <rapidcheck.h>

#include "trady/robot/mission.hpp"

namespace trady {
namespace {

/// What one case draws, in steps of 0.01 (mass scales, efficiencies) and 0.25 (gust scale).
struct ContractDraw {
  std::uint64_t seed = 1;
  int female_mass_steps = 0;  ///< −5 … 5
  int male_mass_steps = 0;
  std::array<int, 4> female_efficiency_steps{};  ///< −4 … 4 each
  std::array<int, 4> male_efficiency_steps{};
  int gust_quarters = 4;  ///< 0 … 6: the gust scale times 0, 0.25, …, 1.5
  bool transition = true;
};

void showValue(const ContractDraw& d, std::ostream& os) {
  auto deviations = [&](const std::array<int, 4>& e) {
    os << "(" << 0.01 * e[0] << ", " << 0.01 * e[1] << ", " << 0.01 * e[2] << ", " << 0.01 * e[3] << ")";
  };
  os << "mission seed " << d.seed << "; from the scenario's values: mass scale " << std::showpos
     << 0.01 * d.female_mass_steps << " (female), " << 0.01 * d.male_mass_steps << " (male), rotor efficiencies ";
  deviations(d.female_efficiency_steps);
  os << " (female), ";
  deviations(d.male_efficiency_steps);
  os << std::noshowpos << " (male), gust scale × " << 0.25 * d.gust_quarters << "; transition "
     << (d.transition ? "on" : "off");
}

rc::Gen<ContractDraw> gen_draw() {
  return rc::gen::exec([] {
    ContractDraw d;
    d.seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
    d.female_mass_steps = *rc::gen::inRange(-5, 6);
    d.male_mass_steps = *rc::gen::inRange(-5, 6);
    for (int& e : d.female_efficiency_steps) e = *rc::gen::inRange(-4, 5);
    for (int& e : d.male_efficiency_steps) e = *rc::gen::inRange(-4, 5);
    d.gust_quarters = *rc::gen::inRange(0, 7);
    d.transition = *rc::gen::weightedElement<bool>({{3, true}, {1, false}});
    return d;
  });
}

MissionConfig random_mission(const MissionConfig& base, const ContractDraw& d) {
  MissionConfig c = base;
  c.seed = d.seed;
  c.female.mass_scale = base.female.mass_scale + 0.01 * d.female_mass_steps;
  c.male.mass_scale = base.male.mass_scale + 0.01 * d.male_mass_steps;
  for (int i = 0; i < 4; ++i) {
    c.female.efficiency[i] = base.female.efficiency[i] + 0.01 * d.female_efficiency_steps[static_cast<std::size_t>(i)];
    c.male.efficiency[i] = base.male.efficiency[i] + 0.01 * d.male_efficiency_steps[static_cast<std::size_t>(i)];
  }
  c.disturbances.gust.scale = base.disturbances.gust.scale * 0.25 * d.gust_quarters;
  c.controllers.transition.enabled = d.transition;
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
  const SegmentView rotor_commands = run.automaton->discrete_layout().view("rotor_command_n");
  for (const TraceSample& sample : run.result.trace) {
    RC_ASSERT(sample.state.allFinite());
    RC_ASSERT(sample.discrete.allFinite());
    const auto commands = rotor_commands.of(sample.discrete);
    RC_ASSERT(commands.minCoeff() >= 0.0);
    RC_ASSERT(commands.maxCoeff() <= c.max_thrust_n);
  }
}

}  // namespace

void switching_contract_case(const MissionConfig& base, const std::function<void(MissionConfig&)>& modify) {
  MissionConfig c = random_mission(base, *gen_draw());
  if (modify) modify(c);
  const MissionRun run = run_mission(c);
  RC_CLASSIFY(run.log.switches.empty(), "no switch");
  RC_CLASSIFY(run.log.switches.size() == 2, "both switches");
  check_contracts(c, run);
}

}  // namespace trady
