#pragma once
// Switching contracts of the TRADY mission (sec. System Switching) as a RapidCheck property case
// over missions with random seeds, model errors and disturbance levels:
//  - at every switch the first transition-scaled total equals the total commanded just before,
//    S_trans = S_unit (W(0) = 0 in equation:trans_sum); without the transition the raw total passes;
//  - each unit's position integral term carries over unchanged as an acceleration (CarryOverPolicy);
//  - every held rotor command stays in [0, λ_max] after saturation, and nothing in the trace is NaN.
// Each case is one mission run (about 0.3 s).

#include <functional>

#include "trady/robot/mission_config.hpp"

namespace trady {

/// One case; must run inside rc::check, RC_GTEST_PROP or check_property(). The mission is `base`
/// with a drawn seed, each unit's mass scale ± 0.05 and rotor efficiencies ± 0.04 (steps of 0.01),
/// the gust scale times 0, 0.25, …, 1.5, the transition on (3 in 4) or off, and a 0.02 s trace;
/// then `modify` (if given) changes it — a test breaks the mission there (e.g. drops the carry-over)
/// to see the contracts fail.
void switching_contract_case(const MissionConfig& base, const std::function<void(MissionConfig&)>& modify = {});

}  // namespace trady
